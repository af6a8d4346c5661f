# libFuzzer targets (clang only: -fsanitize=fuzzer; the runtime is Debian's
# libclang-rt-14-dev). Built with AddressSanitizer and UndefinedBehaviorSanitizer, so a
# memory error or undefined behaviour is a finding too. Run: tests/fuzz/run.sh TARGET SECONDS.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
               -fno-omit-frame-pointer -g)

function(raystep_add_fuzzer name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE raystep_common)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzzers ${name})
endfunction()

add_custom_target(fuzzers)
raystep_add_fuzzer(fuzz_intersect fuzz_intersect.cpp)
raystep_add_fuzzer(fuzz_cli fuzz_cli.cpp)

# Chapter 03's reader of the learners' cases files (chapters/03_algebraic_vs_geometric/cases.hpp).
raystep_add_fuzzer(fuzz_cases fuzz_cases.cpp)

# The command line and then a render at the size it asks for, through chapters 02-07's code.
raystep_add_fuzzer(fuzz_render fuzz_render.cpp)
target_link_libraries(fuzz_render PRIVATE quadmath)  # chapter 03's binary128 reference

# The scene files' reader (common/scene/scene_file.cpp), and its writer on what it accepts: the
# library's sources compiled into the target, so that libFuzzer sees their coverage.
raystep_add_fuzzer(fuzz_scene fuzz_scene.cpp ${RAYSTEP_SCENE_FILE_SOURCES})
target_link_libraries(fuzz_scene PRIVATE nlohmann_json::nlohmann_json)

# The OBJ mesh reader (common/scene/obj_*.cpp, with tinyobjloader's code compiled in
# obj_file.cpp), then placed_in_box and rays on what it reads: the library's sources compiled
# into the target, as for fuzz_scene, tinyobjloader's included.
raystep_add_fuzzer(fuzz_obj fuzz_obj.cpp ${RAYSTEP_OBJ_FILE_SOURCES})
target_include_directories(fuzz_obj SYSTEM PRIVATE ${TINYOBJLOADER_INCLUDE_DIR})
