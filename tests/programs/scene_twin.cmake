# A built-in scene and its twin in scenes/ (or a scene file the program wrote itself) must draw
# the same image, byte for byte, and count the same: every count (a whole number) of the two
# --json reports is equal, and the reports have the same keys but the file the twin drew.
# Measured numbers (times, rates) differ between any two runs, so they are not compared.
#   cmake -D PROGRAM=path -D DIR=dir -D SIZE=WxH -D "A=--scene bench" -D "B=--scene-file scenes/bench.json"
#         [-D "WRITE=--scene random500"] -D SOURCE=source_tree -P scene_twin.cmake
# With WRITE, the program first writes that scene as a file (--write-scene-file), and B names
# it WRITTEN. A and B run in SOURCE, so that scenes/ is found as the pages name it.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
separate_arguments(args_a UNIX_COMMAND "${A}")
string(REPLACE "WRITTEN" "${DIR}/written.json" B "${B}")
separate_arguments(args_b UNIX_COMMAND "${B}")
if(WRITE)
  separate_arguments(args_write UNIX_COMMAND "${WRITE}")
  execute_process(COMMAND ${PROGRAM} ${args_write} --write-scene-file ${DIR}/written.json --quiet
                  WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 0 OR NOT EXISTS ${DIR}/written.json)
    message(FATAL_ERROR "${PROGRAM} ${WRITE} --write-scene-file exited ${code}: ${err}")
  endif()
endif()
foreach(run a b)
  execute_process(COMMAND ${PROGRAM} ${args_${run}} --size ${SIZE} --frames 1 --json ${DIR}/${run}.json
                          --out ${DIR}/${run}.png --quiet
                  WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} ${args_${run}} exited ${code}: ${err}")
  endif()
  file(READ ${DIR}/${run}.json json_${run})
  file(SHA256 ${DIR}/${run}.png png_${run})
endforeach()
if(NOT png_a STREQUAL png_b)
  message(FATAL_ERROR "'${A}' and '${B}' drew different images (${DIR}/a.png, ${DIR}/b.png)")
endif()

# Keys that differ between two runs of one command, or name the run's files.
set(not_compared "_ms$|_mb$|^fps$|per_second|^image$|^scene_file$|^reference$")
string(JSON count_a LENGTH "${json_a}")
string(JSON count_b LENGTH "${json_b}")
math(EXPR last_a "${count_a} - 1")
set(compared 0)
foreach(i RANGE ${last_a})
  string(JSON key MEMBER "${json_a}" ${i})
  if(key MATCHES "${not_compared}")
    continue()
  endif()
  string(JSON value_a GET "${json_a}" ${key})
  string(JSON value_b ERROR_VARIABLE missing GET "${json_b}" ${key})
  if(missing)
    message(FATAL_ERROR "${key}: ${value_a} from '${A}', missing from '${B}'")
  endif()
  if(NOT value_a MATCHES "^-?[0-9]+$")
    continue()
  endif()
  if(NOT value_a STREQUAL value_b)
    message(FATAL_ERROR "${key}: ${value_a} from '${A}', ${value_b} from '${B}'")
  endif()
  math(EXPR compared "${compared} + 1")
endforeach()
# The twin's report has the same keys, and one more: the file it drew.
math(EXPR expected_b "${count_a} + 1")
if(NOT count_b EQUAL expected_b)
  message(FATAL_ERROR "'${B}' reports ${count_b} keys, '${A}' ${count_a}: expected one more (scene_file)")
endif()
message(STATUS "the same ${SIZE} image (sha256 ${png_a}) and ${compared} equal counts")
