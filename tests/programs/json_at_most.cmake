# Runs PROGRAM with ARGS and --json, and checks that the number under KEY in its JSON is at
# most LIMIT (for example peak_rss_mb: what a frame's memory must stay under). Usage:
#   cmake -D PROGRAM=P "-D ARGS=..." -D DIR=D -D KEY=K -D LIMIT=N -P json_at_most.cmake
file(MAKE_DIRECTORY ${DIR})
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${args} --quiet --out ${DIR}/image.png --json ${DIR}/report.json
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
