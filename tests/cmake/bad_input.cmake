# ---- The bad inputs: one line each in bad_inputs.txt, which docs/robustness.md shows as a
# table (docsync builds it from the same file). Chapter 03's bad cases files are in
# bad_cases.txt, in the same format, tried on that program only. The code they try is the
# shell's, the same in every chapter: the whole table runs against the shell itself
# (tests/unit/common/shell/test_bad_inputs.cpp) and against one program; each chapter runs the
# rows about its own files and modes (setup "only:CHAPTER") and, for its image mode, one smoke
# row: its outputs are checked by the shell before its work.
# Each chapter's own flags are refused the same way (raystep_bad_flags, below). Every test here
# but chapter 11's window flags and its bad event line has the label bad_input.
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

# One row of a table read above, run against one chapter (tests/programs/bad_input.cmake):
# CHAPTER.bad.NAME, with LABEL.
function(raystep_bad_input_test chapter name label)
  add_test(NAME ${chapter}.bad.${name}
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${chapter}> -D NAME=${chapter}
                   -D WORKDIR=${scratch}/${chapter}.bad/${name} -D EXIT=${bad_${name}_exit}
                   "-D ARGS=${bad_${name}_args}" "-D MESSAGE=${bad_${name}_message}"
                   -D SETUP=${bad_${name}_setup} -D SOURCE=${PROJECT_SOURCE_DIR}
                   -D PRIVATE_DEV=${CMAKE_CURRENT_SOURCE_DIR}/programs/private_dev.sh
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_input.cmake)
  set_tests_properties(${chapter}.bad.${name} PROPERTIES LABELS ${label} SKIP_REGULAR_EXPRESSION "SKIP: ")
endfunction()

# The rows each chapter runs: every bad input gets its one line on stderr and its exit code,
# and leaves nothing behind.
foreach(chapter IN LISTS RAYSTEP_CHAPTERS)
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
    raystep_bad_input_test(${chapter} ${name} bad_input)
  endforeach()
endforeach()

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

# ---- Chapter 07: bad pixels for --trace-pixel.
if(TARGET 07_reflections)
  set(ch07 $<TARGET_FILE:07_reflections>)
  set(ch07_bad
      "trace_pixel_no_comma|--trace-pixel 3|--trace-pixel: expected X,Y inside the 16x12 image \\(0 to 15, 0 to 11\\), got '3'"
      "trace_pixel_outside|--trace-pixel 16,0|--trace-pixel: expected X,Y inside the 16x12 image \\(0 to 15, 0 to 11\\), got '16,0'"
      "trace_pixel_words|--trace-pixel x,y|--trace-pixel: expected X,Y inside the 16x12 image \\(0 to 15, 0 to 11\\), got 'x,y'")
  raystep_bad_flags(07_reflections ${ch07} "${ch07_bad}")
endif()

# ---- Chapter 08's flags.
if(TARGET 08_antialiasing)
  set(ch08 $<TARGET_FILE:08_antialiasing>)
  set(ch08_bad
      "spp_zero|--spp 0|--spp: 0 is out of range \\(1 to 256\\)"
      "spp_not_square|--method stratified --spp 5|--spp: 5 is not a square number of samples"
      "method_unknown|--method wavelet|--method: 'wavelet' is not one of adaptive, grid, stratified, halton"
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
  raystep_bad_flags(08_antialiasing ${ch08} "${ch08_bad}")
endif()

# ---- Chapter 09's flags.
if(TARGET 09_refraction)
  set(ch09 $<TARGET_FILE:09_refraction>)
  set(ch09_bad
      "scene_unknown|--scene water|--scene: 'water' is not one of glass, chapter07"
      "fresnel_unknown|--fresnel fast|--fresnel: 'fast' is not one of exact, schlick"
      "max_depth_too_deep|--max-depth 17|--max-depth: 17 is out of range \\(0 to 16\\)"
      "plot_dash|--plot -|--plot: '-' is not a file name here"
      "plot_same_as_out|--plot ${scratch}/09_refraction-bad.png|--plot '[^']*09_refraction-bad.png' is the same file as --out '[^']*09_refraction-bad.png'"
      "fresnel_without_glass|--scene chapter07 --fresnel schlick|--fresnel: not used by --scene chapter07")
  raystep_bad_flags(09_refraction ${ch09} "${ch09_bad}")
endif()

# ---- Chapter 10: the fast renderer's settings with the scalar renderer, which has none of them.
if(TARGET 10_fast)
  set(ch10_bad "")
  foreach(flag --threads=2 --accel=bvh --exact)  # three of the five: one loop refuses them all
    string(REGEX REPLACE "=.*" "" name ${flag})
    string(REGEX REPLACE "^--" "" row ${name})
    string(REPLACE "-" "_" row ${row})
    list(APPEND ch10_bad "scalar_${row}|--renderer scalar ${flag}|${name}: not used by --renderer scalar")
  endforeach()
  raystep_bad_flags(10_fast $<TARGET_FILE:10_fast> "${ch10_bad}")
endif()

# ---- Chapter 11's flags, the window's own flags (refused before a window opens, no display
# needed), and a bad event script.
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
endif()

# ---- Chapter 12: the model's file. Each bad file is one line naming it (and the line where it
# applies), exit 2, and no image: assimp-testmodels' own bad files, and some of ours.
if(TARGET 12_triangles)
  set(ch12 $<TARGET_FILE:12_triangles>)
  set(obj_models /usr/share/assimp/models/OBJ)
  file(WRITE ${scratch}/ch12-nan.obj "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")
  file(WRITE ${scratch}/ch12-index.obj "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
  set(ch12_bad
      "model_missing|--model ${scratch}/no-such-model.obj|.*no-such-model.obj: cannot read it: No such file or directory"
      "model_folder|--model ${scratch}|.*scratch: .*"
      "model_endless|--model /dev/zero|/dev/zero: .*"
      "model_points_only|--model ${obj_models}/testpoints.obj|.*testpoints.obj: no triangles: .*points.*"
      "model_bad_number|--model ${obj_models}/number_formats.obj|.*number_formats.obj: line 11.*not a number"
      "model_utf16|--model ${obj_models}/box_UTF16BE.obj|.*box_UTF16BE.obj: UTF-16 .*"
      "model_nan|--model ${scratch}/ch12-nan.obj|.*ch12-nan.obj: line 3.*"
      "model_index_out_of_range|--model ${scratch}/ch12-index.obj|.*ch12-index.obj: line 4.*"
      "events_without_window|--events x|--events: needs --window"
      "passes_without_window|--passes 4|--passes: needs --window"
      "window_with_out|--window|--out: not used in --window mode"
      "shots_without_window|--shots .|--shots: needs --window")
  raystep_bad_flags(12_triangles ${ch12} "${ch12_bad}")
endif()
