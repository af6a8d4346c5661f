# The unit tests: each TEST_CASE a CTest test (doctest_discover_tests), in one binary for
# common/ and chapters 01 to 09 and 12 on, and in binaries of their own for chapters 10 and 11
# and for chapter 12's packets, which are built with chapter 10's flags. And every common/
# header compiled on its own.

# ---- Unit tests: one doctest binary, each TEST_CASE a CTest test. tests/unit/ mirrors the
# source: common/DIR/ tests common/DIR, chapters/NN_name/ a chapter, exercises/ the pages'
# exercises; chapters 10 and 11 have binaries of their own, built with chapter 10's flags.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/common/*/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/chapters/0[1-9]_*/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/chapters/1[2-9]_*/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/exercises/test_*.cpp)
list(FILTER unit_sources EXCLUDE REGEX "/12_triangles/test_.*packet.*\\.cpp$")  # with chapter 10's: below
add_executable(raystep_tests unit/support/main.cpp ${unit_sources})
target_link_libraries(raystep_tests PRIVATE raystep_common raystep_scene_files raystep_obj_files doctest::doctest)
# test_intersection.cpp: chapter 03's binary128 reference takes its square root from libquadmath.
target_link_libraries(raystep_tests PRIVATE quadmath)
target_compile_definitions(raystep_tests PRIVATE RAYSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(raystep_tests ADD_LABELS 1 PROPERTIES FIXTURES_REQUIRED outside_writes)

# ---- Chapter 10's unit tests, and chapter 12's of its packets, compiled with chapter 10's
# flags (-march=native, -ffp-contract=off) so they test the SIMD code 10_fast and 12_triangles run.
if(TARGET raystep_fast_flags)
  file(GLOB fast_unit_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/unit/chapters/10_fast/test_*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/unit/chapters/12_triangles/test_*packet*.cpp)
  add_executable(raystep_fast_tests unit/support/main.cpp ${fast_unit_sources})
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
    add_executable(raystep_fast_tests_${name} unit/support/main.cpp ${fast_unit_sources})
    target_link_libraries(raystep_fast_tests_${name} PRIVATE raystep_common doctest::doctest Threads::Threads)
    target_compile_options(raystep_fast_tests_${name} PRIVATE -ffp-contract=off -Wno-psabi -march=${march})
    doctest_discover_tests(raystep_fast_tests_${name} TEST_PREFIX "fast ${name}: " ADD_LABELS 1
                           PROPERTIES FIXTURES_REQUIRED outside_writes)
  endforeach()
endif()
# ---- Chapter 11's unit tests (its camera, table, keys, scripts and refinement: no window),
# with chapter 10's flags like chapter 10's own.
if(TARGET raystep_fast_flags)
  file(GLOB live_unit_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/unit/chapters/11_live/test_*.cpp)
  list(FILTER live_unit_sources EXCLUDE REGEX "/test_window_keys\\.cpp$")  # needs SDL2: below
  add_executable(raystep_live_tests unit/support/main.cpp ${live_unit_sources})
  target_link_libraries(raystep_live_tests PRIVATE raystep_common raystep_fast_flags doctest::doctest)
  target_compile_definitions(raystep_live_tests PRIVATE RAYSTEP_CHAPTER="11_live")
  # The window's key table, where SDL2 is here (as for 11_live itself).
  find_package(SDL2 CONFIG QUIET)
  if(SDL2_FOUND)
    target_sources(raystep_live_tests PRIVATE unit/chapters/11_live/test_window_keys.cpp)
    target_link_libraries(raystep_live_tests PRIVATE SDL2::SDL2)
  endif()
  doctest_discover_tests(raystep_live_tests TEST_PREFIX "live: " ADD_LABELS 1
                         PROPERTIES FIXTURES_REQUIRED outside_writes)
endif()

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
target_link_libraries(raystep_header_check PRIVATE raystep_common nlohmann_json::nlohmann_json)
