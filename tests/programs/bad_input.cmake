# One line of tests/programs/bad_inputs.txt, tried on one program:
#   cmake -D PROGRAM=path -D NAME=chapter -D WORKDIR=dir -D EXIT=N -D "ARGS=a b"
#         -D "MESSAGE=PROGRAM: error: ..." -D SETUP=setup -D SOURCE=source_tree -P bad_input.cmake
# (or one line of tests/programs/bad_cases.txt, the same format).
# Passes when the program exits EXIT with nothing on stdout and exactly MESSAGE (PROGRAM
# replaced by NAME) as its one line on stderr, and WORKDIR holds nothing but the setup.
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
string(REPLACE "PROGRAM" "${NAME}" expected "${MESSAGE}")
separate_arguments(args UNIX_COMMAND "${ARGS}")

set(keep "")        # what the setup made: the only things allowed in WORKDIR afterwards
set(earlier "")     # an image that must stay byte-identical
set(prefix "")      # a wrapper around the command (a file size limit)
string(REPLACE "," ";" setup_items "${SETUP}")
foreach(item IN LISTS setup_items)
  if(item STREQUAL "-")
    continue()
  elseif(item MATCHES "^file:(.+)$")
    file(WRITE ${WORKDIR}/${CMAKE_MATCH_1} "a regular file, not a folder\n")
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item MATCHES "^empty:(.+)$")
    file(WRITE ${WORKDIR}/${CMAKE_MATCH_1} "")
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item MATCHES "^copy:(.+)$")
    # A file of the source tree (SOURCE), under its own name: the command names it bare.
    get_filename_component(copied ${CMAKE_MATCH_1} NAME)
    file(COPY_FILE ${SOURCE}/${CMAKE_MATCH_1} ${WORKDIR}/${copied})
    list(APPEND keep ${copied})
  elseif(item MATCHES "^readonly:(.+)$")
    execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(uid STREQUAL "0")
      # Root writes into a read-only folder anyway (CI runs as root): run the program as the
      # unprivileged user "nobody" (setpriv, util-linux), for whom the mode bits count.
      find_program(SETPRIV setpriv)
      if(NOT SETPRIV)
        # tests/CMakeLists.txt marks this output as a skip (SKIP_REGULAR_EXPRESSION).
        message("SKIP: running as root without setpriv: permissions would not stop the write")
        return()
      endif()
      set(prefix ${SETPRIV} --reuid=65534 --regid=65534 --clear-groups)
    endif()
    file(MAKE_DIRECTORY ${WORKDIR}/${CMAKE_MATCH_1})
    file(CHMOD ${WORKDIR}/${CMAKE_MATCH_1} DIRECTORY_PERMISSIONS OWNER_READ OWNER_EXECUTE)
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item MATCHES "^earlier:(.+)$")
    set(earlier ${CMAKE_MATCH_1})
    execute_process(COMMAND ${PROGRAM} --size 8x8 --out ${earlier} --quiet
                    WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE code)
    if(NOT code EQUAL 0)
      message(FATAL_ERROR "could not draw the earlier image ${earlier}")
    endif()
    file(SHA256 ${WORKDIR}/${earlier} earlier_hash)
    list(APPEND keep ${earlier})
  elseif(item MATCHES "^fsize:([0-9]+)$")
    # SIGXFSZ ignored (an ignored signal stays ignored across exec), so a write past the limit
    # fails with EFBIG instead of killing the program.
    # (Newlines, not semicolons, between the shell's commands: a ";" would split the list.)
    set(prefix /bin/sh -c "trap '' XFSZ\nulimit -f ${CMAKE_MATCH_1}\nexec \"$0\" \"$@\"")
  elseif(item MATCHES "^vmem:([0-9]+)$")
    if(DEFINED ENV{ASAN_OPTIONS})
      # AddressSanitizer reserves terabytes of address space for its shadow memory, so it
      # cannot start under a small ulimit -v (the asan test preset sets ASAN_OPTIONS).
      message("SKIP: under AddressSanitizer, which cannot run with a small ulimit -v")
      return()
    endif()
    set(prefix /bin/sh -c "ulimit -v ${CMAKE_MATCH_1}\nexec \"$0\" \"$@\"")
  else()
    message(FATAL_ERROR "unknown setup '${item}'")
  endif()
endforeach()

execute_process(COMMAND ${prefix} ${PROGRAM} ${args} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)

set(shown "${NAME} ${ARGS}")
set(problems "")
if(NOT "${code}" STREQUAL "${EXIT}")
  string(APPEND problems "exit code ${code}, expected ${EXIT}\n")
endif()
if(NOT out STREQUAL "")
  string(APPEND problems "stdout is not empty\n")
endif()
if(NOT err STREQUAL "${expected}\n")
  string(APPEND problems "stderr is not the one line\n  ${expected}\n")
endif()
file(GLOB_RECURSE left LIST_DIRECTORIES true RELATIVE ${WORKDIR} ${WORKDIR}/*)
list(REMOVE_ITEM left ${keep})
if(EXIT EQUAL 2)
  # Bad input is refused before any work: nothing at all may appear.
  if(left)
    string(APPEND problems "left behind: ${left}\n")
  endif()
else()
  # A failed write: no temporary file, no empty file, and neither the image nor the JSON the
  # command named. (A chapter's complete extra image, NN_slug-what.png, written before the
  # failure is not an error, just a file the run made.)
  foreach(file IN LISTS left)
    if(IS_DIRECTORY ${WORKDIR}/${file})
      string(APPEND problems "left behind: folder ${file}\n")
      continue()
    endif()
    file(SIZE ${WORKDIR}/${file} size)
    if(file MATCHES "\\.tmp-" OR size EQUAL 0 OR file MATCHES "^x\\.(png|json)$" OR
       file MATCHES "^${NAME}\\.(png|json)$")
      string(APPEND problems "left behind: ${file} (${size} bytes)\n")
    else()
      message(STATUS "also written: ${file} (${size} bytes)")
    endif()
  endforeach()
endif()
if(earlier)
  file(SHA256 ${WORKDIR}/${earlier} hash)
  if(NOT hash STREQUAL earlier_hash)
    string(APPEND problems "the earlier ${earlier} changed\n")
  endif()
endif()
if("${ARGS}" MATCHES "/dev/full")
  execute_process(COMMAND test -c /dev/full RESULT_VARIABLE not_device)
  if(not_device)
    string(APPEND problems "/dev/full is no longer a character device\n")
  endif()
endif()
if(problems)
  message(FATAL_ERROR "${shown}\n${problems}--- stdout:\n${out}--- stderr:\n${err}")
endif()
message(STATUS "${shown}: exit ${code}, ${err}")
