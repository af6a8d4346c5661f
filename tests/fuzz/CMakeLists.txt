# libFuzzer targets (clang only: -fsanitize=fuzzer; the runtime is Debian's
# libclang-rt-14-dev). Built with AddressSanitizer and UndefinedBehaviorSanitizer, so a
# memory error or undefined behaviour is a finding too. Run: tests/fuzz/run.sh TARGET SECONDS.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
               -fno-omit-frame-pointer -g)

function(raystep_add_fuzzer name source)
  add_executable(${name} ${source})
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

# ---- Chapter 03's cases reader goes here once chapters/03_algebraic_vs_geometric lands:
# a target fuzz_cases (fuzz_cases.cpp) feeding bytes to
# std::vector<Case> read_cases(std::istream&) from chapters/03_algebraic_vs_geometric/cases.hpp,
# whose only allowed failure is raystep::UsageError("line N: ...") (one line, N in range).
# Add it to tests/fuzz/run.sh's list and to .ci/run's short run as well.
