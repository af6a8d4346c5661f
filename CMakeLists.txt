cmake_minimum_required(VERSION 3.25)
project(raystep LANGUAGES CXX
        DESCRIPTION "A fast ray tracer, one chapter at a time")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RAYSTEP_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(RAYSTEP_TESTS "Build the doctest suite" ON)

# ---- Dependencies: Debian packages only, with one line saying which to install.
function(raystep_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "raystep: ${what} not found: install the Debian package '${package}' (sudo apt-get install ${package})")
  endif()
endfunction()

find_package(glm CONFIG QUIET)
raystep_require(glm_FOUND "GLM" libglm-dev)

find_path(STB_INCLUDE_DIR stb/stb_image_write.h)
find_library(STB_LIBRARY NAMES stb)
if(STB_INCLUDE_DIR AND STB_LIBRARY)
  set(stb_FOUND TRUE)
endif()
raystep_require(stb_FOUND "stb_image_write (stb/stb_image_write.h and libstb)" libstb-dev)
add_library(raystep_stb INTERFACE)
target_include_directories(raystep_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})
target_link_libraries(raystep_stb INTERFACE ${STB_LIBRARY})

# The scene files (docs/scene-files.md) are JSON, read with nlohmann-json.
find_package(nlohmann_json 3 CONFIG QUIET)
raystep_require(nlohmann_json_FOUND "nlohmann-json 3 (the scene files' JSON reader)" nlohmann-json3-dev)

# Chapter 12's meshes come from Wavefront OBJ files, read with tinyobjloader (header only:
# common/scene/obj_file.cpp says why it is compiled there rather than linked).
find_path(TINYOBJLOADER_INCLUDE_DIR tiny_obj_loader.h)
if(TINYOBJLOADER_INCLUDE_DIR)
  set(tinyobjloader_FOUND TRUE)
endif()
raystep_require(tinyobjloader_FOUND "tinyobjloader (tiny_obj_loader.h, the OBJ meshes' reader)" libtinyobjloader-dev)
# The model chapter 12 draws, and the real and broken OBJ files its tests read, are Debian's
# assimp-testmodels: data, but the chapter's picture needs it as much as any library.
set(RAYSTEP_OBJ_MODELS /usr/share/assimp/models/OBJ CACHE PATH "Where assimp-testmodels' OBJ files are")
if(EXISTS ${RAYSTEP_OBJ_MODELS}/WusonOBJ.obj)
  set(assimp_models_FOUND TRUE)
endif()
raystep_require(assimp_models_FOUND "assimp's test models (${RAYSTEP_OBJ_MODELS}/WusonOBJ.obj)" assimp-testmodels)

if(RAYSTEP_TESTS)
  find_package(doctest CONFIG QUIET)
  raystep_require(doctest_FOUND "doctest" doctest-dev)
endif()

# ---- Warnings, the same for every target of ours.
add_library(raystep_warnings INTERFACE)
target_compile_options(raystep_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${RAYSTEP_WERROR}>:-Werror>)

# ---- common/: header-only, one idea per header.
add_library(raystep_common INTERFACE)
target_include_directories(raystep_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raystep_common INTERFACE glm::glm raystep_stb raystep_warnings)
# GLM: radians everywhere, and no implicit conversions we did not ask for.
target_compile_definitions(raystep_common INTERFACE GLM_FORCE_RADIANS GLM_FORCE_EXPLICIT_CTOR)

# ---- The scene-file library: scenes read from JSON, written back and exported for POV-Ray,
# behind one header (common/scene/scene_files.hpp). Compiled once and linked by the chapters
# from 04 on, so a chapter's reader sees the interface and JSON is parsed in one place.
set(RAYSTEP_SCENE_FILE_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/common/scene/scene_file.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/common/scene/scene_input.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/common/scene/scene_writer.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/common/scene/povray.cpp)
add_library(raystep_scene_files STATIC ${RAYSTEP_SCENE_FILE_SOURCES})
target_link_libraries(raystep_scene_files PUBLIC raystep_common PRIVATE nlohmann_json::nlohmann_json)

# ---- The OBJ library: triangle meshes from Wavefront OBJ files (chapter 12 on), behind one
# header (common/scene/obj_file.hpp). obj_text.cpp checks the text, obj_mesh.cpp makes the
# faces triangles; obj_file.cpp is the one file that includes tinyobjloader's code.
# The sources are listed in a variable so that the OBJ fuzz target (tests/fuzz/) can compile
# them itself, as it does the scene files' (libFuzzer sees the coverage of what it compiles).
set(RAYSTEP_OBJ_FILE_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/common/scene/obj_text.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/common/scene/obj_mesh.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/common/scene/obj_file.cpp)
add_library(raystep_obj_files STATIC ${RAYSTEP_OBJ_FILE_SOURCES})
target_link_libraries(raystep_obj_files PUBLIC raystep_common)
target_include_directories(raystep_obj_files SYSTEM PRIVATE ${TINYOBJLOADER_INCLUDE_DIR})

# ---- Chapters: every folder chapters/NN_slug builds the executable NN_slug.
# Every preset builds in build/<preset>; the images of all of them land in one place,
# build/images/, where the README says they are.
set(RAYSTEP_IMAGE_DIR ${PROJECT_SOURCE_DIR}/build/images CACHE PATH
    "Where the images target writes every chapter's image")
set(RAYSTEP_CHAPTERS "" CACHE INTERNAL "")
function(raystep_add_chapter name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES main.cpp)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE raystep_common ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE RAYSTEP_CHAPTER="${name}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set(RAYSTEP_CHAPTERS ${RAYSTEP_CHAPTERS} ${name} CACHE INTERNAL "")
endfunction()

file(GLOB chapter_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/chapters
     ${CMAKE_CURRENT_SOURCE_DIR}/chapters/[0-9][0-9]_*)
list(SORT chapter_dirs)
foreach(dir IN LISTS chapter_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/chapters/${dir}/CMakeLists.txt)
    add_subdirectory(chapters/${dir})
  endif()
endforeach()

# ---- images: run every chapter at its default size and write build/images/NN_slug.png.
# docs-images: the same, then copy them into docs/images/ (what the docs and README show).
set(image_commands "")
set(image_outputs "")
foreach(chapter IN LISTS RAYSTEP_CHAPTERS)
  list(APPEND image_commands
       COMMAND $<TARGET_FILE:${chapter}> --out ${RAYSTEP_IMAGE_DIR}/${chapter}.png)
endforeach()
add_custom_target(images
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RAYSTEP_IMAGE_DIR}
  ${image_commands}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  COMMENT "Rendering every chapter's image into ${RAYSTEP_IMAGE_DIR}"
  VERBATIM USES_TERMINAL)
add_custom_target(docs-images
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${RAYSTEP_IMAGE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/docs/images
  COMMENT "Copying build/images into docs/images"
  VERBATIM)
add_dependencies(docs-images images)
# Chapter 11's window, photographed under Xvfb (chapters/11_live/CMakeLists.txt).
if(TARGET 11_live_window_image)
  add_dependencies(docs-images 11_live_window_image)
endif()

if(RAYSTEP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
