# Chapter 11's window under Xvfb: a scripted sequence of keys, a mouse drag and P pushed into
# SDL's queue, then a pushed quit. The run must exit 0, write one screenshot that matches the
# headless render of the same events (within the image tolerance: at most 1 level on 0.05 %
# of pixels), report at most two frames from an input to its picture, and leave nothing else.
# With -D UNWRITABLE=ON the screenshot cannot be written (the window runs under `ulimit -f 8`,
# SIGXFSZ ignored: a write past 8 KB fails): one line on stderr, the window goes on until Esc,
# nothing is left in the folder, and the run ends with exit code 1.
#   cmake -D PROGRAM=... -D XVFB_RUN=... -D PNG_TOOL=... -D DIR=... [-D UNWRITABLE=ON] -P live_window.cmake
file(REMOVE_RECURSE ${DIR})
# xvfb-run keeps its display's cookie in a file of ours beside DIR (-f), not in a temporary
# folder of its own, whose removal can fail after the program has ended (exit 5).
file(REMOVE ${DIR}.Xauthority)
file(MAKE_DIRECTORY ${DIR}/shots)
# Two steps ahead, a turn right and up, a step right, a wider view (the headless run replays
# these), then, in the window only, a screenshot.
set(moves "3 key w\n3 key up\n4 drag 60 -20\n5 key d\n5 key plus\n")
file(WRITE ${DIR}/moves.txt "${moves}")
file(WRITE ${DIR}/events.txt "${moves}8 key p\n")
# The first run ends with a pushed quit (what closing the window sends), the other with Esc.
if(UNWRITABLE)
  file(APPEND ${DIR}/events.txt "14 key escape\n")
else()
  file(APPEND ${DIR}/events.txt "14 quit\n")
endif()
set(limit)
set(expected_code 0)
if(UNWRITABLE)
  set(limit bash -c "trap '' XFSZ && ulimit -f 8 && exec \"$0\" \"$@\"")
  set(expected_code 1)
endif()
execute_process(COMMAND ${XVFB_RUN} -a -f ${DIR}.Xauthority ${limit} ${PROGRAM} --window --size 320x240 --events ${DIR}/events.txt
                        --passes 1 --shots ${DIR}/shots --json ${DIR}/window.json
                WORKING_DIRECTORY ${DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
if(NOT code EQUAL expected_code)
  message(FATAL_ERROR "the window run exited ${code}, expected ${expected_code}\n${out}${err}")
endif()
file(READ ${DIR}/window.json json)
string(JSON input_frames GET "${json}" input_frames)
string(JSON screenshots GET "${json}" screenshots)
if(input_frames LESS 1 OR input_frames GREATER 2)
  message(FATAL_ERROR "an input took ${input_frames} frames to reach the picture (at most 2)")
endif()
if(UNWRITABLE)
  string(REGEX MATCHALL "[^\n]+" lines "${err}")
  list(LENGTH lines count)
  if(NOT count EQUAL 1 OR NOT err MATCHES "^11_live: error: cannot write .*shots/11_live-shot-001.png: File too large")
    message(FATAL_ERROR "expected one line on stderr about the screenshot, got:\n${err}")
  endif()
  if(NOT screenshots EQUAL 0)
    message(FATAL_ERROR "the report counts ${screenshots} screenshots written")
  endif()
  file(GLOB left RELATIVE ${DIR}/shots ${DIR}/shots/* ${DIR}/shots/.*)
  if(left)
    message(FATAL_ERROR "the failed screenshot left: ${left}")
  endif()
  message(STATUS "the screenshot failed with: ${err}the window went on to its quit")
  return()
endif()
file(GLOB written RELATIVE ${DIR}/shots ${DIR}/shots/*)
if(NOT written STREQUAL "11_live-shot-001.png" OR NOT screenshots EQUAL 1)
  message(FATAL_ERROR "expected one screenshot, found: '${written}' (report: ${screenshots})")
endif()
# The same events headless: the frames after the last camera change show the same camera.
execute_process(COMMAND ${PROGRAM} --size 320x240 --events ${DIR}/moves.txt --frames 10 --passes 1
                        --out ${DIR}/headless.png --quiet RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the headless run exited ${code}: ${err}")
endif()
execute_process(COMMAND ${PNG_TOOL} diff ${DIR}/shots/11_live-shot-001.png ${DIR}/headless.png 1 0.0005
                RESULT_VARIABLE code OUTPUT_VARIABLE diff)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the screenshot is not the headless picture: ${diff}")
endif()
# ... and the events did move the camera: the seed's view is another picture.
execute_process(COMMAND ${PROGRAM} --size 320x240 --frames 1 --out ${DIR}/seed.png --quiet RESULT_VARIABLE code)
execute_process(COMMAND ${PNG_TOOL} diff ${DIR}/seed.png ${DIR}/headless.png 1 0.0005 RESULT_VARIABLE same
                OUTPUT_QUIET)
if(NOT code EQUAL 0 OR same EQUAL 0)
  message(FATAL_ERROR "the scripted events left the seed's picture unchanged")
endif()
file(REMOVE ${DIR}/seed.png)
file(GLOB left RELATIVE ${DIR} ${DIR}/* ${DIR}/.*)
list(SORT left)
if(NOT left STREQUAL "events.txt;headless.png;moves.txt;shots;window.json")
  message(FATAL_ERROR "files left in the run's folder: ${left}")
endif()
message(STATUS "${diff}; input to picture in ${input_frames} frame(s)")
