# Chapter 12's --window under Xvfb: chapter 11's window drawing chapter 12's scene in packets.
# With the camera left where it starts and no refinement, a screenshot (P) must be the chapter's
# own picture at that size, which it draws one ray at a time, byte for byte; a drag then turns
# the camera and a second screenshot must show another picture. The run must exit 0 on its
# scripted quit, with two screenshots, and leave nothing else.
#   cmake -D PROGRAM=... -D XVFB_RUN=... -D PNG_TOOL=... -D DIR=... -P triangles_window.cmake
file(REMOVE_RECURSE ${DIR})
# xvfb-run keeps its display's cookie in a file of ours beside DIR (-f), not in a temporary
# folder of its own, whose removal can fail after the program has ended (exit 5).
file(REMOVE ${DIR}.Xauthority)
file(MAKE_DIRECTORY ${DIR}/shots)
file(WRITE ${DIR}/events.txt "2 key p\n4 drag 80 0\n6 key p\n10 quit\n")
execute_process(COMMAND ${XVFB_RUN} -a -f ${DIR}.Xauthority ${PROGRAM} --window --size 160x120 --events ${DIR}/events.txt --passes 1
                        --shots ${DIR}/shots --json ${DIR}/window.json --quiet
                WORKING_DIRECTORY ${DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the window run exited ${code}, expected 0\n${out}${err}")
endif()
file(READ ${DIR}/window.json json)
string(JSON screenshots GET "${json}" screenshots)
file(GLOB written RELATIVE ${DIR}/shots ${DIR}/shots/*)
list(SORT written)
if(NOT written STREQUAL "12_triangles-shot-001.png;12_triangles-shot-002.png" OR NOT screenshots EQUAL 2)
  message(FATAL_ERROR "expected two screenshots, found: '${written}' (report: ${screenshots})")
endif()
execute_process(COMMAND ${PROGRAM} --size 160x120 --frames 1 --out ${DIR}/still.png --quiet
                WORKING_DIRECTORY ${DIR} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the still picture's run exited ${code}: ${err}")
endif()
execute_process(COMMAND ${PNG_TOOL} diff ${DIR}/shots/12_triangles-shot-001.png ${DIR}/still.png 0 0
                RESULT_VARIABLE code OUTPUT_VARIABLE diff)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the window's first screenshot is not the chapter's picture: ${diff}")
endif()
execute_process(COMMAND ${PNG_TOOL} diff ${DIR}/shots/12_triangles-shot-002.png ${DIR}/still.png 1 0.0005
                RESULT_VARIABLE same OUTPUT_QUIET)
if(same EQUAL 0)
  message(FATAL_ERROR "the drag left the picture unchanged")
endif()
file(REMOVE ${DIR}/still.png ${DIR}/still-leaks.png ${DIR}/still-terminator.png ${DIR}/still-boxes.png)
file(GLOB left RELATIVE ${DIR} ${DIR}/* ${DIR}/.*)
list(SORT left)
if(NOT left STREQUAL "events.txt;shots;window.json")
  message(FATAL_ERROR "files left in the run's folder: ${left}")
endif()
message(STATUS "${diff}")
