# Runs `blc compile SHADER -o OUT` on a file that must be refused. SHADER's sidecar file
# (NAME.expected, beside it; the shader itself may be empty or binary) states
#   EXPECT-EXIT: N
#   EXPECT: <the exact first line blc prints on stderr>
# and the test also checks that no output file is left behind.
string(REGEX REPLACE "\\.glsl$" ".expected" sidecar ${SHADER})
# file(READ), not file(STRINGS): messages contain ';', which a CMake list would split on.
file(READ ${sidecar} sidecar_text)
string(REGEX MATCH "EXPECT-EXIT: ([0-9]+)" _ "${sidecar_text}")
set(exit "${CMAKE_MATCH_1}")
string(REGEX MATCH "EXPECT: ([^\n]*)" _ "${sidecar_text}")
set(expected "${CMAKE_MATCH_1}")
if(exit STREQUAL "" OR expected STREQUAL "")
  message(FATAL_ERROR "${sidecar} has no 'EXPECT-EXIT:' or no 'EXPECT:' line")
endif()
get_filename_component(name ${SHADER} NAME_WE)
file(MAKE_DIRECTORY ${OUT_DIR})
set(out ${OUT_DIR}/${name}.spv)
file(REMOVE ${out})
execute_process(COMMAND ${BLC} compile ${SHADER} -o ${out}
  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
string(REGEX REPLACE "\n.*" "" first "${stderr}")
if(NOT rc STREQUAL exit)
  message(FATAL_ERROR "exit code ${rc}, expected ${exit}; stderr:\n${stderr}")
endif()
if(NOT "${first}" STREQUAL "${expected}")
  message(FATAL_ERROR "first diagnostic line\n  ${first}\nexpected\n  ${expected}")
endif()
if(NOT stderr MATCHES "[0-9]+ errors? generated\\.\n$")
  message(FATAL_ERROR "stderr does not end with 'N errors generated.':\n${stderr}")
endif()
if(EXISTS ${out})
  message(FATAL_ERROR "a failed compile left ${out} behind")
endif()
file(GLOB leftovers ${OUT_DIR}/${name}.spv*)
if(leftovers)
  message(FATAL_ERROR "a failed compile left ${leftovers} behind")
endif()
