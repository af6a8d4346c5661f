# ---- POV-Ray as an outside check (docs/povray.md): each case's picture against POV-Ray's
# picture of the scene the chapter exports with --export-pov, region by region, within the
# bounds of tests/tools/povray_cases.hpp. Without povray each says SKIP.
# The three the page shows also draw its side-by-side pictures again, which must be the page's.
foreach(case ground-flat ground-phong ground-checkered glass-clear glass-solid)
  add_test(NAME povray.${case} COMMAND povray_compare ${case} --work ${scratch}/povray.${case})
  set_tests_properties(povray.${case} PROPERTIES LABELS povray SKIP_REGULAR_EXPRESSION "SKIP: ")
endforeach()
foreach(case ground gallery glass)
  add_test(NAME povray.${case}
           COMMAND ${CMAKE_COMMAND} -D TOOL=$<TARGET_FILE:povray_compare> -D CASE=${case} -D DIR=${scratch}/povray.${case}
                   -D DOCS_IMAGES=${PROJECT_SOURCE_DIR}/docs/images -D PNG_TOOL=$<TARGET_FILE:png_tool>
                   -P ${PROJECT_SOURCE_DIR}/tests/programs/povray_matches_docs.cmake)
  set_tests_properties(povray.${case} PROPERTIES LABELS "povray;images" SKIP_REGULAR_EXPRESSION "SKIP: ")
endforeach()
# Without povray on PATH the comparison says SKIP and why, and draws nothing.
add_test(NAME povray.skip_without_povray COMMAND povray_compare ground --work ${scratch}/povray.skip)
set_tests_properties(povray.skip_without_povray PROPERTIES ENVIRONMENT "PATH=${scratch}/povray.no-such-folder"
                     PASS_REGULAR_EXPRESSION "^SKIP: povray not found")
# The side-by-side pictures docs/povray.md shows.
add_custom_target(docs-povray
  COMMAND povray_compare ground --out ${PROJECT_SOURCE_DIR}/docs/images/povray-ground.png
  COMMAND povray_compare gallery --out ${PROJECT_SOURCE_DIR}/docs/images/povray-gallery.png
  COMMAND povray_compare glass --out ${PROJECT_SOURCE_DIR}/docs/images/povray-glass.png
  DEPENDS povray_compare ${RAYSTEP_CHAPTERS}
  COMMENT "Drawing docs/images/povray-*.png: our pictures beside POV-Ray's"
  VERBATIM USES_TERMINAL)
