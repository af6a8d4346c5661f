# povray_compare CASE within its bounds, and its side-by-side picture the one docs/povray.md
# shows (docs/images/povray-CASE.png, pixel for pixel). Without povray it says SKIP, as the
# tool does. -D TOOL=... -D CASE=... -D DIR=... -D DOCS_IMAGES=... -D PNG_TOOL=...
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
execute_process(COMMAND ${TOOL} ${CASE} --work ${DIR} --out ${DIR}/povray-${CASE}.png
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(out MATCHES "^SKIP: ")
  return()
endif()
if(NOT code EQUAL 0)
  message(FATAL_ERROR "povray_compare ${CASE} exited ${code}")
endif()
execute_process(COMMAND ${PNG_TOOL} diff ${DOCS_IMAGES}/povray-${CASE}.png ${DIR}/povray-${CASE}.png
                RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "docs/images/povray-${CASE}.png no longer matches what povray_compare draws: rebuild it "
                      "with 'cmake --build build/release --target docs-povray' and look at it")
endif()
