# The pages bound to the code: quoted regions and printed reports (docsync), the rules of a book
# a learner finishes (pagecheck), the exercises whose outcome a program prints, the figures;
# and the targets docs and docs-remeasure that refresh what the pages quote.

# ---- The docs: every quoted region is the code it quotes, every printed report is what the
# program prints now (measured values, marked "~", aside).
# A chapter not built here (11_live without SDL2) keeps its printed reports as they are.
set(docsync_skips "")
if(NOT TARGET 11_live)
  set(docsync_skips --skip-program 11_live)
endif()
# POV-Ray's reports are printed in docs/povray.md; without povray they stay as they are.
find_program(POVRAY povray)
if(NOT POVRAY)
  list(APPEND docsync_skips --skip-program povray_compare)
  message(STATUS "raystep: the POV-Ray comparisons will say SKIP: povray not found; install the Debian "
                 "package 'povray' (sudo apt-get install povray, or ./raystep deps)")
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
# are worked out by tests/unit/exercises/test_exercises_*.cpp).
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

# ---- The figures of docs/figures: each shown by its chapter's page, the geometry figures and
# the traced pixel present, every SVG free of scripts, linked files and named fonts.
add_test(NAME docs.figures_shown_and_plain
         COMMAND ${CMAKE_COMMAND} -D DOCS=${PROJECT_SOURCE_DIR}/docs -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/figures.cmake)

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
