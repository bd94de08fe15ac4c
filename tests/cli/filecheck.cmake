# Compiles SHADER with --print-after-all and runs FileCheck on what it prints (the module after
# every step, each headed "; ---- after STEP ----"). The normalized original unless the shader
# has a line "// MODE: bandlimited".
get_filename_component(name ${SHADER} NAME_WE)
file(MAKE_DIRECTORY ${OUT_DIR})
set(dump ${OUT_DIR}/${name}.txt)
file(STRINGS ${SHADER} mode_line REGEX "^// MODE: ")
set(mode original)
if(mode_line)
  string(REGEX REPLACE "^// MODE: " "" mode "${mode_line}")
endif()
execute_process(COMMAND ${BLC} compile ${SHADER} --mode ${mode} --print-after-all -o ${OUT_DIR}/${name}.spv
  RESULT_VARIABLE rc ERROR_FILE ${dump} OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  file(READ ${dump} text)
  message(FATAL_ERROR "blc failed (${rc}):\n${text}")
endif()
execute_process(COMMAND ${FILECHECK} ${SHADER} INPUT_FILE ${dump} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "FileCheck failed on ${dump}")
endif()
