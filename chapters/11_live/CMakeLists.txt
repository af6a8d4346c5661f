# Chapter 11 needs SDL2 for its window (Debian: libsdl2-dev, which ships SDL2's CMake config);
# without it the tutorial builds and tests everything else and says what it skipped.
find_package(SDL2 CONFIG QUIET)
if(NOT SDL2_FOUND)
  message(STATUS "raystep: 11_live and its tests skipped: SDL2 not found; install the Debian "
                 "package 'libsdl2-dev' (sudo apt-get install libsdl2-dev)")
  return()
endif()
raystep_add_chapter(11_live SOURCES main.cpp app/lost_display.cpp LIBRARIES raystep_scene_files raystep_fast_flags SDL2::SDL2)
# Xlib (Debian: libx11-dev, which libsdl2-dev brings) for one handler: a lost display is one
# line and exit code 1 rather than Xlib's own two lines.
find_package(X11 QUIET)
if(X11_FOUND)
  target_link_libraries(11_live PRIVATE X11::X11)
  target_compile_definitions(11_live PRIVATE RAYSTEP_HAVE_X11)
endif()

# docs-images also photographs the window: a screenshot (P) taken under Xvfb after the
# events of window.events, into build/images/11_window.png.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  set(shots ${CMAKE_BINARY_DIR}/live-window-shot)
  add_custom_target(11_live_window_image
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${shots}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${shots} ${RAYSTEP_IMAGE_DIR}
    COMMAND ${XVFB_RUN} -a $<TARGET_FILE:11_live> --window --events ${CMAKE_CURRENT_SOURCE_DIR}/window.events
            --passes 1 --shots ${shots} --quiet
    COMMAND ${CMAKE_COMMAND} -E copy ${shots}/11_live-shot-001.png ${RAYSTEP_IMAGE_DIR}/11_window.png
    DEPENDS 11_live
    COMMENT "Photographing 11_live's window under Xvfb"
    VERBATIM)
else()
  message(STATUS "raystep: 11_live's window image not redrawn by docs-images: xvfb-run not found "
                 "(sudo apt-get install xvfb xauth)")
endif()
