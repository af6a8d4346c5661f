# A figure a program draws from computed values alone (no timing) must be the committed one:
#   cmake -D PROGRAM=... -D DIR=... -D ARGS="..." -D FIGURE=docs/figures/NAME.svg -P plot_matches_docs.cmake
# ARGS must include "--plot ${DIR}/figure.svg".
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${args} --out ${DIR}/image.png --quiet
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} ${ARGS} exited ${code}: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/figure.svg ${FIGURE} RESULT_VARIABLE differs)
if(NOT differs EQUAL 0)
  message(FATAL_ERROR "${FIGURE} is not what the program draws now: refresh it with ${PROGRAM} ${ARGS}")
endif()
