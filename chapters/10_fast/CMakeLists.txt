# Chapter 10 is compiled for the machine it runs on (-march=native: AVX-512 or AVX2 where the
# CPU has them; the SIMD wrapper falls back to plain code elsewhere). -ffp-contract=off keeps
# a*b+c two roundings, as in every other chapter, so the images stay comparable.
option(RAYSTEP_NATIVE "Compile chapter 10 with -march=native" ON)
find_package(Threads REQUIRED)
add_library(raystep_fast_flags INTERFACE)
# -Wno-psabi: without AVX-512 (RAYSTEP_NATIVE=OFF or an older CPU) g++ and clang note that 64-byte
# vectors are passed differently than they would be with it; every function here is inline
# and compiled one way per program, so there is no mixed ABI to warn about.
target_compile_options(raystep_fast_flags INTERFACE -ffp-contract=off
                       $<$<BOOL:${RAYSTEP_NATIVE}>:-march=native>
                       -Wno-psabi)
target_link_libraries(raystep_fast_flags INTERFACE Threads::Threads)
raystep_add_chapter(10_fast LIBRARIES raystep_scene_files raystep_fast_flags)

# ---- bench: 10_fast against chapter 07 and Embree 3. Not part of the tutorial's
# build: configure with -DRAYSTEP_BENCH=ON (preset `bench`) and Debian's libembree-dev.
option(RAYSTEP_BENCH "Build the bench program (needs Embree 3: apt-get install libembree-dev)" OFF)
if(RAYSTEP_BENCH)
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    add_executable(bench bench/bench.cpp)
    target_link_libraries(bench PRIVATE raystep_common raystep_scene_files raystep_fast_flags embree)
    set_target_properties(bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    message(STATUS "raystep: building bench with Embree ${embree_VERSION}")
  else()
    message(WARNING "raystep: bench not built: Embree 3 not found; install the Debian package "
                    "'libembree-dev' (sudo apt-get install libembree-dev)")
  endif()
endif()
