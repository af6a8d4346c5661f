# What the programs draw: each chapter's image is the one in docs/images, and so are chapter
# 08's specks; chapter 09's plot and chapter 07's traced pixel are their figures in
# docs/figures; the same image from 1 and 2 threads; and where two chapters should agree, the
# same bytes (or the contract between them) and the same counts.

foreach(chapter IN LISTS RAYSTEP_CHAPTERS)
  set(program $<TARGET_FILE:${chapter}>)
  add_test(NAME ${chapter}.image_matches_docs
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${program} -D NAME=${chapter}
                   -D DIR=${scratch}/${chapter}.image -D DOCS_IMAGES=${PROJECT_SOURCE_DIR}/docs/images
                   -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/image_matches_docs.cmake)
  set_tests_properties(${chapter}.image_matches_docs PROPERTIES LABELS images)
endforeach()

# ---- Chapter 07's traced pixel: the bytes it prints are the image's, and its figure is the one
# docs/07-reflections.md shows.
if(TARGET 07_reflections)
  add_test(NAME 07_reflections.traced_pixel_is_the_image_pixel
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/07_reflections.traced -D PIXEL=212,346
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> -D FIGURE=${PROJECT_SOURCE_DIR}/docs/figures/07-traced-pixel.svg
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/traced_pixel.cmake)
endif()

# ---- Chapter 08's specks scene.
if(TARGET 08_antialiasing)
  add_test(NAME 08_antialiasing.specks_image_matches_docs
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:08_antialiasing> -D DIR=${scratch}/08_antialiasing.specks
                   -D DOCS_IMAGES=${PROJECT_SOURCE_DIR}/docs/images -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/specks_matches_docs.cmake)
  set_tests_properties(08_antialiasing.specks_image_matches_docs PROPERTIES LABELS images)
endif()

# ---- Chapter 09: its plot is the page's figure; on chapter 07's gallery it draws chapter 07's
# bytes and counts chapter 07's rays; the same image from 1 and 2 threads.
if(TARGET 09_refraction)
  set(ch09 $<TARGET_FILE:09_refraction>)
  add_test(NAME 09_refraction.plot_matches_docs
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch09} -D DIR=${scratch}/09_refraction.plot
                   "-D ARGS=--size 32x24 --plot ${scratch}/09_refraction.plot/figure.svg"
                   -D FIGURE=${PROJECT_SOURCE_DIR}/docs/figures/09-cos-t-error.svg
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/plot_matches_docs.cmake)
  add_test(NAME 09_refraction.threads_same_image
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch09} -D DIR=${scratch}/09_refraction.threads
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--size 203x97 --threads 1"
                   "-D B=--size 203x97 --threads 2"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
  if(TARGET 07_reflections)
    add_test(NAME 09_refraction.chapter07_same_image_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch09} -D PROGRAM_B=$<TARGET_FILE:07_reflections>
                     -D DIR=${scratch}/09_refraction.vs07 -D PNG_TOOL=$<TARGET_FILE:png_tool>
                     "-D A=--scene chapter07" "-D B=--scene gallery"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    add_test(NAME 09_refraction.chapter07_same_counts_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch09} -D PROGRAM_B=$<TARGET_FILE:07_reflections>
                     -D DIR=${scratch}/09_refraction.counts07
                     "-D A=--scene chapter07 --size 160x120" "-D B=--scene gallery --size 160x120"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_counts.cmake)
  endif()
endif()

# ---- Chapter 10: the same image from 1 and 2 threads, and from 10_fast and chapters 07 and 09.
if(TARGET 10_fast)
  # The same image from 1 and 2 threads, and from 10_fast and 07_reflections on the bench.
  add_test(NAME 10_fast.threads_same_image
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.threads
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene random50 --size 203x97 --threads 1"
                   "-D B=--scene random50 --size 203x97 --threads 2"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
  # The glass scene's rays regrouped across packets: still the same image from 1 and 2 threads.
  add_test(NAME 10_fast.glass_threads_same_image
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.glass_threads
                   -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene glass --size 203x97 --threads 1"
                   "-D B=--scene glass --size 203x97 --threads 2"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
  # How full the glass scene's packets were, the figure of docs/10-fast.md: its numbers are those
  # of 16-lane packets (AVX-512), so it is drawn the same only where the packets are that wide.
  if(EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo cpuinfo_10)
    if(cpuinfo_10 MATCHES " avx512f ")
      add_test(NAME 10_fast.lanes_figure_matches_docs
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.lanes
                       "-D ARGS=--scene glass --lanes-figure ${scratch}/10_fast.lanes/figure.svg"
                       -D FIGURE=${PROJECT_SOURCE_DIR}/docs/figures/10-lanes.svg
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/plot_matches_docs.cmake)
    endif()
  endif()
  if(TARGET 07_reflections)
    # The contract between the two: at most one level on at most 0.05 % of pixels; with
    # --exact, the same bytes; and the same counts on the bench scene and the gallery.
    add_test(NAME 10_fast.bench_same_image_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                     -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.vs07
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench" "-D B=--scene bench"
                     -D LEVELS=1 -D SHARE=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    add_test(NAME 10_fast.bench_within_contract_of_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                     -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.contract07
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench" "-D B=--scene bench"
                     -D LEVELS=0 -D SHARE=0.0005 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    add_test(NAME 10_fast.exact_same_image_as_07
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                     -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.exact07
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene bench --exact" "-D B=--scene bench"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
    if(TARGET 09_refraction)
      # Chapter 09's glass scene: with --exact, chapter 09's own bytes (every lane, in glass or in
      # air, by chapter 09's arithmetic in SIMD, operation for operation).
      add_test(NAME 10_fast.glass_exact_same_image_as_10
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                       -D PROGRAM_B=$<TARGET_FILE:09_refraction> -D DIR=${scratch}/10_fast.exact10
                       -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene glass --exact --size 160x120"
                       "-D B=--scene glass --size 160x120" -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
      # ... and chapter 09's counts: every ray, test and hit, the glass regrouped or not.
      add_test(NAME 10_fast.glass_same_counts_as_09
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                       -D PROGRAM_B=$<TARGET_FILE:09_refraction> -D DIR=${scratch}/10_fast.counts09
                       "-D A=--scene glass --size 160x120 --exact --accel brute" "-D B=--scene glass --size 160x120"
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_counts.cmake)
      # With the shortcuts, the contract: no pixel more than one level off, at most 0.05 % off.
      foreach(rule levels:1:0 share:0:0.0005)
        string(REPLACE ":" ";" parts ${rule})
        list(GET parts 0 rule_name)
        list(GET parts 1 levels)
        list(GET parts 2 share)
        add_test(NAME 10_fast.glass_within_contract_of_10.${rule_name}
                 COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                         -D PROGRAM_B=$<TARGET_FILE:09_refraction> -D DIR=${scratch}/10_fast.contract10.${rule_name}
                         -D PNG_TOOL=$<TARGET_FILE:png_tool> "-D A=--scene glass" "-D B=--scene glass"
                         -D LEVELS=${levels} -D SHARE=${share} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
      endforeach()
    endif()
    foreach(scene bench:bench chapter07:gallery)
      string(REPLACE ":" ";" names ${scene})
      list(GET names 0 scene_08)
      list(GET names 1 scene_07)
      add_test(NAME 10_fast.${scene_08}_same_counts_as_07
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast>
                       -D PROGRAM_B=$<TARGET_FILE:07_reflections> -D DIR=${scratch}/10_fast.counts.${scene_08}
                       "-D A=--scene ${scene_08} --size 160x120 --exact --accel brute"
                       "-D B=--scene ${scene_07} --size 160x120"
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_counts.cmake)
    endforeach()
  endif()
endif()

# ---- Chapter 11: the seed's fixed view draws chapter 10's bytes.
if(TARGET 11_live)
  set(ch11 $<TARGET_FILE:11_live>)
  if(TARGET 10_fast)
    add_test(NAME 11_live.seed_view_is_08_image
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch11} -D PROGRAM_B=$<TARGET_FILE:10_fast>
                     -D DIR=${scratch}/11_live.vs08 -D PNG_TOOL=$<TARGET_FILE:png_tool>
                     "-D A=--scene bench --frames 1 --path still" "-D B=--scene bench"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/same_image.cmake)
  endif()
endif()
