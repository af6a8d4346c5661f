# A long run shows its progress line on a terminal, and nothing of it elsewhere:
#   cmake -D PROGRAM=... -D NAME=... -D DIR=... "-D ARGS=--frames 400" "-D LINE=frame [0-9]+ of 400"
#         -P progress.cmake
# ARGS must make a run of a good fraction of a second: the runs here set
# RAYSTEP_PROGRESS_AFTER_MS=100, so the line appears after a tenth of a second rather than a
# whole one, and a fast machine still shows it. LINE is a regular expression for the line's
# text after the program's name. The run under a pseudo-terminal
# (script(1), bsdutils) must show "\rNAME: LINE" and end with the line erased; the same run
# with stderr a pipe must print nothing to stderr. The image and the report are the same in
# both (the line is never on stdout).
# To register another long mode: one raystep_progress_test in tests/cmake/programs.cmake, with
# its ARGS and LINE.
find_program(SCRIPT script)
if(NOT SCRIPT)
  message("SKIP: no script(1) (bsdutils) to give the program a terminal")
  return()
endif()
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")

# Under a terminal: script runs the command through sh -c, so quote every word for sh.
set(command "exec '${PROGRAM}'")
foreach(arg IN LISTS args)
  string(APPEND command " '${arg}'")
endforeach()
# The report goes to a file, stderr stays on the terminal: the typescript is stderr alone.
string(APPEND command " >tty.out")
execute_process(COMMAND ${CMAKE_COMMAND} -E env RAYSTEP_PROGRESS_AFTER_MS=100
                        ${SCRIPT} -q -e -c "${command}" typescript WORKING_DIRECTORY ${DIR}
                TIMEOUT 900 RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${NAME} ${ARGS} under a terminal exited ${code}")
endif()
file(READ ${DIR}/typescript shown)
# CMake's regular expressions do not see "\r" reliably (and file(READ) takes "\r\n" as a
# line end): mark each one first. Then drop script(1)'s own first and last lines
# ("Script started on ...", "Script done on ..."), keeping the line end before the last.
string(REPLACE "\r" "<CR>" shown "${shown}")
string(REGEX REPLACE "^Script started[^\n]*\n" "" shown "${shown}")
string(REGEX REPLACE "Script done[^\n]*\n?$" "" shown "${shown}")
if(NOT shown MATCHES "<CR>${NAME}: ${LINE}")
  message(FATAL_ERROR "no progress line '${NAME}: ${LINE}' on the terminal; it showed:\n${shown}")
endif()
# Erased at the end: the last thing on the terminal is "\r", spaces, "\r".
if(NOT shown MATCHES "<CR> +(<CR>|\n)$")
  message(FATAL_ERROR "the progress line was not erased at the end; the terminal ends with:\n${shown}")
endif()

# Without a terminal: nothing on stderr.
execute_process(COMMAND ${CMAKE_COMMAND} -E env RAYSTEP_PROGRESS_AFTER_MS=100
                        ${PROGRAM} ${args} WORKING_DIRECTORY ${DIR} TIMEOUT 900
                RESULT_VARIABLE code OUTPUT_FILE ${DIR}/pipe.out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "${NAME} ${ARGS} with stderr a pipe: exit ${code}, stderr:\n${err}")
endif()
file(READ ${DIR}/tty.out tty_report)
string(FIND "${tty_report}" "\r" carriage_return)
if(NOT carriage_return EQUAL -1)
  message(FATAL_ERROR "the progress line reached stdout:\n${tty_report}")
endif()
string(LENGTH "${shown}" length)
message(STATUS "${NAME} ${ARGS}: the progress line on a terminal (${length} bytes), none in a pipe")
