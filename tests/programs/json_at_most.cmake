# Runs PROGRAM with ARGS and --json, and checks that the number under KEY in its JSON is at
# most LIMIT (for example peak_rss_mb: what a frame's memory must stay under). Usage:
#   cmake -D PROGRAM=P "-D ARGS=..." -D DIR=D -D KEY=K -D LIMIT=N [-D PARENT_MB=M] -P json_at_most.cmake
# With PARENT_MB, the program is started by a shell that first holds M MB and then execs it:
# what the program reports of its memory must be its own, not its parent's.
file(MAKE_DIRECTORY ${DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")
set(launch "")
if(PARENT_MB)
  math(EXPR bytes "${PARENT_MB} * 1000000")
  set(launch sh -c "held=$(head -c ${bytes} /dev/zero | tr '\\0' x)\; exec \"$0\" \"$@\"")
endif()
execute_process(COMMAND ${launch} ${PROGRAM} ${args} --quiet --out ${DIR}/image.png --json ${DIR}/report.json
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} ${ARGS}: exit ${code}: ${err}")
endif()
file(READ ${DIR}/report.json json)
string(JSON value GET "${json}" ${KEY})
if(value GREATER LIMIT)
  message(FATAL_ERROR "${KEY} is ${value}, more than ${LIMIT}")
endif()
message(STATUS "${KEY} ${value} (at most ${LIMIT})")
