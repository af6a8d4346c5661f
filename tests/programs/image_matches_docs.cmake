# The images committed under docs/images are what the program renders now: renders chapter
# NAME at its default size into DIR and compares every docs/images/NAME*.png with its twin.
# -D PROGRAM=... -D NAME=... -D DIR=... -D DOCS_IMAGES=... -D PNG_TOOL=...
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
file(GLOB committed ${DOCS_IMAGES}/${NAME}.png ${DOCS_IMAGES}/${NAME}-*.png)
if(NOT committed)
  message(FATAL_ERROR "no docs/images/${NAME}.png: run 'cmake --build --preset release --target docs-images'")
endif()
execute_process(COMMAND ${PROGRAM} --out ${DIR}/${NAME}.png --quiet WORKING_DIRECTORY ${DIR}
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${NAME} exited ${code}: ${err}")
endif()
foreach(image IN LISTS committed)
  get_filename_component(file ${image} NAME)
  execute_process(COMMAND ${PNG_TOOL} diff ${image} ${DIR}/${file} RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "docs/images/${file} no longer matches what ${NAME} draws: "
                        "rebuild it with 'cmake --build --preset release --target docs-images' and look at it")
  endif()
endforeach()
