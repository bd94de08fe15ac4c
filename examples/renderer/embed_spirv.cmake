# Turns a SPIR-V binary into a C++ source file defining its words, so that the executable
# carries its vertex shader and does not depend on a path at run time.
#
#   cmake -DINPUT=shader.spv -DOUTPUT=shader_spv.cpp -DSYMBOL=name -DHEADER=embedded.hpp
#         -P embed_spirv.cmake

foreach(var INPUT OUTPUT SYMBOL HEADER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "embed_spirv.cmake: ${var} is not set")
  endif()
endforeach()

file(SIZE "${INPUT}" size)
math(EXPR remainder "${size} % 4")
if(size EQUAL 0 OR NOT remainder EQUAL 0)
  message(FATAL_ERROR "embed_spirv.cmake: ${INPUT} is not a SPIR-V binary (${size} bytes)")
endif()

get_filename_component(input_name "${INPUT}" NAME)
file(READ "${INPUT}" hex HEX)
# SPIR-V words are little-endian on disk (glslangValidator writes host order; x86 and ARM
# are little-endian): bytes b0 b1 b2 b3 form the word 0xb3b2b1b0.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
# Eight words a line (CMake's regular expressions have no {n}).
string(REPEAT "0x........u," 8 eight_words)
string(REGEX REPLACE "(${eight_words})" "\\1\n    " words "${words}")

file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${input_name} by embed_spirv.cmake; do not edit.\n"
  "#include \"${HEADER}\"\n\n"
  "namespace blc_example {\n\n"
  "namespace {\n"
  "const std::uint32_t ${SYMBOL}_words[] = {\n    ${words}\n};\n"
  "}  // namespace\n\n"
  "const std::span<const std::uint32_t> ${SYMBOL}{${SYMBOL}_words};\n\n"
  "}  // namespace blc_example\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
