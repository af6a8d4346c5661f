# Chapter 08's reference cache holds regular files only, and only from runs that succeed:
#   - a FIFO in the place of the cached reference is not opened (a plain open would wait for
#     a writer for ever): the reference is computed, the report says why it was not cached,
#     and the FIFO stays a FIFO;
#   - an entry that links to /dev/null is not read, not written, and not reported as cached;
#   - a run that fails after computing the reference (its JSON into /dev/full) leaves no new
#     file in the cache folder, and removes the cache folder it made.
#   cmake -D PROGRAM=... -D DIR=... -P reference_cache_kinds.cmake
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR}/cache)
set(entry ${DIR}/cache/gallery-24x18-16.ref)

function(run expected_code out_var)
  execute_process(COMMAND ${PROGRAM} --size 24x18 --reference-spp 16 ${ARGN} --out ${DIR}/x.png
                  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT "${code}" STREQUAL "${expected_code}")
    message(FATAL_ERROR "${ARGN}: exited '${code}', expected ${expected_code} (a timeout: the run waited)\n${out}${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_not_cached out what)
  if(NOT out MATCHES "reference render time \\(0: cached\\) +~ [0-9.e+]*[1-9][0-9.e+]* ms")
    message(FATAL_ERROR "the reference was not computed:\n${out}")
  endif()
  if(NOT out MATCHES "reference not cached +not cached: [^\n]*gallery-24x18-16.ref is ${what}, not a regular file\n")
    message(FATAL_ERROR "expected 'not cached: ... is ${what}, not a regular file' in:\n${out}")
  endif()
endfunction()

execute_process(COMMAND mkfifo ${entry} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "mkfifo failed")
endif()
run(0 out --reference-cache ${DIR}/cache)
expect_not_cached("${out}" "a pipe \\(FIFO\\)")
execute_process(COMMAND test -p ${entry} RESULT_VARIABLE still_fifo)
if(NOT still_fifo EQUAL 0)
  message(FATAL_ERROR "the FIFO was replaced")
endif()
file(REMOVE ${entry})

file(CREATE_LINK /dev/null ${entry} SYMBOLIC)
run(0 out --reference-cache ${DIR}/cache)
expect_not_cached("${out}" "a device")
run(0 again --reference-cache ${DIR}/cache)  # not cached the first time: computed again
expect_not_cached("${again}" "a device")
file(READ_SYMLINK ${entry} target)
if(NOT target STREQUAL "/dev/null")
  message(FATAL_ERROR "the link to /dev/null now leads to '${target}'")
endif()
file(REMOVE ${entry})

run(1 out --reference-cache ${DIR}/cache --json /dev/full)
file(GLOB left RELATIVE ${DIR}/cache ${DIR}/cache/* ${DIR}/cache/.*)
if(left)
  message(FATAL_ERROR "a failed run left in the cache: ${left}")
endif()
run(1 out --reference-cache ${DIR}/new-cache --json /dev/full)
if(EXISTS ${DIR}/new-cache)
  message(FATAL_ERROR "a failed run left the cache folder it made")
endif()
run(0 out --reference-cache ${DIR}/new-cache)
if(NOT EXISTS ${DIR}/new-cache/gallery-24x18-16.ref)
  message(FATAL_ERROR "a run that succeeds cached nothing:\n${out}")
endif()
message(STATUS "a FIFO and a link to /dev/null left alone and not cached; a failed run left the cache as it was")
