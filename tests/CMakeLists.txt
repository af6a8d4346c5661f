# The tests, by area (tests/cmake/): each file says what it checks.
#   unit.cmake               the doctest unit tests (tests/unit/, laid out like the source) and
#                            every common/ header compiled alone
#   bad_input.cmake          the bad-input table and each chapter's refused flags
#   programs.cmake           every program runs, helps, reports, draws every size the same way
#                            twice, shows its progress; chapter 03's cases mode, 10's memory
#   files_and_signals.cmake  how outputs are written, and what an interruption leaves
#   images.cmake             the images and figures the pages show, and where chapters agree
#   live.cmake               chapter 11's window
#   docs.cmake               the pages bound to the code, and the docs targets
#   povray.cmake             POV-Ray's pictures of our scenes against ours
#   scene_files.cmake        the scene files: each built-in scene's twin, malformed files
#   layout.cmake             the shape of common/ and chapters/
# The scripts those tests run are in tests/programs/, the tools they use in tests/tools/.
include(${doctest_DIR}/doctest.cmake)

# ---- Tools the program tests use.
add_executable(png_tool tools/png_tool.cpp)
target_link_libraries(png_tool PRIVATE raystep_stb raystep_warnings)
add_executable(docsync tools/docsync.cpp)
target_link_libraries(docsync PRIVATE raystep_warnings)
add_executable(pagecheck tools/pagecheck.cpp)
target_link_libraries(pagecheck PRIVATE raystep_warnings)
add_executable(layout_check tools/layout_check.cpp)
target_link_libraries(layout_check PRIVATE raystep_warnings)
# povray_compare runs the chapter programs beside it, so it is built into the same folder.
add_executable(povray_compare tools/povray_compare.cpp)
target_link_libraries(povray_compare PRIVATE raystep_common raystep_scene_files)
set_target_properties(povray_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(expect ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --)
# The program the shell's own rules are tried on (the whole bad-input table, stdout, signals).
set(bad_input_program 02_closest_hit)
file(MAKE_DIRECTORY ${scratch})

include(cmake/unit.cmake)
include(cmake/bad_input.cmake)
include(cmake/programs.cmake)
include(cmake/files_and_signals.cmake)
include(cmake/images.cmake)
include(cmake/live.cmake)
include(cmake/docs.cmake)
include(cmake/povray.cmake)
include(cmake/scene_files.cmake)
include(cmake/layout.cmake)

# ---- Fuzz targets (libFuzzer: clang only). Preset "fuzz" turns this on; tests/fuzz/run.sh runs them.
option(RAYSTEP_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(RAYSTEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "raystep: RAYSTEP_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with CXX=clang++ or use the preset 'fuzz'")
  endif()
  add_subdirectory(fuzz)
endif()

# ---- Nothing outside the build and temporary folders: /dev, the top of / and of the home
# folder, and the files git does not track in the source tree, listed before every other
# test and compared after them all (tests/programs/outside_writes.sh).
# This block stays last: the directory's TESTS property lists every test defined before it
# (the files above are included into this directory, so theirs too).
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
