# Every chapter program runs small and writes a valid PNG and JSON, prints its help and its
# report, draws every legal size and the same bytes for the same command; a long run shows its
# progress; ./raystep refuses words it does not take; chapter 03's cases mode and odd sizes;
# chapter 10's memory.

foreach(chapter IN LISTS RAYSTEP_CHAPTERS)
  set(program $<TARGET_FILE:${chapter}>)
  add_test(NAME ${chapter}.writes_png_and_json
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.smoke -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/smoke.cmake)
  add_test(NAME ${chapter}.help
           COMMAND ${CMAKE_COMMAND} -D EXIT=0 -D STDOUT=^usage: -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${program} --help)
  add_test(NAME ${chapter}.report_says_where_size_and_time
           COMMAND ${CMAKE_COMMAND} -D EXIT=0 -D STDERR_LINES=0 -D WORKDIR=${scratch}
                   "-D STDOUT=render time, median +~ [0-9.e+-]+ ms.*image written +${chapter}-report.png \\(32x24\\)"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                   ${program} --size 32x24 --out ${chapter}-report.png)
  # Every legal size, from one pixel up, and one odd large size.
  add_test(NAME ${chapter}.draws_tiny_and_odd_sizes
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.sizes -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   "-D SIZES=1x1 1x2 2x1 3x1 8x2 17x1 64x1 1x64 997x13"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/small_sizes.cmake)
  add_test(NAME ${chapter}.deterministic
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.deterministic
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/deterministic.cmake)
endforeach()

# ---- Progress: a long run shows a progress line on a terminal and none in a pipe
# (programs/progress.cmake). One test per long mode: ARGS make a run of a few seconds, LINE
# is what the line says after the program's name. Under the sanitizers a run is ten to thirty
# times slower, and a run that long spent minutes of the suite on one line: there a test takes
# SMALL, a smaller run of the same mode (a few seconds there too), and SMALL_LINE, its line.
function(raystep_progress_test name chapter args line)
  cmake_parse_arguments(PARSE_ARGV 4 progress "" "SMALL;SMALL_LINE" "")
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=" AND progress_SMALL)
    set(args ${progress_SMALL})
    set(line ${progress_SMALL_LINE})
  endif()
  add_test(NAME ${chapter}.progress.${name}
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${chapter}> -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.progress.${name} "-D ARGS=${args}" "-D LINE=${line}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/progress.cmake)
  set_tests_properties(${chapter}.progress.${name} PROPERTIES LABELS progress
                       SKIP_REGULAR_EXPRESSION "SKIP: ")
endfunction()
raystep_progress_test(frames 01_direction_table "--size 640x480 --frames 1000 --out p.png"
                      "comparison frame [0-9]+ of 1000"
                      SMALL "--size 640x480 --frames 200 --out p.png"
                      SMALL_LINE "comparison frame [0-9]+ of 200")
raystep_progress_test(frames 02_closest_hit "--size 640x480 --frames 400 --out p.png"
                      "frame [0-9]+ of 400"
                      SMALL "--size 640x480 --frames 80 --out p.png" SMALL_LINE "frame [0-9]+ of 80")
raystep_progress_test(lab 03_algebraic_vs_geometric "--size 1280x960 --out p.png"
                      "picture [0-9]+ of 14"
                      SMALL "--size 640x480 --out p.png" SMALL_LINE "picture [0-9]+ of 14")
raystep_progress_test(steps 10_fast "--steps --scene bench --frames 20"
                      "timing the steps, frame [0-9]+ of"
                      SMALL "--steps --scene bench --frames 4" SMALL_LINE "timing the steps, frame [0-9]+ of")
raystep_progress_test(crossover 10_fast "--crossover --frames 12"
                      "timing brute force against the BVH, frame pair [0-9]+ of"
                      SMALL "--crossover --frames 4"
                      SMALL_LINE "timing brute force against the BVH, frame pair [0-9]+ of")
if(TARGET 11_live)
  raystep_progress_test(orbit 11_live "--size 320x240 --path orbit --frames 1200 --out p.png"
                        "flying the orbit path, frame [0-9]+ of 1200"
                        SMALL "--size 320x240 --path orbit --frames 480 --out p.png"
                        SMALL_LINE "flying the orbit path, frame [0-9]+ of 480")
endif()
raystep_progress_test(reference 08_antialiasing "--size 320x240 --reference-cache cache --out p.png"
                      "reference row [0-9]+ of 240"
                      SMALL "--size 240x180 --reference-cache cache --out p.png"
                      SMALL_LINE "reference row [0-9]+ of 180")
raystep_progress_test(image 09_refraction "--size 1280x960 --frames 2 --threads 1 --out p.png"
                      "the image: row [0-9]+ of 1920"
                      SMALL "--size 640x480 --frames 2 --threads 1 --out p.png"
                      SMALL_LINE "the image: row [0-9]+ of 960")
raystep_progress_test(tessellation 12_triangles "--tessellation --out p.png"
                      "tessellation lab: scene [0-9]+ of 9"
                      SMALL "--size 320x240 --tessellation --out p.png"
                      SMALL_LINE "tessellation lab: scene [0-9]+ of 9")
# ---- ./raystep deps, render and test refuse a word after them before doing anything (no
# install, no build): one line and exit 2.
foreach(command deps render test)
  add_test(NAME raystep.${command}_refuses_arguments
           COMMAND ${CMAKE_COMMAND} -D EXIT=2 -D STDERR_LINES=1
                   "-D STDERR=^raystep: ${command} takes no arguments, got '--quiet' \\(only live passes its arguments on\\)"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${PROJECT_SOURCE_DIR}/raystep ${command} --quiet)
endforeach()

# ---- Chapter 03's cases mode: the committed example prints its TSV, and --special takes the
# special values (the bad files are rows of bad_cases.txt, above).
set(ch03 $<TARGET_FILE:03_algebraic_vs_geometric>)
set(ch03_examples ${PROJECT_SOURCE_DIR}/chapters/03_algebraic_vs_geometric)
add_test(NAME 03_algebraic_vs_geometric.cases_example
         COMMAND ${CMAKE_COMMAND} -D EXIT=0
                 "-D STDOUT=^case.method.precision.hit.t.3.algebraic.float.hit.4.*5.robust.double.miss.nan.*11.reference.binary128.miss.nan"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch03} cases ${ch03_examples}/examples.cases)
add_test(NAME 03_algebraic_vs_geometric.cases_special_allowed
         COMMAND ${CMAKE_COMMAND} -D EXIT=0
                 "-D STDOUT=^case[^\n]*\n(6[^\n]*miss[^\n]*\n)+(7[^\n]*miss[^\n]*\n)+(8[^\n]*float[^\n]*miss[^\n]*\n)+.*8.reference.binary128.hit.9.99"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch03} --special cases ${ch03_examples}/special.cases)

# Small and odd sizes: the stiff scene's cells are then smaller than their margins, and every
# pixel the program draws must still fall inside the image (1x1 once wrote outside it).
foreach(size 1x1 1x2 2x1 3x1 8x2 17x1 64x1 997x13)
  add_test(NAME 03_algebraic_vs_geometric.size_${size}
           COMMAND ${CMAKE_COMMAND} -D EXIT=0 -D STDERR_LINES=0 -D WORKDIR=${scratch}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                   ${ch03} --size ${size} --family none --out 03-size-${size}.png)
endforeach()

# ---- Chapter 10: a frame of the bench scene in under 10 MB.
if(TARGET 10_fast)
  # A frame of the bench scene at 640x480 in under 10 MB: the direction table, the image and
  # the scene, and no second copy of the table while the camera has not turned. (The
  # sanitizers' shadow memory would count too: not under them.)
  if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize=")
    add_test(NAME 10_fast.bench_frame_under_10_mb
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.memory
                     "-D ARGS=--scene bench --frames 2" -D KEY=peak_rss_mb -D LIMIT=10
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/json_at_most.cmake)
    # The same, started by a shell that holds 40 MB: the peak reported is the program's own.
    add_test(NAME 10_fast.peak_memory_is_its_own_not_its_parents
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.memory_parent
                     "-D ARGS=--scene bench --frames 2" -D KEY=peak_rss_mb -D LIMIT=10 -D PARENT_MB=40
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/json_at_most.cmake)
  endif()
endif()
