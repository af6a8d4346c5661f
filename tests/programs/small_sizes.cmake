# A chapter program draws every legal size, however small or odd: exit 0, nothing on
# stderr, and a valid PNG of that size each time (a 1-pixel-high image has cells, rows and
# labels of zero or negative size in any layout computed by division).
#   cmake -D PROGRAM=... -D NAME=... -D DIR=... -D PNG_TOOL=... -D "SIZES=1x1 1x2 ..." -P small_sizes.cmake
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
separate_arguments(sizes UNIX_COMMAND "${SIZES}")
set(problems "")
foreach(size IN LISTS sizes)
  string(REPLACE "x" ";" sides ${size})
  list(GET sides 0 width)
  list(GET sides 1 height)
  execute_process(COMMAND ${PROGRAM} --size ${size} --out ${DIR}/${size}.png --quiet
                  WORKING_DIRECTORY ${DIR} TIMEOUT 600
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0 OR NOT err STREQUAL "")
    string(APPEND problems "--size ${size}: exit ${code}\n${err}\n")
    continue()
  endif()
  execute_process(COMMAND ${PNG_TOOL} check ${DIR}/${size}.png ${width} ${height}
                  RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    string(APPEND problems "--size ${size}: not a valid ${size} PNG: ${err}\n")
  endif()
endforeach()
if(problems)
  message(FATAL_ERROR "${NAME}:\n${problems}")
endif()
message(STATUS "${NAME}: drew ${SIZES}")
