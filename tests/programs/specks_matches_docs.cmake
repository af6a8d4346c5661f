# Chapter 08's picture of where adaptive sampling fails, docs/images/08_specks-crops.png, is
# what the program draws now. -D PROGRAM=... -D DIR=... -D DOCS_IMAGES=... -D PNG_TOOL=...
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
execute_process(COMMAND ${PROGRAM} --scene specks --size 320x240 --table short --out ${DIR}/08_specks.png --quiet
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "08_antialiasing --scene specks exited ${code}: ${err}")
endif()
execute_process(COMMAND ${PNG_TOOL} diff ${DOCS_IMAGES}/08_specks-crops.png ${DIR}/08_specks-crops.png
                RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "docs/images/08_specks-crops.png no longer matches what 08_antialiasing "
                      "--scene specks --size 320x240 draws: copy the new one there and look at it")
endif()
