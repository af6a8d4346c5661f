# For the window's script tests (live_shots.cmake, live_reload.cmake): a screenshot of the window
# compared with the headless picture of the same arguments at SIZE, which must agree within
# chapter 10's contract (at most one level on at most 0.05 % of the pixels, png_tool diff).
# Uses PROGRAM, PNG_TOOL and DIR (the test's folder, where relative paths in ARGS are read).
function(same_picture shot size args)
  separate_arguments(args UNIX_COMMAND "${args}")
  execute_process(COMMAND ${PROGRAM} --size ${size} --frames 1 --passes 1 ${args} --out ${DIR}/headless.png --quiet
                  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "the headless run of ${args} exited ${code}: ${err}")
  endif()
  execute_process(COMMAND ${PNG_TOOL} diff ${DIR}/shots/${shot} ${DIR}/headless.png 1 0.0005
                  RESULT_VARIABLE code OUTPUT_VARIABLE diff)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${shot} is not the headless picture of ${args}: ${diff}")
  endif()
  file(REMOVE ${DIR}/headless.png)
endfunction()
