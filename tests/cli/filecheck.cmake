# Compiles SHADER with --print-after-all and runs FileCheck on what it prints (the module after
# every normalization step, each headed "; ---- after STEP ----").
get_filename_component(name ${SHADER} NAME_WE)
file(MAKE_DIRECTORY ${OUT_DIR})
set(dump ${OUT_DIR}/${name}.txt)
execute_process(COMMAND ${BLC} compile ${SHADER} --print-after-all -o ${OUT_DIR}/${name}.spv
  RESULT_VARIABLE rc ERROR_FILE ${dump} OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  file(READ ${dump} text)
  message(FATAL_ERROR "blc failed (${rc}):\n${text}")
endif()
execute_process(COMMAND ${FILECHECK} ${SHADER} INPUT_FILE ${dump} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "FileCheck failed on ${dump}")
endif()
