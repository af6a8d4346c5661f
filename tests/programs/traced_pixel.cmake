# Chapter 07's traced pixel: the bytes --trace-pixel prints are the pixel of the image the same
# run writes, and the figure it draws is the committed one.
#   cmake -D PROGRAM=... -D DIR=... -D PIXEL=X,Y -D PNG_TOOL=... -D FIGURE=docs/figures/NAME.svg -P traced_pixel.cmake
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
execute_process(COMMAND ${PROGRAM} --trace-pixel ${PIXEL} --out ${DIR}/traced.png
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --trace-pixel ${PIXEL} exited ${code}: ${err}")
endif()
if(NOT out MATCHES "bytes \\(([0-9]+), ([0-9]+), ([0-9]+)\\)")
  message(FATAL_ERROR "no bytes in what --trace-pixel printed:\n${out}")
endif()
set(printed "${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3}")
string(REPLACE "," ";" xy ${PIXEL})
list(GET xy 0 x)
list(GET xy 1 y)
execute_process(COMMAND ${PNG_TOOL} pixel ${DIR}/traced.png ${x} ${y} RESULT_VARIABLE code
                OUTPUT_VARIABLE drawn OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT code EQUAL 0 OR NOT drawn STREQUAL printed)
  message(FATAL_ERROR "--trace-pixel printed bytes ${printed}, the image has ${drawn} at (${x}, ${y})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/traced-trace.svg ${FIGURE} RESULT_VARIABLE differs)
if(NOT differs EQUAL 0)
  message(FATAL_ERROR "${FIGURE} is not what the program draws now: refresh it from ${PROGRAM} --trace-pixel ${PIXEL} (NAME-trace.svg)")
endif()
message(STATUS "pixel (${x}, ${y}): printed and drawn ${printed}")
