# The shape of common/ and chapters/ (tests/tools/layout_check.cpp).

# ---- The shape of common/ and chapters/: no tracer code reaches the program shell, no chapter
# includes a later one, every header's first comment names the chapter that introduces it, and
# docs/00's tables of headers and of what each chapter reads are current.
add_test(NAME layout.shell_apart_and_header_table
         COMMAND layout_check --check --root ${PROJECT_SOURCE_DIR} --page docs/00-introduction.md)
# The same check on a small tree that breaks each rule once (tests/programs/layout_fixture): it
# must fail, naming each break, and must not blame a program's own files (main.cpp, a lab) for
# using the shell.
foreach(rule
    "common_shell|common/scene/b.hpp includes the shell: common/scene/b.hpp -> common/scene/c.hpp -> common/shell/a.hpp"
    "chapter_shell|chapters/02_two/two.hpp includes the shell: chapters/02_two/two.hpp -> common/shell/a.hpp"
    "forward_include|chapters/01_one/one.hpp includes a later chapter: chapters/02_two/two.hpp"
    "program_form|chapters/01_one/main.cpp: not in the form of a chapter's program: it has no publish")
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 name)
  list(GET parts 1 message)
  add_test(NAME layout.check_fails_on_${name}
           COMMAND ${CMAKE_COMMAND} -D EXIT=1 "-D STDERR=${message}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/expect.cmake --
                   $<TARGET_FILE:layout_check> --check --root ${CMAKE_CURRENT_SOURCE_DIR}/programs/layout_fixture
                   --page page.md)
endforeach()
add_test(NAME layout.check_lets_programs_and_labs_use_the_shell
         COMMAND layout_check --check --root ${CMAKE_CURRENT_SOURCE_DIR}/programs/layout_fixture --page page.md)
set_tests_properties(layout.check_lets_programs_and_labs_use_the_shell PROPERTIES
                     FAIL_REGULAR_EXPRESSION "main.cpp includes|two_lab.hpp includes|app/window.hpp includes"
                     PASS_REGULAR_EXPRESSION "two.hpp includes the shell")
