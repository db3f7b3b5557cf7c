# Runs doxygen on the package's Doxyfile with the output in OUT; fails on any warning.
file(MAKE_DIRECTORY ${OUT})
file(READ ${DOC_DIR}/Doxyfile config)
file(WRITE ${OUT}/Doxyfile "${config}\nOUTPUT_DIRECTORY = ${OUT}\n")
execute_process(COMMAND ${DOXYGEN} ${OUT}/Doxyfile WORKING_DIRECTORY ${DOC_DIR}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT "${err}" STREQUAL "")
  message(FATAL_ERROR "doxygen exit ${code}, warnings:\n${err}")
endif()
message("doxygen: 0 warnings")
