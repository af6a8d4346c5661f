include(${doctest_DIR}/doctest.cmake)

# ---- Unit tests: every tests/test_*.cpp, one doctest binary, each TEST_CASE a CTest test.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(raystep_tests main.cpp ${unit_sources})
target_link_libraries(raystep_tests PRIVATE raystep_common doctest::doctest)
# test_intersection.cpp: chapter 03's binary128 reference takes its square root from libquadmath.
target_link_libraries(raystep_tests PRIVATE quadmath)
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

# ---- Chapter 03's cases mode: the committed example prints its TSV; a bad line is one line on
# stderr naming the line number, exit 2; a missing or empty file, exit 2.
set(ch03 $<TARGET_FILE:03_algebraic_vs_geometric>)
set(ch03_examples ${PROJECT_SOURCE_DIR}/chapters/03_algebraic_vs_geometric)
add_test(NAME 03_algebraic_vs_geometric.cases_example
         COMMAND ${CMAKE_COMMAND} -D EXIT=0
                 "-D STDOUT=^case.method.precision.hit.t.3.algebraic.float.hit.4.*5.robust.double.miss.nan.*12.reference.binary128.miss.nan"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${ch03} cases ${ch03_examples}/examples.cases)
add_test(NAME 03_algebraic_vs_geometric.cases_bad_line
         COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1 "-D STDERR=bad.cases: line 4: '0,5' is not a number"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${ch03} cases ${ch03_examples}/bad.cases)
add_test(NAME 03_algebraic_vs_geometric.cases_missing_file
         COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1 "-D STDERR=cannot read cases file"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${ch03} cases ${scratch}/no-such.cases)
add_test(NAME 03_algebraic_vs_geometric.cases_empty_file
         COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1 "-D STDERR=no cases"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${ch03} cases ${ch03_examples}/comments-only.cases)
add_test(NAME 03_algebraic_vs_geometric.cases_without_file
         COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1 "-D STDERR=expected 'cases FILE'"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake -- ${ch03} cases)
