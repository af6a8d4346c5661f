include(${doctest_DIR}/doctest.cmake)

# ---- Unit tests: every tests/unit/test_*.cpp, one doctest binary, each TEST_CASE a CTest test.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(raystep_tests unit/main.cpp ${unit_sources})
target_link_libraries(raystep_tests PRIVATE raystep_common doctest::doctest)
# test_intersection.cpp: chapter 03's binary128 reference takes its square root from libquadmath.
target_link_libraries(raystep_tests PRIVATE quadmath)
target_compile_definitions(raystep_tests PRIVATE RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(raystep_tests ADD_LABELS 1 PROPERTIES FIXTURES_REQUIRED outside_writes)

# ---- Every common/ header compiles on its own (it includes what it uses). One generated
# source per header, also what clang-tidy and cppcheck read common/ through (tests/tools/analyse.sh).
file(GLOB common_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/common/*/*.hpp)
set(header_sources "")
foreach(header IN LISTS common_headers)
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${header})   # common/DIR/NAME.hpp
  string(REGEX REPLACE "^common/([a-z_]+)/([a-z_0-9]+)\\.hpp$" "\\1_\\2" stem ${relative})
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${stem}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${relative}\"\n")
  list(APPEND header_sources ${source})
endforeach()
add_library(raystep_header_check OBJECT EXCLUDE_FROM_ALL ${header_sources})
target_link_libraries(raystep_header_check PRIVATE raystep_common)

# ---- Tools the program tests use.
add_executable(png_tool tools/png_tool.cpp)
target_link_libraries(png_tool PRIVATE raystep_stb raystep_warnings)
add_executable(docsync tools/docsync.cpp)
target_link_libraries(docsync PRIVATE raystep_warnings)
add_executable(pagecheck tools/pagecheck.cpp)
target_link_libraries(pagecheck PRIVATE raystep_warnings)
add_executable(layout_check tools/layout_check.cpp)
target_link_libraries(layout_check PRIVATE raystep_warnings)

set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(expect ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --)

# ---- The bad inputs: one line each in bad_inputs.txt, which docs/robustness.md shows as a
# table (docsync builds it from the same file). Chapter 03's bad cases files are in
# bad_cases.txt, in the same format, tried on that program only. The code they try is the
# shell's, the same in every chapter: the whole table runs against the shell itself
# (tests/unit/test_bad_inputs.cpp) and against one program; each chapter runs the rows about
# its own files and modes (setup "only:CHAPTER") and, for its image mode, one smoke row: its
# outputs are checked by the shell before its work.
set(bad_input_program 02_closest_hit)
set(bad_input_smoke_row json_missing_folder)
# raystep_read_bad_inputs(FILE LIST): the names of FILE's lines into LIST, and for each NAME
# bad_NAME_setup, _exit, _args and _message.
macro(raystep_read_bad_inputs file list)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} bad_input_lines REGEX "^[a-z]")
  set(${list} "")
  foreach(line IN LISTS bad_input_lines)
    if(NOT line MATCHES "^([a-z_]+) \\| [^|]+ \\| ([^ |]+) \\| ([0-9]+) \\| ([^|]+) \\| (.+)$")
      message(FATAL_ERROR "${file}: cannot read line: ${line}")
    endif()
    set(name ${CMAKE_MATCH_1})
    list(APPEND ${list} ${name})
    set(bad_${name}_setup ${CMAKE_MATCH_2})
    set(bad_${name}_exit ${CMAKE_MATCH_3})
    string(STRIP "${CMAKE_MATCH_4}" bad_${name}_args)  # split by bad_input.cmake
    set(bad_${name}_message "${CMAKE_MATCH_5}")
  endforeach()
endmacro()
raystep_read_bad_inputs(${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_inputs.txt bad_input_names)
raystep_read_bad_inputs(${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_cases.txt bad_cases_names)
raystep_read_bad_inputs(${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_scene_files.txt bad_scene_file_names)

# ---- Every chapter program: runs small and writes a valid PNG and JSON; every bad input
# gets its one line on stderr and its exit code, and leaves nothing behind; the same command
# draws the same bytes; the image in docs/images is what it draws now.
foreach(chapter IN LISTS RAYSTEP_CHAPTERS)
  set(program $<TARGET_FILE:${chapter}>)
  add_test(NAME ${chapter}.writes_png_and_json
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.smoke -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/smoke.cmake)
  add_test(NAME ${chapter}.help
           COMMAND ${CMAKE_COMMAND} -D EXIT=0 -D STDOUT=^usage: -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${program} --help)
  add_test(NAME ${chapter}.report_says_where_size_and_time
           COMMAND ${CMAKE_COMMAND} -D EXIT=0 -D STDERR_LINES=0 -D WORKDIR=${scratch}
                   "-D STDOUT=render time, median +~ [0-9.e+-]+ ms.*image written +${chapter}-report.png \\(32x24\\)"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                   ${program} --size 32x24 --out ${chapter}-report.png)
  set(names "")
  foreach(name IN LISTS bad_input_names)
    # "only:CHAPTER" in the setup: a row about that chapter's own files or modes.
    if(bad_${name}_setup MATCHES "(^|,)only:([0-9a-z_]+)")
      if(CMAKE_MATCH_2 STREQUAL chapter)
        list(APPEND names ${name})
      endif()
    elseif(chapter STREQUAL bad_input_program OR name STREQUAL bad_input_smoke_row)
      list(APPEND names ${name})
    endif()
  endforeach()
  if(chapter STREQUAL "03_algebraic_vs_geometric")
    list(APPEND names ${bad_cases_names})
  endif()
  foreach(name IN LISTS names)
    add_test(NAME ${chapter}.bad.${name}
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                     -D WORKDIR=${scratch}/${chapter}.bad/${name} -D EXIT=${bad_${name}_exit}
                     "-D ARGS=${bad_${name}_args}" "-D MESSAGE=${bad_${name}_message}"
                     -D SETUP=${bad_${name}_setup} -D SOURCE=${PROJECT_SOURCE_DIR}
                     -D PRIVATE_DEV=${CMAKE_CURRENT_SOURCE_DIR}/programs/private_dev.sh
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_input.cmake)
    set_tests_properties(${chapter}.bad.${name} PROPERTIES LABELS bad_input
                         SKIP_REGULAR_EXPRESSION "SKIP: ")
  endforeach()
  # Every legal size, from one pixel up, and one odd large size.
  add_test(NAME ${chapter}.draws_tiny_and_odd_sizes
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.sizes -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   "-D SIZES=1x1 1x2 2x1 3x1 8x2 17x1 64x1 1x64 997x13"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/small_sizes.cmake)
  # Modes, links, /dev/stdout and /dev/null (with a /dev of its own), pipes: how every file is
  # written, and that a chapter with files beside its image refuses a device for --out.
  add_test(NAME ${chapter}.file_rules
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/file_rules.sh ${program}
                   ${scratch}/${chapter}.file_rules ${CMAKE_CURRENT_SOURCE_DIR}/programs/private_dev.sh)
  set_tests_properties(${chapter}.file_rules PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")
  add_test(NAME ${chapter}.deterministic
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.deterministic
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/deterministic.cmake)
  add_test(NAME ${chapter}.image_matches_docs
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.image -D DOCS_IMAGES=${PROJECT_SOURCE_DIR}/docs/images
                   -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/image_matches_docs.cmake)
  set_tests_properties(${chapter}.image_matches_docs PROPERTIES LABELS images)
endforeach()

# ---- Interrupted while writing: no temporary file left (chapter 05, whose second image can
# be made to block; the code is the same for every chapter); a signal between the renames of
# an image and its JSON leaves a pair (02, with a library that sends it at that moment).
if(TARGET 05_shading)
  add_test(NAME 05_shading.signal_leaves_no_temporary_file
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/signal_cleanup.sh
                   $<TARGET_FILE:05_shading> ${scratch}/05_shading.signals)
endif()
add_library(signal_after_rename MODULE tools/signal_after_rename.cpp)
target_link_libraries(signal_after_rename PRIVATE raystep_warnings ${CMAKE_DL_LIBS})
# Loaded into a sanitized program, it stays plain: the program's runtime serves them both.
target_compile_options(signal_after_rename PRIVATE -fno-sanitize=all)
target_link_options(signal_after_rename PRIVATE -fno-sanitize=all)
add_test(NAME ${bad_input_program}.signal_between_renames_leaves_a_pair
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/signal_between_renames.sh
                 $<TARGET_FILE:${bad_input_program}> $<TARGET_FILE:signal_after_rename>
                 ${scratch}/signal_between_renames)
# /dev/stdout appended to and written between the shell's lines, a deleted file behind it,
# a JSON that is the whole of stdout, a FIFO's early reader, escape codes in the report, two
# runs at once (tests/programs/stdout_rules.sh): the shell's, tried on one program.
add_test(NAME ${bad_input_program}.stdout_fifo_and_two_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/stdout_rules.sh $<TARGET_FILE:${bad_input_program}>
                 ${scratch}/stdout_rules ${CMAKE_CURRENT_SOURCE_DIR}/programs/private_dev.sh)
set_tests_properties(${bad_input_program}.stdout_fifo_and_two_runs PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")
# A mode that writes no image does not look at the default image path: with a folder there,
# each still runs (or, for the window without a display, fails for that reason alone).
set(no_image_modes
    "10_fast|steps|0|--steps --size 8x8 --frames 1"
    "10_fast|crossover|0|--crossover --size 8x8 --frames 1"
    "03_algebraic_vs_geometric|cases|0|cases ${PROJECT_SOURCE_DIR}/chapters/03_algebraic_vs_geometric/examples.cases"
    "11_live|lab|0|--lab --size 8x8 --frames 1 --passes 1"
    "11_live|window|1|--window --size 8x8")
foreach(entry IN LISTS no_image_modes)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 chapter)
  list(GET parts 1 mode)
  list(GET parts 2 code)
  list(GET parts 3 args)
  if(NOT TARGET ${chapter})
    continue()
  endif()
  separate_arguments(args UNIX_COMMAND "${args}")
  set(folder ${scratch}/no_image.${chapter}.${mode})
  file(MAKE_DIRECTORY ${folder}/${chapter}.png)
  set(stderr_check -D STDERR_LINES=0)
  if(mode STREQUAL "window")
    set(stderr_check -D STDERR_LINES=1 "-D STDERR=^11_live: error: cannot open a window: no display")
  endif()
  add_test(NAME ${chapter}.${mode}_ignores_a_folder_at_the_image_path
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=SDL_VIDEODRIVER
                   ${CMAKE_COMMAND} -D EXIT=${code} ${stderr_check} -D WORKDIR=${folder}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- $<TARGET_FILE:${chapter}> ${args})
endforeach()

# ---- Progress: a long run shows a progress line on a terminal and none in a pipe
# (programs/progress.cmake). One test per long mode: ARGS make a run of a few seconds, LINE
# is what the line says after the program's name. Under the sanitizers a run is ten to thirty
# times slower, and a run that long spent minutes of the suite on one line: there a test takes
# SMALL, a smaller run of the same mode (a few seconds there too), and SMALL_LINE, its line.
function(raystep_progress_test name chapter args line)
  cmake_parse_arguments(PARSE_ARGV 4 progress "" "SMALL;SMALL_LINE" "")
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=" AND progress_SMALL)
    set(args ${progress_SMALL})
    set(line ${progress_SMALL_LINE})
  endif()
  add_test(NAME ${chapter}.progress.${name}
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${chapter}> -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.progress.${name} "-D ARGS=${args}" "-D LINE=${line}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/progress.cmake)
  set_tests_properties(${chapter}.progress.${name} PROPERTIES LABELS progress
                       SKIP_REGULAR_EXPRESSION "SKIP: ")
endfunction()
raystep_progress_test(frames 01_direction_table "--size 640x480 --frames 1000 --out p.png"
                      "comparison frame [0-9]+ of 1000"
                      SMALL "--size 640x480 --frames 200 --out p.png"
                      SMALL_LINE "comparison frame [0-9]+ of 200")
raystep_progress_test(frames 02_closest_hit "--size 640x480 --frames 400 --out p.png"
                      "frame [0-9]+ of 400"
                      SMALL "--size 640x480 --frames 80 --out p.png" SMALL_LINE "frame [0-9]+ of 80")
raystep_progress_test(lab 03_algebraic_vs_geometric "--size 1280x960 --out p.png"
                      "picture [0-9]+ of 14"
                      SMALL "--size 640x480 --out p.png" SMALL_LINE "picture [0-9]+ of 14")
raystep_progress_test(steps 10_fast "--steps --scene bench --frames 20"
                      "timing the steps, frame [0-9]+ of"
                      SMALL "--steps --scene bench --frames 4" SMALL_LINE "timing the steps, frame [0-9]+ of")
raystep_progress_test(crossover 10_fast "--crossover --frames 12"
                      "timing brute force against the BVH, frame pair [0-9]+ of"
                      SMALL "--crossover --frames 4"
                      SMALL_LINE "timing brute force against the BVH, frame pair [0-9]+ of")
if(TARGET 11_live)
  raystep_progress_test(orbit 11_live "--size 320x240 --path orbit --frames 1200 --out p.png"
                        "flying the orbit path, frame [0-9]+ of 1200"
                        SMALL "--size 320x240 --path orbit --frames 480 --out p.png"
                        SMALL_LINE "flying the orbit path, frame [0-9]+ of 480")
endif()
raystep_progress_test(reference 08_antialiasing "--size 320x240 --reference-cache cache --out p.png"
                      "reference row [0-9]+ of 240"
                      SMALL "--size 240x180 --reference-cache cache --out p.png"
                      SMALL_LINE "reference row [0-9]+ of 180")
raystep_progress_test(image 09_refraction "--size 1280x960 --frames 2 --threads 1 --out p.png"
                      "the image: row [0-9]+ of 1920"
                      SMALL "--size 640x480 --frames 2 --threads 1 --out p.png"
                      SMALL_LINE "the image: row [0-9]+ of 960")

# A chapter's own flags, each refused with one line on stderr and exit 2, and no image left:
# rows "NAME|ARGS|MESSAGE" (MESSAGE a regular expression after "CHAPTER: error: ").
function(raystep_bad_flags chapter program rows)
  foreach(entry IN LISTS rows)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 args)
    list(GET parts 2 message)
    separate_arguments(args UNIX_COMMAND "${args}")
    add_test(NAME ${chapter}.bad_flag.${name}
             COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1
                     "-D STDERR=^${chapter}: error: ${message}" -D ABSENT=${scratch}/${chapter}-bad.png
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                     ${program} --size 16x12 --out ${scratch}/${chapter}-bad.png ${args})
    set_tests_properties(${chapter}.bad_flag.${name} PROPERTIES LABELS bad_input)
  endforeach()
endfunction()

# ---- Chapter 11: its own flags refused with one line and exit 2; the seed's fixed view draws
# chapter 10's bytes; and, under Xvfb, the real window driven by pushed events.
if(TARGET 11_live)
  set(ch11 $<TARGET_FILE:11_live>)
  set(ch11_bad
      "path_unknown|--path spiral|--path: 'spiral' is not one of still, orbit"
      "scene_unknown|--scene nowhere|--scene: 'nowhere' is not one of chapter07, bench, random50, random500, random5000, glass"
      "threads_negative|--threads -1|--threads: -1 is out of range \\(0 to 256\\)"
      "passes_zero|--passes 0|--passes: 0 is out of range \\(1 to 256\\)"
      "events_missing|--events no-such-file|--events: cannot read 'no-such-file'"
      "events_on_orbit|--path orbit --events x|--events: starts from the seed's camera, so needs --path still"
      "shots_headless|--shots .|--shots: needs --window"
      "window_with_out|--window|--out: not used in --window mode"
      "lab_with_out|--lab|--out: not used in --lab mode"
      "passes_on_orbit|--path orbit --passes 4|--passes: not used by --path orbit"
      "events_endless_line|--events /dev/zero|--events /dev/zero line 1: longer than 4096 characters"
      "events_folder|--events .|--events: cannot read '.': read error"
      "events_past_frames|--frames 5 --events ${scratch}/ch11-late.events|--events .*ch11-late.events line 2: frame 5 comes after the last frame drawn \\(--frames 5\\)"
      "events_after_quit|--frames 5 --events ${scratch}/ch11-after-quit.events|--events .*ch11-after-quit.events line 2: comes after the quit on line 1"
      "events_shot_key_headless|--frames 5 --events ${scratch}/ch11-shot-key.events|--events .*ch11-shot-key.events line 1: key p takes a screenshot: needs --window")
  file(WRITE ${scratch}/ch11-late.events "0 key w\n5 key w\n")
  file(WRITE ${scratch}/ch11-after-quit.events "2 quit\n3 key w\n")
  file(WRITE ${scratch}/ch11-shot-key.events "1 key p\n")
  raystep_bad_flags(11_live ${ch11} "${ch11_bad}")
  # The window's own flags, refused before a window opens (no display needed).
  foreach(row "shots_missing|--shots ${scratch}/no-such-folder|--shots: cannot use '.*no-such-folder': No such file or directory"
              "shots_not_a_folder|--shots ${scratch}/ch11-late.events|--shots: '.*ch11-late.events' is not a folder")
    string(REPLACE "|" ";" parts "${row}")
    list(GET parts 0 name)
    list(GET parts 1 args)
    list(GET parts 2 message)
    separate_arguments(args UNIX_COMMAND "${args}")
    add_test(NAME 11_live.bad_flag.window_${name}
             COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1 "-D STDERR=^11_live: error: ${message}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch11} --window --size 16x12 ${args})
  endforeach()
  # A bad event script: the file and the line in the one message.
  file(WRITE ${scratch}/ch11-bad-events.txt "2 key w\n3 jump\n")
  add_test(NAME 11_live.bad_flag.events_bad_line
           COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1
                   "-D STDERR=^11_live: error: --events .*ch11-bad-events.txt line 2: expected 'key NAME', 'drag DX DY' or 'quit', got '3 jump'"
                   -D ABSENT=${scratch}/ch11-bad.png -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                   ${ch11} --size 16x12 --out ${scratch}/ch11-bad.png --events ${scratch}/ch11-bad-events.txt)
  if(TARGET 10_fast)
    add_test(NAME 11_live.seed_view_is_08_image
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch11} -D PROGRAM_B=$<TARGET_FILE:10_fast>
                     -D DIR=${scratch}/11_live.vs08 -D PNG_TOOL=$<TARGET_FILE:png_tool>
                     "-D A=--scene bench --frames 1 --path still" "-D B=--scene bench"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
  endif()
  # No display: one line and exit 1, not a window drawn nowhere.
  add_test(NAME 11_live.window_without_display
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=SDL_VIDEODRIVER
                   ${CMAKE_COMMAND} -D EXIT=1 -D STDERR_LINES=1
                   "-D STDERR=^11_live: error: cannot open a window: no display" -D WORKDIR=${scratch}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch11} --window --size 64x48)
  set_tests_properties(11_live.window_without_display PROPERTIES TIMEOUT 30)
  # The same when a variable is there but empty: an empty DISPLAY names no display, and an
  # empty SDL_VIDEODRIVER names no driver (SDL then falls back to one that draws nowhere).
  foreach(empty DISPLAY SDL_VIDEODRIVER)
    add_test(NAME 11_live.window_without_display.empty_${empty}
             COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=SDL_VIDEODRIVER ${empty}=
                     ${CMAKE_COMMAND} -D EXIT=1 -D STDERR_LINES=1
                     "-D STDERR=^11_live: error: cannot open a window: no display" -D WORKDIR=${scratch}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch11} --window --size 64x48)
    set_tests_properties(11_live.window_without_display.empty_${empty} PROPERTIES TIMEOUT 30)
  endforeach()
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    foreach(kind screenshot screenshot_write_fails)
      set(unwritable OFF)
      if(kind STREQUAL "screenshot_write_fails")
        set(unwritable ON)
      endif()
      add_test(NAME 11_live.window.${kind}
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch11} -D XVFB_RUN=${XVFB_RUN}
                       -D PNG_TOOL=$<TARGET_FILE:png_tool> -D DIR=${scratch}/11_live.window.${kind}
                       -D UNWRITABLE=${unwritable} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_window.cmake)
      set_tests_properties(11_live.window.${kind} PROPERTIES LABELS window)
    endforeach()
    add_test(NAME 11_live.window.signals_end_it
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_signal.sh ${ch11} ${XVFB_RUN}
                     ${scratch}/11_live.signals)
    add_test(NAME 11_live.window.shots_never_replaced
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch11} -D XVFB_RUN=${XVFB_RUN}
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> -D DIR=${scratch}/11_live.shots
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_shots.cmake)
    add_test(NAME 11_live.window.display_lost
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_lost_display.sh ${ch11} ${scratch}/11_live.lost)
    set_tests_properties(11_live.window.signals_end_it 11_live.window.shots_never_replaced
                         11_live.window.display_lost PROPERTIES LABELS window TIMEOUT 180)
    # Under the sanitizers, no leak check for the window runs alone: SDL's D-Bus and X11
    # libraries keep a few small allocations to the end of the process (LeakSanitizer reports
    # about a kilobyte from libdbus, with stacks it cannot unwind); the headless runs and the
    # unit tests of chapter 11 keep the leak check, and every other sanitizer stays on.
    if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
      set_tests_properties(11_live.window.screenshot 11_live.window.screenshot_write_fails
                           11_live.window.signals_end_it 11_live.window.shots_never_replaced
                           11_live.window.display_lost PROPERTIES ENVIRONMENT
                           "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1")
    endif()
  else()
    message(STATUS "raystep: 11_live's window tests skipped: xvfb-run not found; install the Debian "
                   "packages 'xvfb' and 'xauth' (sudo apt-get install xvfb xauth)")
  endif()
endif()

# ---- ./raystep deps, render and test refuse a word after them before doing anything (no
# install, no build): one line and exit 2.
foreach(command deps render test)
  add_test(NAME raystep.${command}_refuses_arguments
           COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1
                   "-D STDERR=^raystep: ${command} takes no arguments, got '--quiet' \\(only live passes its arguments on\\)"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${PROJECT_SOURCE_DIR}/raystep ${command} --quiet)
endforeach()

# ---- The docs: every quoted region is the code it quotes, every printed report is what the
# program prints now (measured values, marked "~", aside).
# A chapter not built here (11_live without SDL2) keeps its printed reports as they are.
set(docsync_skips "")
if(NOT TARGET 11_live)
  set(docsync_skips --skip-program 11_live)
endif()
add_test(NAME docs.quotes_match_source
         COMMAND docsync --check --root ${PROJECT_SOURCE_DIR} --bin $<TARGET_FILE_DIR:01_direction_table>
                 --work ${scratch}/docsync ${docsync_skips})
# A report recorded with another packet width is checked by its lines and labels only.
add_test(NAME docs.other_lane_width_checks_lines_and_labels
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/docsync_lanes.sh $<TARGET_FILE:docsync>
                 ${scratch}/docsync_lanes)
# The pages as a book a learner finishes: no page tells the code's history, no chapter page is
# longer than a sitting's reading, every command runs from the root as written, every link
# to a section finds its heading, and every measured figure the prose quotes ("~0.91 ms") is
# one a report on the same page prints
# (docs/robustness.md is left out of the checks of history, commands and figures while its
# owner rewrites it: take the --skip out when it passes). The last
# test breaks each rule on a small book of its own: each check must fail there.
add_test(NAME docs.no_history_of_the_code
         COMMAND pagecheck --root ${PROJECT_SOURCE_DIR} --history --skip docs/robustness.md)
add_test(NAME docs.chapter_pages_at_most_4000_words
         COMMAND pagecheck --root ${PROJECT_SOURCE_DIR} --words 4000)
# The pages with a bad-inputs table name the program bare in it, as the tests run it.
add_test(NAME docs.commands_run_from_the_root_as_written
         COMMAND pagecheck --root ${PROJECT_SOURCE_DIR} --bin $<TARGET_FILE_DIR:01_direction_table> --commands
                 --skip docs/robustness.md --skip docs/scene-files.md)
add_test(NAME docs.links_reach_their_headings COMMAND pagecheck --root ${PROJECT_SOURCE_DIR} --anchors)
add_test(NAME docs.measured_figures_quoted_from_the_page
         COMMAND pagecheck --root ${PROJECT_SOURCE_DIR} --measured --skip docs/robustness.md)
add_test(NAME docs.page_checks_fail_on_each_rule
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/pagecheck_rules.sh $<TARGET_FILE:pagecheck>
                 $<TARGET_FILE:docsync> ${scratch}/pagecheck_rules)
# Exercises whose outcome a program prints: the exercise must state what it prints (the others
# are worked out by tests/unit/test_exercises_*.cpp).
# raystep_exercise(PAGE N WHAT PROGRAM "ARGS" "LABEL;LABEL..."): the test docs.exercise_NN_N_WHAT.
function(raystep_exercise page number what program args lines)
  string(REGEX REPLACE "^([0-9]+)-.*" "\\1" chapter ${page})
  add_test(NAME docs.exercise_${chapter}_${number}_${what}
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${program}> "-D ARGS=${args}"
                   -D WORKDIR=${scratch}/exercise_${chapter}_${number}_${what}
                   -D PAGE=${PROJECT_SOURCE_DIR}/docs/${page} -D EXERCISE=${number} "-D LINES=${lines}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/exercise_matches_page.cmake)
endfunction()
raystep_exercise(08-antialiasing.md 1 one_round 08_antialiasing "--rounds 1 --table none" "pixels refined;5 rays;primary rays")
raystep_exercise(08-antialiasing.md 2 lower_threshold 08_antialiasing "--threshold 2 --table none" "pixels refined;primary rays")
raystep_exercise(09-refraction.md 2 shorter_path 09_refraction "--max-depth 4"
                 "transparent surfaces shaded \\(Fresnel terms\\);total internal reflections")
raystep_exercise(10-fast.md 1 shortcuts_cost 10_fast "--scene bench --compare --frames 1" "pixels differing from the scalar renderer's")
raystep_exercise(10-fast.md 2 one_thread 10_fast "--scene bench --threads 1" "shadow rays;intersection tests;hits")
raystep_exercise(10-fast.md 2 two_threads 10_fast "--scene bench --threads 2" "shadow rays;intersection tests;hits")
add_test(NAME docs.exercise_10_3_the_table_is_exact
         COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/exercise_10_3
                 -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench" "-D B=--scene bench --no-table"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
if(TARGET 11_live)
  raystep_exercise(11-live.md 1 fewer_passes 11_live "--frames 16 --passes 4 --threads 2" "frames averaged in the image")
  raystep_exercise(11-live.md 2 window_script 11_live
                   "--events ${PROJECT_SOURCE_DIR}/chapters/11_live/moves.events --frames 10 --threads 2"
                   "frames averaged in the image;frames from input to picture, most")
endif()
# ---- The shape of common/ and chapters/: no tracer code reaches the program shell, no chapter
# includes a later one, every header's first comment names the chapter that introduces it, and
# docs/00's tables of headers and of what each chapter reads are current.
add_test(NAME layout.shell_apart_and_header_table
         COMMAND layout_check --check --root ${PROJECT_SOURCE_DIR} --page docs/00-introduction.md)
# The same check on a small tree that breaks each rule once (tests/programs/layout_fixture): it
# must fail, naming each break, and must not blame a program's own files (main.cpp, a lab).
foreach(rule
    "common_shell|common/scene/b.hpp includes the shell: common/scene/b.hpp -> common/scene/c.hpp -> common/shell/a.hpp"
    "chapter_shell|chapters/02_two/two.hpp includes the shell: chapters/02_two/two.hpp -> common/shell/a.hpp"
    "forward_include|chapters/01_one/one.hpp includes a later chapter: chapters/02_two/two.hpp")
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 name)
  list(GET parts 1 message)
  add_test(NAME layout.check_fails_on_${name}
           COMMAND ${CMAKE_COMMAND} -D EXIT=1 "-D STDERR=${message}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                   $<TARGET_FILE:layout_check> --check --root ${CMAKE_CURRENT_SOURCE_DIR}/programs/layout_fixture
                   --page page.md)
endforeach()
add_test(NAME layout.check_lets_programs_and_labs_use_the_shell
         COMMAND layout_check --check --root ${CMAKE_CURRENT_SOURCE_DIR}/programs/layout_fixture --page page.md)
set_tests_properties(layout.check_lets_programs_and_labs_use_the_shell PROPERTIES
                     FAIL_REGULAR_EXPRESSION "main.cpp includes|two_lab.hpp includes|app/window.hpp includes"
                     PASS_REGULAR_EXPRESSION "two.hpp includes the shell")
add_custom_target(docs
  COMMAND layout_check --update --root ${PROJECT_SOURCE_DIR} --page docs/00-introduction.md
  COMMAND docsync --update --root ${PROJECT_SOURCE_DIR} --bin $<TARGET_FILE_DIR:01_direction_table>
          --work ${scratch}/docsync ${docsync_skips}
  DEPENDS docsync layout_check ${RAYSTEP_CHAPTERS}
  COMMENT "Refreshing the code and reports quoted in docs/ and README.md"
  VERBATIM USES_TERMINAL)
# The same, with every printed report taken again (times and all): run it at a quiet moment.
add_custom_target(docs-remeasure
  COMMAND docsync --update --remeasure --root ${PROJECT_SOURCE_DIR} --bin $<TARGET_FILE_DIR:01_direction_table>
          --work ${scratch}/docsync ${docsync_skips}
  DEPENDS docsync ${RAYSTEP_CHAPTERS}
  COMMENT "Measuring again every report printed in docs/ and README.md"
  VERBATIM USES_TERMINAL)

# ---- Chapter 03's cases mode: the committed example prints its TSV, and --special takes the
# special values (the bad files are rows of bad_cases.txt, above).
set(ch03 $<TARGET_FILE:03_algebraic_vs_geometric>)
set(ch03_examples ${PROJECT_SOURCE_DIR}/chapters/03_algebraic_vs_geometric)
add_test(NAME 03_algebraic_vs_geometric.cases_example
         COMMAND ${CMAKE_COMMAND} -D EXIT=0
                 "-D STDOUT=^case.method.precision.hit.t.3.algebraic.float.hit.4.*5.robust.double.miss.nan.*11.reference.binary128.miss.nan"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch03} cases ${ch03_examples}/examples.cases)
add_test(NAME 03_algebraic_vs_geometric.cases_special_allowed
         COMMAND ${CMAKE_COMMAND} -D EXIT=0
                 "-D STDOUT=^case[^\n]*\n(6[^\n]*miss[^\n]*\n)+(7[^\n]*miss[^\n]*\n)+(8[^\n]*float[^\n]*miss[^\n]*\n)+.*8.reference.binary128.hit.9.99"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch03} --special cases ${ch03_examples}/special.cases)

# Small and odd sizes: the stiff scene's cells are then smaller than their margins, and every
# pixel the program draws must still fall inside the image (1x1 once wrote outside it).
file(MAKE_DIRECTORY ${scratch})
foreach(size 1x1 1x2 2x1 3x1 8x2 17x1 64x1 997x13)
  add_test(NAME 03_algebraic_vs_geometric.size_${size}
           COMMAND ${CMAKE_COMMAND} -D EXIT=0 -D STDERR_LINES=0 -D WORKDIR=${scratch}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                   ${ch03} --size ${size} --family none --out 03-size-${size}.png)
endforeach()

# ---- Fuzz targets (libFuzzer: clang only). Preset "fuzz" turns this on; tests/fuzz/run.sh runs them.
option(RAYSTEP_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(RAYSTEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "raystep: RAYSTEP_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with CXX=clang++ or use the preset 'fuzz'")
  endif()
  add_subdirectory(fuzz)
endif()

# ---- Chapter 10's unit tests, compiled with chapter 10's flags (-march=native,
# -ffp-contract=off) so they test the SIMD code 10_fast runs.
if(TARGET raystep_fast_flags)
  add_executable(raystep_fast_tests unit/main.cpp unit/fast/test_fast.cpp unit/fast/test_lanes.cpp
                 unit/fast/test_glass.cpp)
  target_link_libraries(raystep_fast_tests PRIVATE raystep_common raystep_fast_flags doctest::doctest)
  doctest_discover_tests(raystep_fast_tests TEST_PREFIX "fast: " ADD_LABELS 1
                         PROPERTIES FIXTURES_REQUIRED outside_writes)
endif()
# The same tests on the narrower SIMD paths a reader's computer may take (simd.hpp: 8 lanes with
# AVX2, 4 with SSE2, which every x86-64 has), where this machine can run them.
if(TARGET raystep_fast_flags AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_package(Threads REQUIRED)
  set(fast_names sse2)
  set(fast_march x86-64)
  if(EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo cpuinfo)
    if(cpuinfo MATCHES " avx2 " AND cpuinfo MATCHES " fma " AND cpuinfo MATCHES " bmi2 ")
      list(APPEND fast_names avx2)
      list(APPEND fast_march x86-64-v3)
    endif()
  endif()
  foreach(name march IN ZIP_LISTS fast_names fast_march)
    add_executable(raystep_fast_tests_${name} unit/main.cpp unit/fast/test_fast.cpp unit/fast/test_lanes.cpp
                 unit/fast/test_glass.cpp)
    target_link_libraries(raystep_fast_tests_${name} PRIVATE raystep_common doctest::doctest Threads::Threads)
    target_compile_options(raystep_fast_tests_${name} PRIVATE -ffp-contract=off -Wno-psabi -march=${march})
    doctest_discover_tests(raystep_fast_tests_${name} TEST_PREFIX "fast ${name}: " ADD_LABELS 1
                           PROPERTIES FIXTURES_REQUIRED outside_writes)
  endforeach()
endif()
# ---- Chapter 11's unit tests (its camera, table, keys, scripts and refinement: no window),
# with chapter 10's flags like chapter 10's own.
if(TARGET raystep_fast_flags)
  add_executable(raystep_live_tests unit/main.cpp unit/live/test_live.cpp unit/live/test_live_inputs.cpp)
  target_link_libraries(raystep_live_tests PRIVATE raystep_common raystep_fast_flags doctest::doctest)
  target_compile_definitions(raystep_live_tests PRIVATE RAYSTEP_CHAPTER="11_live")
  # The window's key table, where SDL2 is here (as for 11_live itself).
  find_package(SDL2 CONFIG QUIET)
  if(SDL2_FOUND)
    target_sources(raystep_live_tests PRIVATE unit/live/test_window_keys.cpp)
    target_link_libraries(raystep_live_tests PRIVATE SDL2::SDL2)
  endif()
  doctest_discover_tests(raystep_live_tests TEST_PREFIX "live: " ADD_LABELS 1
                         PROPERTIES FIXTURES_REQUIRED outside_writes)
endif()
if(TARGET 10_fast)
  # The fast renderer's settings with the scalar renderer, which has none of them.
  set(ch08_bad "")
  foreach(flag --threads=2 --accel=bvh --exact)  # three of the five: one loop refuses them all
    string(REGEX REPLACE "=.*" "" name ${flag})
    string(REGEX REPLACE "^--" "" row ${name})
    string(REPLACE "-" "_" row ${row})
    list(APPEND ch08_bad "scalar_${row}|--renderer scalar ${flag}|${name}: not used by --renderer scalar")
  endforeach()
  raystep_bad_flags(10_fast $<TARGET_FILE:10_fast> "${ch08_bad}")
  # The same image from 1 and 2 threads, and from 10_fast and 07_reflections on the bench.
  add_test(NAME 10_fast.threads_same_image
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.threads
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene random50 --size 203x97 --threads 1"
                   "-D B=--scene random50 --size 203x97 --threads 2"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
  # A frame of the bench scene at 640x480 in under 10 MB: the direction table, the image and
  # the scene, and no second copy of the table while the camera has not turned. (The
  # sanitizers' shadow memory would count too: not under them.)
  if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize=")
    add_test(NAME 10_fast.bench_frame_under_10_mb
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.memory
                     "-D ARGS=--scene bench --frames 2" -D KEY=peak_rss_mb -D LIMIT=10
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/json_at_most.cmake)
    # The same, started by a shell that holds 40 MB: the peak reported is the program's own.
    add_test(NAME 10_fast.peak_memory_is_its_own_not_its_parents
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.memory_parent
                     "-D ARGS=--scene bench --frames 2" -D KEY=peak_rss_mb -D LIMIT=10 -D PARENT_MB=40
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/json_at_most.cmake)
  endif()
  if(TARGET 07_reflections)
    # The contract between the two: at most one level on at most 0.05 % of pixels; with
    # --exact, the same bytes; and the same counts on the bench scene and the gallery.
    add_test(NAME 10_fast.bench_same_image_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                     -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.vs07
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench" "-D B=--scene bench"
                     -D LEVELS=1 -D SHARE=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    add_test(NAME 10_fast.bench_within_contract_of_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                     -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.contract07
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench" "-D B=--scene bench"
                     -D LEVELS=0 -D SHARE=0.0005 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    add_test(NAME 10_fast.exact_same_image_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                     -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.exact07
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench --exact" "-D B=--scene bench"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    if(TARGET 09_refraction)
      # Chapter 09's glass scene: with --exact, chapter 09's own bytes (every glass lane is drawn
      # by its code, every other lane by chapter 07's arithmetic in SIMD).
      add_test(NAME 10_fast.glass_exact_same_image_as_10
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                       -D PROGRAM_B=$<TARGET_FILE:09_refraction> -D DIR=${scratch}/10_fast.exact10
                       -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene glass --exact --size 160x120"
                       "-D B=--scene glass --size 160x120" -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
      # With the shortcuts, the contract: no pixel more than one level off, at most 0.05 % off.
      foreach(rule levels:1:0 share:0:0.0005)
        string(REPLACE ":" ";" parts ${rule})
        list(GET parts 0 rule_name)
        list(GET parts 1 levels)
        list(GET parts 2 share)
        add_test(NAME 10_fast.glass_within_contract_of_10.${rule_name}
                 COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                         -D PROGRAM_B=$<TARGET_FILE:09_refraction> -D DIR=${scratch}/10_fast.contract10.${rule_name}
                         -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene glass" "-D B=--scene glass"
                         -D LEVELS=${levels} -D SHARE=${share} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
      endforeach()
    endif()
    foreach(scene bench:bench chapter07:gallery)
      string(REPLACE ":" ";" names ${scene})
      list(GET names 0 scene_08)
      list(GET names 1 scene_07)
      add_test(NAME 10_fast.${scene_08}_same_counts_as_07
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                       -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.counts.${scene_08}
                       "-D A=--scene ${scene_08} --size 160x120 --exact --accel brute"
                       "-D B=--scene ${scene_07} --size 160x120"
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_counts.cmake)
    endforeach()
  endif()
endif()

# ---- Chapter 08: its own flags refused with one line and exit 2; the reference cache read
# back on a second run, and recomputed when the cached file is broken.
if(TARGET 08_antialiasing)
  set(ch09 $<TARGET_FILE:08_antialiasing>)
  set(ch09_bad
      "spp_zero|--spp 0|--spp: 0 is out of range \\(1 to 256\\)"
      "spp_not_square|--method stratified --spp 5|--spp: 5 is not a square number of samples"
      "method_unknown|--method wavelet|--method: 'wavelet' is not one of adaptive, grid, stratified, halton"
      "threshold_zero|--threshold 0|--threshold: 0 is out of range \\(1 to 255\\)"
      "rounds_too_many|--rounds 5|--rounds: 5 is out of range \\(1 to 4\\)"
      "checker_unknown|--checker fuzzy|--checker: 'fuzzy' is not one of filtered, point"
      "table_unknown|--table huge|--table: 'huge' is not one of short, long, none"
      "reference_spp_not_square|--reference-spp 17|--reference-spp: 17 is not a square number of samples"
      "plot_without_table|--table none --plot x.svg|--plot: needs the table"
      "scene_unknown|--scene nowhere|--scene: 'nowhere' is not one of gallery, specks"
      "spp_with_adaptive|--spp 4|--spp: not used by --method adaptive"
      "threshold_without_adaptive|--method grid --table none --threshold 8|--threshold: not used by --method grid with --table none"
      "rounds_without_adaptive|--method halton --table none --rounds 3|--rounds: not used by --method halton with --table none"
      "reference_spp_without_table|--table none --reference-spp 64|--reference-spp: not used with --table none"
      "reference_cache_without_table|--table none --reference-cache c|--reference-cache: not used with --table none"
      "plot_same_as_out|--plot ${scratch}/08_antialiasing-bad.png|--plot '[^']*08_antialiasing-bad.png' is the same file as --out '[^']*08_antialiasing-bad.png'")
  raystep_bad_flags(08_antialiasing ${ch09} "${ch09_bad}")
  add_test(NAME 08_antialiasing.reference_cache
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch09} -D DIR=${scratch}/08_antialiasing.cache
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/reference_cache.cmake)
  add_test(NAME 08_antialiasing.reference_cache_regular_files_only
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch09} -D DIR=${scratch}/08_antialiasing.cache_kinds
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/reference_cache_kinds.cmake)
  set_tests_properties(08_antialiasing.reference_cache_regular_files_only PROPERTIES TIMEOUT 300)
  add_test(NAME 08_antialiasing.specks_image_matches_docs
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch09} -D DIR=${scratch}/08_antialiasing.specks
                   -D DOCS_IMAGES=${PROJECT_SOURCE_DIR}/docs/images -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/specks_matches_docs.cmake)
  set_tests_properties(08_antialiasing.specks_image_matches_docs PROPERTIES LABELS images)
endif()

# ---- Chapter 09: its own flags refused with one line and exit 2; on chapter 07's gallery it
# draws chapter 07's bytes and counts chapter 07's rays; the same image from 1 and 2 threads.
if(TARGET 09_refraction)
  set(ch10 $<TARGET_FILE:09_refraction>)
  set(ch10_bad
      "scene_unknown|--scene water|--scene: 'water' is not one of glass, chapter07"
      "fresnel_unknown|--fresnel fast|--fresnel: 'fast' is not one of exact, schlick"
      "max_depth_too_deep|--max-depth 17|--max-depth: 17 is out of range \\(0 to 16\\)"
      "plot_dash|--plot -|--plot: '-' is not a file name here"
      "plot_same_as_out|--plot ${scratch}/09_refraction-bad.png|--plot '[^']*09_refraction-bad.png' is the same file as --out '[^']*09_refraction-bad.png'"
      "fresnel_without_glass|--scene chapter07 --fresnel schlick|--fresnel: not used by --scene chapter07")
  raystep_bad_flags(09_refraction ${ch10} "${ch10_bad}")
  add_test(NAME 09_refraction.plot_matches_docs
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch10} -D DIR=${scratch}/09_refraction.plot
                   "-D ARGS=--size 32x24 --plot ${scratch}/09_refraction.plot/figure.svg"
                   -D FIGURE=${PROJECT_SOURCE_DIR}/docs/figures/09-cos-t-error.svg
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/plot_matches_docs.cmake)
  add_test(NAME 09_refraction.threads_same_image
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch10} -D DIR=${scratch}/09_refraction.threads
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--size 203x97 --threads 1"
                   "-D B=--size 203x97 --threads 2"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
  if(TARGET 07_reflections)
    add_test(NAME 09_refraction.chapter07_same_image_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch10} -D PROGRAM_B=$<TARGET_FILE:07_reflections>
                     -D DIR=${scratch}/09_refraction.vs07 -D PNG_TOOL=$<TARGET_FILE:png_tool>
                     "-D A=--scene chapter07" "-D B=--scene gallery"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    add_test(NAME 09_refraction.chapter07_same_counts_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch10} -D PROGRAM_B=$<TARGET_FILE:07_reflections>
                     -D DIR=${scratch}/09_refraction.counts07
                     "-D A=--scene chapter07 --size 160x120" "-D B=--scene gallery --size 160x120"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_counts.cmake)
  endif()
endif()

# ---- Chapter 07's traced pixel: bad pixels refused with one line and exit 2; the bytes it
# prints are the image's, and its figure is the one docs/07-reflections.md shows.
if(TARGET 07_reflections)
  set(ch07 $<TARGET_FILE:07_reflections>)
  set(ch07_bad
      "trace_pixel_no_comma|--trace-pixel 3|--trace-pixel: expected X,Y inside the 16x12 image \\(0 to 15, 0 to 11\\), got '3'"
      "trace_pixel_outside|--trace-pixel 16,0|--trace-pixel: expected X,Y inside the 16x12 image \\(0 to 15, 0 to 11\\), got '16,0'"
      "trace_pixel_words|--trace-pixel x,y|--trace-pixel: expected X,Y inside the 16x12 image \\(0 to 15, 0 to 11\\), got 'x,y'")
  raystep_bad_flags(07_reflections ${ch07} "${ch07_bad}")
  add_test(NAME 07_reflections.traced_pixel_is_the_image_pixel
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch07} -D DIR=${scratch}/07_reflections.traced -D PIXEL=212,346
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> -D FIGURE=${PROJECT_SOURCE_DIR}/docs/figures/07-traced-pixel.svg
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/traced_pixel.cmake)
endif()

# ---- Each built-in scene's twin in scenes/ draws the same bytes and counts the same as the
# built-in scene, in every chapter that has that scene (programs/scene_twin.cmake); chapter
# 10's generated scenes round-trip through a file it writes itself (--write-scene-file).
# Rows "CHAPTER|SCENE|the built-in's arguments|the twin's arguments".
set(scene_twins
    "04_planes|ground||--scene-file scenes/ground.json"
    "05_shading|ground||--scene-file scenes/ground.json"
    "06_shadows|ground||--scene-file scenes/ground.json"
    "07_reflections|gallery||--scene-file scenes/gallery.json"
    "07_reflections|bench|--scene bench|--scene-file scenes/bench.json"
    "07_reflections|mirrors|--scene mirrors|--scene-file scenes/mirrors.json"
    "08_antialiasing|gallery|--table none|--table none --scene-file scenes/gallery.json"
    "08_antialiasing|specks|--table none --scene specks|--table none --scene-file scenes/specks.json"
    "09_refraction|glass||--scene-file scenes/glass.json"
    "09_refraction|gallery|--scene chapter07|--scene-file scenes/gallery.json"
    "10_fast|gallery|--scene chapter07|--scene-file scenes/gallery.json"
    "10_fast|bench|--scene bench|--scene-file scenes/bench.json"
    "10_fast|glass|--scene glass|--scene-file scenes/glass.json")
foreach(entry IN LISTS scene_twins)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 chapter)
  list(GET parts 1 scene)
  list(GET parts 2 built_in)
  list(GET parts 3 twin)
  add_test(NAME ${chapter}.scene_twin.${scene}
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${chapter}> -D DIR=${scratch}/${chapter}.twin.${scene}
                   -D SIZE=48x36 "-D A=${built_in}" "-D B=${twin}" -D SOURCE=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/scene_twin.cmake)
  set_tests_properties(${chapter}.scene_twin.${scene} PROPERTIES LABELS scene_file)
endforeach()
foreach(n 50 500 5000)
  add_test(NAME 10_fast.scene_twin.random${n}_written_and_read
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.twin.random${n}
                   -D SIZE=48x36 "-D A=--scene random${n}" "-D WRITE=--scene random${n}" "-D B=--scene-file WRITTEN"
                   -D SOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/scene_twin.cmake)
  set_tests_properties(10_fast.scene_twin.random${n}_written_and_read PROPERTIES LABELS scene_file)
endforeach()

# ---- Malformed scene files (programs/bad_scene_files.txt, the bad inputs' format and runner):
# a row runs against 05_shading, or with "only:CHAPTER" against that chapter, labelled
# scene_file. The reader itself is tried on every kind of malformed file by
# tests/unit/test_scene_file_errors.cpp.
foreach(name IN LISTS bad_scene_file_names)
  set(chapter 05_shading)
  if(bad_${name}_setup MATCHES "(^|,)only:([0-9a-z_]+)")
    set(chapter ${CMAKE_MATCH_2})
  endif()
  add_test(NAME ${chapter}.bad.${name}
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${chapter}> -D NAME=${chapter}
                   -D WORKDIR=${scratch}/${chapter}.bad/${name} -D EXIT=${bad_${name}_exit}
                   "-D ARGS=${bad_${name}_args}" "-D MESSAGE=${bad_${name}_message}"
                   -D SETUP=${bad_${name}_setup} -D SOURCE=${PROJECT_SOURCE_DIR}
                   -D PRIVATE_DEV=${CMAKE_CURRENT_SOURCE_DIR}/programs/private_dev.sh
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_input.cmake)
  set_tests_properties(${chapter}.bad.${name} PROPERTIES LABELS scene_file SKIP_REGULAR_EXPRESSION "SKIP: ")
endforeach()

# ---- The figures of docs/figures: each shown by its chapter's page, the geometry figures and
# the traced pixel present, every SVG free of scripts, linked files and named fonts.
add_test(NAME docs.figures_shown_and_plain
         COMMAND ${CMAKE_COMMAND} -D DOCS=${PROJECT_SOURCE_DIR}/docs -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/figures.cmake)

# ---- Nothing outside the build and temporary folders: /dev, the top of / and of the home
# folder, and the files git does not track in the source tree, listed before every other
# test and compared after them all (tests/programs/outside_writes.sh).
add_test(NAME outside_writes.listed_before
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/outside_writes.sh snapshot ${scratch}/outside_writes.txt
                 ${PROJECT_SOURCE_DIR})
add_test(NAME outside_writes.none_after
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/outside_writes.sh check ${scratch}/outside_writes.txt
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(outside_writes.listed_before PROPERTIES FIXTURES_SETUP outside_writes)
set_tests_properties(outside_writes.none_after PROPERTIES FIXTURES_CLEANUP outside_writes)
get_property(every_test DIRECTORY PROPERTY TESTS)
list(REMOVE_ITEM every_test outside_writes.listed_before outside_writes.none_after)
set_tests_properties(${every_test} PROPERTIES FIXTURES_REQUIRED outside_writes)
