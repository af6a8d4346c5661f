raystep_add_chapter(12_triangles LIBRARIES raystep_obj_files)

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
