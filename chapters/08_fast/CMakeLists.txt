# Chapter 08 is compiled for the machine it runs on (-march=native: AVX-512 or AVX2 where the
# CPU has them; the SIMD wrapper falls back to plain code elsewhere). -ffp-contract=off keeps
# a*b+c two roundings, as in every other chapter, so the images stay comparable.
option(RAYSTEP_NATIVE "Compile chapter 08 with -march=native" ON)
find_package(Threads REQUIRED)
add_library(raystep_fast_flags INTERFACE)
target_compile_options(raystep_fast_flags INTERFACE -ffp-contract=off
                       $<$<BOOL:${RAYSTEP_NATIVE}>:-march=native>)
target_link_libraries(raystep_fast_flags INTERFACE Threads::Threads)
raystep_add_chapter(08_fast LIBRARIES raystep_fast_flags)
