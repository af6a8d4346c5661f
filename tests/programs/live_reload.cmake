# Chapter 11's window under Xvfb, started with --scene-file scene.json (chapter 07's gallery,
# copied into DIR), and F5 pressed after the file has changed. A watcher beside the window
# waits for the first screenshot (the gallery drawn), then replaces scene.json:
#   MODE=swap    with the bench scene and a camera of its own: after F5 the window draws the
#                bench from the view it had (the seed's), and after R from the file's camera;
#                each screenshot is the headless picture of the same scene and camera;
#   MODE=broken  with a file that has a typo in a key: after F5 the window goes on with the
#                gallery (the next screenshot is the first one again), stderr holds exactly the
#                line `11_live --scene-file scene.json` gives for it, and the run exits 0.
# F5 comes 300 frames after the first screenshot (five seconds at the window's 60 redraws a
# second): time enough for the watcher, which polls every 20 ms.
#   cmake -D PROGRAM=... -D XVFB_RUN=... -D PNG_TOOL=... -D SOURCE=... -D DIR=... -D MODE=swap|broken
#         -P live_reload.cmake
file(REMOVE_RECURSE ${DIR})
# xvfb-run keeps its display's cookie in a file of ours beside DIR (-f), not in a temporary
# folder of its own, whose removal can fail after the program has ended (exit 5).
file(REMOVE ${DIR}.Xauthority)
file(MAKE_DIRECTORY ${DIR}/shots)
file(COPY_FILE ${SOURCE}/scenes/gallery.json ${DIR}/scene.json)
set(size 160x120)
if(MODE STREQUAL "swap")
  file(READ ${SOURCE}/scenes/bench.json bench)
  string(REGEX REPLACE "^{" "{\n  \"camera\": {\"eye\": [-250, -150, -450], \"look_at\": [0, 0, 100], \"fov\": 80},"
         bench "${bench}")
  file(WRITE ${DIR}/next.json "${bench}")
  file(COPY_FILE ${DIR}/next.json ${DIR}/bench-with-camera.json)
  file(WRITE ${DIR}/events.txt "0 key p\n300 key f5\n302 key p\n304 key r\n306 key p\n310 quit\n")
else()
  file(COPY_FILE ${SOURCE}/tests/programs/scene_files/unknown-key.json ${DIR}/next.json)
  file(WRITE ${DIR}/events.txt "0 key p\n300 key f5\n302 key p\n306 quit\n")
endif()

# The window's stdout (its report, also in window.json) goes through the watcher, which reads
# it to the end so that both finish together.
set(watch "n=0; while [ ! -e shots/11_live-shot-001.png ] && [ $n -lt 3000 ]; do sleep 0.02; n=$((n+1)); done; \
mv next.json scene.json; cat >/dev/null")
execute_process(COMMAND ${XVFB_RUN} -a -f ${DIR}.Xauthority ${PROGRAM} --window --size ${size} --passes 1 --scene-file scene.json
                        --events events.txt --shots shots --json window.json
                COMMAND sh -c "${watch}"
                WORKING_DIRECTORY ${DIR} RESULTS_VARIABLE codes ERROR_VARIABLE err TIMEOUT 120)
if(NOT codes STREQUAL "0;0")
  message(FATAL_ERROR "the window run and its watcher exited ${codes}\n${err}")
endif()
file(READ ${DIR}/window.json json)
string(JSON scene_file GET "${json}" scene_file)
string(JSON reloads GET "${json}" reloads)
string(JSON failed_reloads GET "${json}" failed_reloads)
if(NOT scene_file STREQUAL "scene.json (gallery)")
  message(FATAL_ERROR "the report's scene file is '${scene_file}', expected 'scene.json (gallery)'")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/same_picture.cmake)

same_picture(11_live-shot-001.png ${size} "--scene-file ${SOURCE}/scenes/gallery.json")
if(MODE STREQUAL "swap")
  if(NOT err STREQUAL "" OR NOT reloads EQUAL 1 OR NOT failed_reloads EQUAL 0)
    message(FATAL_ERROR "expected one reload and nothing on stderr, got ${reloads} reload(s), "
                        "${failed_reloads} refused, stderr:\n${err}")
  endif()
  execute_process(COMMAND ${PNG_TOOL} diff ${DIR}/shots/11_live-shot-001.png ${DIR}/shots/11_live-shot-002.png 1 0.0005
                  RESULT_VARIABLE same OUTPUT_QUIET)
  if(same EQUAL 0)
    message(FATAL_ERROR "after F5 the window still draws the first scene (did the watcher replace the file "
                        "after F5? it had 300 frames)")
  endif()
  same_picture(11_live-shot-002.png ${size} "--scene-file ${SOURCE}/scenes/bench.json")  # the view kept: the seed's
  same_picture(11_live-shot-003.png ${size} "--scene-file bench-with-camera.json")      # R: the file's camera
  message(STATUS "F5 drew the new file from the same view, R moved to its camera")
else()
  # The line the command line gives for the same file, word for word.
  execute_process(COMMAND ${PROGRAM} --size ${size} --frames 1 --scene-file scene.json --out never.png
                  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE expected)
  if(NOT code EQUAL 2 OR NOT out STREQUAL "" OR NOT expected MATCHES "^11_live: error: scene.json: line [^\n]+\n$")
    message(FATAL_ERROR "the command line with the broken file: exit ${code}, stderr: ${expected}")
  endif()
  if(NOT err STREQUAL expected)
    message(FATAL_ERROR "the window's stderr after F5 on the broken file:\n${err}expected exactly:\n${expected}")
  endif()
  if(NOT reloads EQUAL 0 OR NOT failed_reloads EQUAL 1)
    message(FATAL_ERROR "the report counts ${reloads} reload(s) and ${failed_reloads} refused, expected 0 and 1")
  endif()
  same_picture(11_live-shot-002.png ${size} "--scene-file ${SOURCE}/scenes/gallery.json")  # the old scene kept
  message(STATUS "F5 on a broken file: '${err}' and the gallery kept; exit 0")
endif()
file(GLOB left RELATIVE ${DIR} ${DIR}/* ${DIR}/.*)
list(SORT left)
set(expected_left "events.txt;scene.json;shots;window.json")
if(MODE STREQUAL "swap")
  set(expected_left "bench-with-camera.json;events.txt;scene.json;shots;window.json")
endif()
if(NOT left STREQUAL expected_left)
  message(FATAL_ERROR "files left in the run's folder: ${left}")
endif()
