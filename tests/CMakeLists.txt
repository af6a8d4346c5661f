include(${doctest_DIR}/doctest.cmake)

# ---- Unit tests: every tests/test_*.cpp, one doctest binary, each TEST_CASE a CTest test.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(raystep_tests main.cpp ${unit_sources})
target_link_libraries(raystep_tests PRIVATE raystep_common doctest::doctest)
target_compile_definitions(raystep_tests PRIVATE RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(raystep_tests ADD_LABELS 1)

# ---- Tools the program tests use.
add_executable(png_tool png_tool.cpp)
target_link_libraries(png_tool PRIVATE raystep_stb raystep_warnings)
add_executable(docsync docsync.cpp)
target_link_libraries(docsync PRIVATE raystep_warnings)

set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(expect ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake --)

# ---- Every chapter program: runs small and writes a valid PNG and JSON; bad input gets one
# line on stderr and exit 2; an output it cannot write gets exit 1 and no file; the image in
# docs/images is what it draws now.
foreach(chapter IN LISTS RAYSTEP_CHAPTERS)
  set(program $<TARGET_FILE:${chapter}>)
  add_test(NAME ${chapter}.writes_png_and_json
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.smoke -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
  add_test(NAME ${chapter}.help
           COMMAND ${CMAKE_COMMAND} -D EXIT=0 -D STDOUT=^usage: -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${program} --help)
  add_test(NAME ${chapter}.unknown_flag
           COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1 "-D STDERR=^${chapter}: error: unknown option '--bogus'"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${program} --bogus)
  add_test(NAME ${chapter}.bad_size
           COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1 "-D STDERR=--size: expected WxH"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${program} --size 640x48O)
  add_test(NAME ${chapter}.unwritable_output
           COMMAND ${CMAKE_COMMAND} -D EXIT=1 -D STDERR_LINES=1 "-D STDERR=cannot write"
                   -D ABSENT=${scratch}/missing-folder
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake --
                   ${program} --size 8x8 --out ${scratch}/missing-folder/x.png)
  add_test(NAME ${chapter}.image_matches_docs
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.image -D DOCS_IMAGES=${PROJECT_SOURCE_DIR}/docs/images
                   -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/image_matches_docs.cmake)
  set_tests_properties(${chapter}.image_matches_docs PROPERTIES LABELS images)
endforeach()

# ---- The docs: every quoted region is the code it quotes, every printed report is what the
# program prints now (measured values, marked "~", aside).
add_test(NAME docs.quotes_match_source
         COMMAND docsync --check --root ${PROJECT_SOURCE_DIR} --bin $<TARGET_FILE_DIR:01_direction_table>
                 --work ${scratch}/docsync)
add_custom_target(docs
  COMMAND docsync --update --root ${PROJECT_SOURCE_DIR} --bin $<TARGET_FILE_DIR:01_direction_table>
          --work ${scratch}/docsync
  DEPENDS docsync ${RAYSTEP_CHAPTERS}
  COMMENT "Refreshing the code and reports quoted in docs/ and README.md"
  VERBATIM USES_TERMINAL)

# ---- Chapter 08's unit tests, compiled with chapter 08's flags (-march=native,
# -ffp-contract=off) so they test the SIMD code 08_fast runs.
if(TARGET raystep_fast_flags)
  add_executable(raystep_fast_tests main.cpp fast/test_fast.cpp)
  target_link_libraries(raystep_fast_tests PRIVATE raystep_common raystep_fast_flags doctest::doctest)
  doctest_discover_tests(raystep_fast_tests TEST_PREFIX "fast: " ADD_LABELS 1)
endif()
if(TARGET 08_fast)
  # The same image from 1 and 2 threads, and from 08_fast and 07_reflections on the bench.
  add_test(NAME 08_fast.threads_same_image
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:08_fast> -D DIR=${scratch}/08_fast.threads
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene random50 --size 203x97 --threads 1"
                   "-D B=--scene random50 --size 203x97 --threads 2"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fast/same_image.cmake)
  if(TARGET 07_reflections)
    add_test(NAME 08_fast.bench_same_image_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:08_fast>
                     -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/08_fast.vs07
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench" "-D B=--scene bench"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/fast/same_image.cmake)
  endif()
endif()
