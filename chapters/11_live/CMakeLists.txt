# Chapter 11 needs SDL2 for its window (Debian: libsdl2-dev, which ships SDL2's CMake config);
# without it the tutorial builds and tests everything else and says what it skipped.
find_package(SDL2 CONFIG QUIET)
if(NOT SDL2_FOUND)
  message(STATUS "raystep: 11_live and its tests skipped: SDL2 not found; install the Debian "
                 "package 'libsdl2-dev' (sudo apt-get install libsdl2-dev)")
  return()
endif()
raystep_add_chapter(11_live LIBRARIES raystep_fast_flags SDL2::SDL2)
