# Chapter 11's window: without a display one line and exit 1, and, under Xvfb, the real window
# driven by pushed events (screenshots, signals, a display that goes away). At the end, chapter
# 12's --window, which is chapter 11's window drawing triangles in packets.

if(TARGET 11_live)
  set(ch11 $<TARGET_FILE:11_live>)
  # No display: one line and exit 1, not a window drawn nowhere.
  add_test(NAME 11_live.window_without_display
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=SDL_VIDEODRIVER
                   ${CMAKE_COMMAND} -D EXIT=1 -D STDERR_LINES=1
                   "-D STDERR=^11_live: error: cannot open a window: no display" -D WORKDIR=${scratch}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch11} --window --size 64x48)
  set_tests_properties(11_live.window_without_display PROPERTIES TIMEOUT 30)
  # The same when a variable is there but empty: an empty DISPLAY names no display, and an
  # empty SDL_VIDEODRIVER names no driver (SDL then falls back to one that draws nowhere).
  foreach(empty DISPLAY SDL_VIDEODRIVER)
    add_test(NAME 11_live.window_without_display.empty_${empty}
             COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=SDL_VIDEODRIVER ${empty}=
                     ${CMAKE_COMMAND} -D EXIT=1 -D STDERR_LINES=1
                     "-D STDERR=^11_live: error: cannot open a window: no display" -D WORKDIR=${scratch}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch11} --window --size 64x48)
    set_tests_properties(11_live.window_without_display.empty_${empty} PROPERTIES TIMEOUT 30)
  endforeach()
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    foreach(kind screenshot screenshot_write_fails)
      set(unwritable OFF)
      if(kind STREQUAL "screenshot_write_fails")
        set(unwritable ON)
      endif()
      add_test(NAME 11_live.window.${kind}
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch11} -D XVFB_RUN=${XVFB_RUN}
                       -D PNG_TOOL=$<TARGET_FILE:png_tool> -D DIR=${scratch}/11_live.window.${kind}
                       -D UNWRITABLE=${unwritable} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_window.cmake)
      set_tests_properties(11_live.window.${kind} PROPERTIES LABELS window)
    endforeach()
    # --scene-file and F5: a file replaced while the window runs, then read again (the new
    # scene drawn), and a file made broken (its error on stderr, the old scene kept, exit 0).
    foreach(mode swap broken)
      add_test(NAME 11_live.window.reload_${mode}
               COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch11} -D XVFB_RUN=${XVFB_RUN}
                       -D PNG_TOOL=$<TARGET_FILE:png_tool> -D SOURCE=${PROJECT_SOURCE_DIR}
                       -D DIR=${scratch}/11_live.reload_${mode} -D MODE=${mode}
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_reload.cmake)
      set_tests_properties(11_live.window.reload_${mode} PROPERTIES LABELS window TIMEOUT 180)
    endforeach()
    add_test(NAME 11_live.window.signals_end_it
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_signal.sh ${ch11} ${XVFB_RUN}
                     ${scratch}/11_live.signals)
    add_test(NAME 11_live.window.shots_never_replaced
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch11} -D XVFB_RUN=${XVFB_RUN}
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> -D DIR=${scratch}/11_live.shots
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_shots.cmake)
    add_test(NAME 11_live.window.display_lost
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/programs/live_lost_display.sh ${ch11} ${scratch}/11_live.lost)
    set_tests_properties(11_live.window.signals_end_it 11_live.window.shots_never_replaced
                         11_live.window.display_lost PROPERTIES LABELS window TIMEOUT 180)
    # Under the sanitizers, no leak check for the window runs alone: SDL's D-Bus and X11
    # libraries keep a few small allocations to the end of the process (LeakSanitizer reports
    # about a kilobyte from libdbus, with stacks it cannot unwind); the headless runs and the
    # unit tests of chapter 11 keep the leak check, and every other sanitizer stays on.
    if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
      set_tests_properties(11_live.window.screenshot 11_live.window.screenshot_write_fails
                           11_live.window.reload_swap 11_live.window.reload_broken 11_live.window.signals_end_it 11_live.window.shots_never_replaced
                           11_live.window.display_lost PROPERTIES ENVIRONMENT
                           "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1")
    endif()
  else()
    message(STATUS "raystep: 11_live's window tests skipped: xvfb-run not found; install the Debian "
                   "packages 'xvfb' and 'xauth' (sudo apt-get install xvfb xauth)")
  endif()
endif()

# Chapter 12's --window (built where SDL2 is): no display, one line and exit 1; under Xvfb, its
# first screenshot is the chapter's own picture, byte for byte.
if(TARGET 12_triangles AND TARGET 11_live)
  set(ch12 $<TARGET_FILE:12_triangles>)
  add_test(NAME 12_triangles.window_without_display
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=SDL_VIDEODRIVER
                   ${CMAKE_COMMAND} -D EXIT=1 -D STDERR_LINES=1
                   "-D STDERR=^12_triangles: error: cannot open a window: no display" -D WORKDIR=${scratch}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake -- ${ch12} --window --size 64x48)
  set_tests_properties(12_triangles.window_without_display PROPERTIES TIMEOUT 30)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME 12_triangles.window.screenshot_is_the_picture
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=${ch12} -D XVFB_RUN=${XVFB_RUN}
                     -D PNG_TOOL=$<TARGET_FILE:png_tool> -D DIR=${scratch}/12_triangles.window
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/triangles_window.cmake)
    set_tests_properties(12_triangles.window.screenshot_is_the_picture PROPERTIES LABELS window TIMEOUT 180)
    if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")  # as for chapter 11's window runs, above
      set_tests_properties(12_triangles.window.screenshot_is_the_picture PROPERTIES ENVIRONMENT
                           "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1")
    endif()
  endif()
endif()

# Under Xvfb, SDL's window draws through Mesa, which keeps a shader cache in $XDG_CACHE_HOME
# (~/.cache when unset): the window tests keep theirs in the build folder.
get_property(live_tests DIRECTORY PROPERTY TESTS)
foreach(test IN LISTS live_tests)
  if(test MATCHES "\\.window\\.")
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT "XDG_CACHE_HOME=${scratch}/xdg-cache")
  endif()
endforeach()
