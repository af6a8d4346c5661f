# One line of tests/programs/bad_inputs.txt, tried on one program:
#   cmake -D PROGRAM=path -D NAME=chapter -D WORKDIR=dir -D EXIT=N -D "ARGS=a b"
#         -D "MESSAGE=PROGRAM: error: ..." -D SETUP=setup -D SOURCE=source_tree
#         -D PRIVATE_DEV=tests/programs/private_dev.sh -P bad_input.cmake
# (or one line of tests/programs/bad_cases.txt, the same format).
# Passes when the program exits EXIT with nothing on stdout and exactly MESSAGE (PROGRAM
# replaced by NAME) as its one line on stderr, and WORKDIR holds nothing but the setup.
# A command that names a path in /dev runs with a /dev of its own (private_dev.sh), which
# must hold afterwards what it held before: a program that wrongly wrote beside a device
# or renamed over one fails the test without touching the machine's /dev.
# An immutable file left by an interrupted run would stop the folder's removal.
if(EXISTS ${WORKDIR})
  execute_process(COMMAND chattr -R -i ${WORKDIR} OUTPUT_QUIET ERROR_QUIET)
endif()
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
string(REPLACE "PROGRAM" "${NAME}" expected "${MESSAGE}")
string(REPLACE "PROGRAM" "${NAME}" ARGS "${ARGS}")
separate_arguments(args UNIX_COMMAND "${ARGS}")

set(keep "")        # what the setup made: the only things allowed in WORKDIR afterwards
set(earlier "")     # an image that must stay byte-identical
set(prefix "")      # a wrapper around the command (a file size limit, a redirection)
set(user "")        # another user to run it as (setpriv)
set(session "")     # a session of its own, without a terminal (setsid)
set(immutable "")   # files made immutable, made mutable again after the run

# Root is not stopped by permissions: a row about them runs the program as the unprivileged
# user "nobody" (setpriv, util-linux), for whom the mode bits count.
macro(raystep_run_as_nobody)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(uid STREQUAL "0")
    find_program(SETPRIV setpriv)
    if(NOT SETPRIV)
      # tests/cmake/bad_input.cmake marks this output as a skip (SKIP_REGULAR_EXPRESSION).
      message("SKIP: running as root without setpriv: permissions would not stop the write")
      return()
    endif()
    set(user ${SETPRIV} --reuid=65534 --regid=65534 --clear-groups)
    # A build folder inside a private one (mktemp -d makes it 0700) is out of nobody's reach.
    execute_process(COMMAND ${user} test -x ${WORKDIR} RESULT_VARIABLE reachable)
    if(NOT reachable EQUAL 0)
      message("SKIP: the user nobody cannot reach ${WORKDIR} (a folder above it is private)")
      return()
    endif()
  elseif(NOT item STREQUAL "readonly")
    message("SKIP: not root: the files of another user cannot be made here")
    return()
  endif()
endmacro()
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
  elseif(item MATCHES "^only:")
    # Registered for that chapter only (tests/cmake/bad_input.cmake): nothing to do here.
  elseif(item MATCHES "^dir:(.+)$")
    file(MAKE_DIRECTORY ${WORKDIR}/${CMAKE_MATCH_1})
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item MATCHES "^link:([^=]+)=(.+)$")
    file(CREATE_LINK ${CMAKE_MATCH_2} ${WORKDIR}/${CMAKE_MATCH_1} SYMBOLIC)
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item MATCHES "^fifo:(.+)$")
    execute_process(COMMAND mkfifo ${WORKDIR}/${CMAKE_MATCH_1} RESULT_VARIABLE failed)
    if(failed)
      message(FATAL_ERROR "mkfifo ${CMAKE_MATCH_1} failed")
    endif()
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item MATCHES "^blockdev:(.+)$")
    # A block device node (the loop device's numbers, 7 0): never opened, only looked at.
    execute_process(COMMAND mknod ${WORKDIR}/${CMAKE_MATCH_1} b 7 0 RESULT_VARIABLE failed
                    ERROR_QUIET)
    if(failed)
      message("SKIP: cannot make a block device node here (mknod needs root)")
      return()
    endif()
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item MATCHES "^immutable:(.+)$")
    # An earlier file that nobody, not even root, may replace (chattr +i, ext4, tmpfs, ...).
    file(WRITE ${WORKDIR}/${CMAKE_MATCH_1} "{}\n")
    execute_process(COMMAND chattr +i ${WORKDIR}/${CMAKE_MATCH_1} RESULT_VARIABLE failed
                    ERROR_QUIET)
    if(failed)
      message("SKIP: chattr +i does not work here (needs root and a file system that has it)")
      return()
    endif()
    list(APPEND keep ${CMAKE_MATCH_1})
    list(APPEND immutable ${WORKDIR}/${CMAKE_MATCH_1})
  elseif(item MATCHES "^stdout:(full|closed)$")
    # The report's stdout on a full disk, or closed (as `>&-` leaves it).
    if(CMAKE_MATCH_1 STREQUAL "full")
      set(prefix /bin/sh -c "exec \"$0\" \"$@\" >/dev/full")
    else()
      set(prefix /bin/sh -c "exec \"$0\" \"$@\" >&-")
    endif()
  elseif(item MATCHES "^readonly:(.+)$")
    set(item readonly)
    raystep_run_as_nobody()
    file(MAKE_DIRECTORY ${WORKDIR}/${CMAKE_MATCH_1})
    file(CHMOD ${WORKDIR}/${CMAKE_MATCH_1} DIRECTORY_PERMISSIONS OWNER_READ OWNER_EXECUTE)
    list(APPEND keep ${CMAKE_MATCH_1})
  elseif(item STREQUAL "nobody" OR item STREQUAL "sticky")
    # A folder shared with another user: anyone may write it (sticky: as /tmp, where only a
    # file's owner may remove or replace it); the setup's files are root's, the run nobody's.
    raystep_run_as_nobody()
    if(item STREQUAL "sticky")
      execute_process(COMMAND chmod 1777 ${WORKDIR})
    else()
      execute_process(COMMAND chmod 0777 ${WORKDIR})
    endif()
  elseif(item MATCHES "^open:(.+)$")
    # A file of the setup that anyone may read and write (chmod 0666).
    execute_process(COMMAND chmod 0666 ${WORKDIR}/${CMAKE_MATCH_1})
  elseif(item STREQUAL "notty")
    set(session setsid -w)
  elseif(item MATCHES "^earlier:(.+)$")
    set(earlier ${CMAKE_MATCH_1})
    # 4x4: unlike the 8x8 images the rows draw, so that a replaced image cannot look unchanged.
    execute_process(COMMAND ${PROGRAM} --size 4x4 --out ${earlier} --quiet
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

set(dev "")
set(dev_list ${WORKDIR}.dev-after)
file(REMOVE ${dev_list})
if("${ARGS}" MATCHES "/dev/")
  set(dev ${PRIVATE_DEV} ${dev_list})
endif()
# A time limit: a program that waits for ever (a pipe nobody reads) fails instead of hanging.
execute_process(COMMAND ${dev} ${session} ${user} ${prefix} ${PROGRAM} ${args} WORKING_DIRECTORY ${WORKDIR}
                TIMEOUT 300 RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
foreach(file IN LISTS immutable)
  execute_process(COMMAND chattr -i ${file})
endforeach()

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
    if(file MATCHES "\\.tmp-|\\.raystep-" OR size EQUAL 0 OR file MATCHES "^x\\.(png|json)$" OR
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
if(EXISTS ${dev_list})
  file(STRINGS ${dev_list} dev_after)
  if(NOT "${dev_after}" STREQUAL "fd l;full c;null c;random c;stderr l;stdin l;stdout l;tty c;urandom c;zero c")
    string(APPEND problems "the private /dev holds afterwards: ${dev_after}\n")
  endif()
endif()
if(problems)
  message(FATAL_ERROR "${shown}\n${problems}--- stdout:\n${out}--- stderr:\n${err}")
endif()
message(STATUS "${shown}: exit ${code}, ${err}")
