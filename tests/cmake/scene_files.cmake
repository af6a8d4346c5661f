# ---- Each built-in scene's twin in scenes/ draws the same bytes and counts the same as the
# built-in scene, in every chapter that has that scene (programs/scene_twin.cmake); chapter
# 10's generated scenes round-trip through a file it writes itself (--write-scene-file).
# Rows "CHAPTER|SCENE|the built-in's arguments|the twin's arguments".
set(scene_twins
    "04_planes|ground||--scene-file scenes/ground.json"
    "05_shading|ground||--scene-file scenes/ground.json"
    "06_shadows|ground||--scene-file scenes/ground.json"
    "07_reflections|gallery||--scene-file scenes/gallery.json"
    "07_reflections|bench|--scene bench|--scene-file scenes/bench.json"
    "07_reflections|mirrors|--scene mirrors|--scene-file scenes/mirrors.json"
    "08_antialiasing|gallery|--table none|--table none --scene-file scenes/gallery.json"
    "08_antialiasing|specks|--table none --scene specks|--table none --scene-file scenes/specks.json"
    "09_refraction|glass||--scene-file scenes/glass.json"
    "09_refraction|gallery|--scene chapter07|--scene-file scenes/gallery.json"
    "10_fast|gallery|--scene chapter07|--scene-file scenes/gallery.json"
    "10_fast|bench|--scene bench|--scene-file scenes/bench.json"
    "10_fast|glass|--scene glass|--scene-file scenes/glass.json")
foreach(entry IN LISTS scene_twins)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 chapter)
  list(GET parts 1 scene)
  list(GET parts 2 built_in)
  list(GET parts 3 twin)
  add_test(NAME ${chapter}.scene_twin.${scene}
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${chapter}> -D DIR=${scratch}/${chapter}.twin.${scene}
                   -D SIZE=48x36 "-D A=${built_in}" "-D B=${twin}" -D SOURCE=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/scene_twin.cmake)
  set_tests_properties(${chapter}.scene_twin.${scene} PROPERTIES LABELS scene_file)
endforeach()
foreach(n 50 500 5000)
  add_test(NAME 10_fast.scene_twin.random${n}_written_and_read
           COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:10_fast> -D DIR=${scratch}/10_fast.twin.random${n}
                   -D SIZE=48x36 "-D A=--scene random${n}" "-D WRITE=--scene random${n}" "-D B=--scene-file WRITTEN"
                   -D SOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/scene_twin.cmake)
  set_tests_properties(10_fast.scene_twin.random${n}_written_and_read PROPERTIES LABELS scene_file)
endforeach()

# ---- Malformed scene files (programs/bad_scene_files.txt, the bad inputs' format and runner):
# a row runs against 05_shading, or with "only:CHAPTER" against that chapter, labelled
# scene_file. The reader itself is tried on every kind of malformed file by
# tests/unit/common/scene/test_scene_file_errors.cpp.
foreach(name IN LISTS bad_scene_file_names)
  set(chapter 05_shading)
  if(bad_${name}_setup MATCHES "(^|,)only:([0-9a-z_]+)")
    set(chapter ${CMAKE_MATCH_2})
  endif()
  if(NOT TARGET ${chapter})  # 11_live without SDL2
    continue()
  endif()
  raystep_bad_input_test(${chapter} ${name} scene_file)
endforeach()
