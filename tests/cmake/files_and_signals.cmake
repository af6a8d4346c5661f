# How every output is written and what a signal leaves: each chapter's file rules, interrupted
# writes, /dev/stdout and FIFOs, a mode without an image ignoring the image path, and chapter
# 08's reference cache read back and recomputed when broken.

foreach(chapter IN LISTS RAYSTEP_CHAPTERS)
  set(program $<TARGET_FILE:${chapter}>)
  # Modes, links, /dev/stdout and /dev/null (with a /dev of its own), pipes: how every file is
  # written, and that a chapter with files beside its image refuses a device for --out.
  add_test(NAME ${chapter}.file_rules
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/file_rules.sh ${program}
                   ${scratch}/${chapter}.file_rules ${CMAKE_CURRENT_SOURCE_DIR}/programs/private_dev.sh)
  set_tests_properties(${chapter}.file_rules PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")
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

# ---- Chapter 08's reference cache: read back on a second run, recomputed when the cached file
# is broken, and only ever a regular file.
if(TARGET 08_antialiasing)
  add_test(NAME 08_antialiasing.reference_cache
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:08_antialiasing> -D DIR=${scratch}/08_antialiasing.cache
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/reference_cache.cmake)
  add_test(NAME 08_antialiasing.reference_cache_regular_files_only
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:08_antialiasing> -D DIR=${scratch}/08_antialiasing.cache_kinds
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/reference_cache_kinds.cmake)
  set_tests_properties(08_antialiasing.reference_cache_regular_files_only PROPERTIES TIMEOUT 300)
endif()
