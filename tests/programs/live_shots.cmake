# Chapter 11's screenshots under Xvfb, two window sessions in one --shots folder:
#   - P pressed before the first frame waits for it: the shot is the seed's picture, not black;
#   - key 6 switches to the sixth scene (chapter 09's glass): the next shot is its picture;
#   - the second session takes the next free number and leaves the first session's shots as
#     they were (no file is replaced);
#   - the window's report marks with "~" the figures that depend on when its frames came.
# Each picture is compared with the headless render of the same view (at most 1 level on
# 0.05 % of pixels, as live_window.cmake).
#   cmake -D PROGRAM=... -D XVFB_RUN=... -D PNG_TOOL=... -D DIR=... -P live_shots.cmake
file(REMOVE_RECURSE ${DIR})
# xvfb-run keeps its display's cookie in a file of ours beside DIR (-f), not in a temporary
# folder of its own, whose removal can fail after the program has ended (exit 5).
file(REMOVE ${DIR}.Xauthority)
file(MAKE_DIRECTORY ${DIR}/shots)
file(WRITE ${DIR}/first.events "0 key p\n2 key 6\n4 key p\n6 quit\n")
file(WRITE ${DIR}/second.events "1 key p\n3 quit\n")

function(window events out_var)
  execute_process(COMMAND ${XVFB_RUN} -a -f ${DIR}.Xauthority ${PROGRAM} --window --size 160x120 --passes 1 --events ${DIR}/${events}
                          --shots ${DIR}/shots
                  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT code EQUAL 0 OR NOT err STREQUAL "")
    message(FATAL_ERROR "the window run with ${events} exited ${code}\n${out}${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/same_picture.cmake)

window(first.events report)
same_picture(11_live-shot-001.png 160x120 "--scene chapter07")
same_picture(11_live-shot-002.png 160x120 "--scene glass")
foreach(timed "primary rays" "shadow rays" "intersection tests" "frames rendered" "frames from input to picture, most")
  if(NOT report MATCHES "\n  ${timed} +~ [0-9,]+\n")
    message(FATAL_ERROR "the window's '${timed}' depends on timing and carries no '~':\n${report}")
  endif()
endforeach()
if(NOT report MATCHES "\n  screenshots written +2\n")
  message(FATAL_ERROR "expected 'screenshots written 2' without '~':\n${report}")
endif()
file(SHA256 ${DIR}/shots/11_live-shot-001.png first_hash)
file(SHA256 ${DIR}/shots/11_live-shot-002.png second_hash)

window(second.events report)
file(GLOB written RELATIVE ${DIR}/shots ${DIR}/shots/* ${DIR}/shots/.*)
list(SORT written)
if(NOT written STREQUAL "11_live-shot-001.png;11_live-shot-002.png;11_live-shot-003.png")
  message(FATAL_ERROR "after two sessions the folder holds: ${written}")
endif()
file(SHA256 ${DIR}/shots/11_live-shot-001.png first_again)
file(SHA256 ${DIR}/shots/11_live-shot-002.png second_again)
if(NOT first_hash STREQUAL first_again OR NOT second_hash STREQUAL second_again)
  message(FATAL_ERROR "the second session changed the first session's screenshots")
endif()
if(NOT report MATCHES "screenshot written [^\n]*/shots/11_live-shot-003.png\n")
  message(FATAL_ERROR "the second session's screenshot is not named 003:\n${report}")
endif()
same_picture(11_live-shot-003.png 160x120 "--scene chapter07")
message(STATUS "P before the first frame, key 6 and a second session: three screenshots, none replaced")
