raystep_add_chapter(12_triangles LIBRARIES raystep_obj_files raystep_scene_files raystep_fast_flags)

# --window flies the scene in chapter 11's window: with SDL2 (Debian: libsdl2-dev) as there,
# and Xlib for its lost-display handler; without SDL2 the chapter builds, and --window says why
# it cannot open.
find_package(SDL2 CONFIG QUIET)
if(SDL2_FOUND)
  target_sources(12_triangles PRIVATE ${PROJECT_SOURCE_DIR}/chapters/11_live/app/lost_display.cpp)
  target_link_libraries(12_triangles PRIVATE SDL2::SDL2)
  target_compile_definitions(12_triangles PRIVATE RAYSTEP_HAVE_WINDOW)
  find_package(X11 QUIET)
  if(X11_FOUND)
    target_link_libraries(12_triangles PRIVATE X11::X11)
    target_compile_definitions(12_triangles PRIVATE RAYSTEP_HAVE_X11)
  endif()
else()
  message(STATUS "raystep: 12_triangles built without --window: SDL2 not found; install the Debian "
                 "package 'libsdl2-dev' (sudo apt-get install libsdl2-dev)")
endif()

# ---- mesh_bench: chapter 12's tree over a mesh against Embree 3's triangles. Built with chapter
# 10's bench (preset `bench`, -DRAYSTEP_BENCH=ON); with chapter 10's flags (-march=native where
# asked, as Embree picks its own SIMD code for the CPU, and -ffp-contract=off, which the
# watertight test needs wherever FMA instructions are enabled).
if(RAYSTEP_BENCH)
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    add_executable(mesh_bench bench/mesh_bench.cpp)
    target_link_libraries(mesh_bench PRIVATE raystep_common raystep_obj_files raystep_fast_flags embree)
    set_target_properties(mesh_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  endif()
endif()
