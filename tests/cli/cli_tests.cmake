# blc_cli_test(NAME EXIT CODE ARGS a b ... [STDOUT re] [STDERR re] [LINES n] [EXISTS file])
set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_out})
function(blc_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDOUT;STDERR;LINES;EXISTS;EXISTS_MATCH" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${T_ARGS}")
  set(defs -DBLC=$<TARGET_FILE:blc_cli> -DARGS=${args} -DEXIT=${T_EXIT})
  foreach(key STDOUT STDERR LINES EXISTS EXISTS_MATCH)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

set(demo shaders/default.glsl)
set(inc tests/corpus/include)
blc_cli_test(help EXIT 0 ARGS --help STDOUT "Exit codes:.*3  unsupported construct")
blc_cli_test(no_arguments EXIT 0 ARGS STDOUT "Usage:")
blc_cli_test(version EXIT 0 ARGS --version STDOUT "^blc [0-9]+\\.[0-9]+\\.[0-9]+\n$")
blc_cli_test(unknown_option EXIT 1 ARGS compile ${demo} --entyr=shade LINES 1
  STDERR "^blc: error: unknown option '--entyr=shade'; did you mean '--entry'\\? \\(see 'blc --help'\\)\n$")
blc_cli_test(unknown_command EXIT 1 ARGS compiel ${demo} LINES 1 STDERR "^blc: error: unknown command 'compiel'")
blc_cli_test(missing_input EXIT 1 ARGS compile LINES 1 STDERR "missing input files; usage: blc compile SHADER.glsl")
blc_cli_test(missing_value EXIT 1 ARGS compile ${demo} -o LINES 1 STDERR "option '-o' needs a value")
blc_cli_test(bad_max_unrolled EXIT 1 ARGS compile ${demo} --max-unrolled=many LINES 1 STDERR "option .--max-unrolled. needs a number from 1 to [0-9]+, not .many.")
blc_cli_test(missing_file EXIT 1 ARGS compile no/such/file.glsl
  STDERR "^blc: error: cannot read 'no/such/file.glsl': No such file or directory\n1 error generated\\.\n$")
blc_cli_test(stats EXIT 0 ARGS compile ${demo} STDOUT "entry: shade \\(1 parameter, 3 result components\\)\nnormalized: 1 block,")
blc_cli_test(write_binary EXIT 0 ARGS compile ${demo} -o ${cli_out}/demo.spv EXISTS ${cli_out}/demo.spv)
blc_cli_test(write_assembly EXIT 0 ARGS compile ${demo} -S -o ${cli_out}/demo.spvasm
  EXISTS ${cli_out}/demo.spvasm EXISTS_MATCH "OpEntryPoint GLCompute %main \"main\"")
blc_cli_test(assembly_to_stdout EXIT 0 ARGS compile ${demo} -S -o - STDOUT "OpFunctionEnd\n$")
blc_cli_test(entry_option EXIT 0 ARGS compile tests/corpus/include/other_entry.glsl --entry pattern
  STDOUT "entry: pattern")
blc_cli_test(define_option EXIT 0 ARGS compile tests/corpus/include/needs_define.glsl -DBLC_TEST_SCALE=2.0
  STDOUT "normalized: 1 block")
blc_cli_test(define_missing EXIT 2 ARGS compile tests/corpus/include/needs_define.glsl
  STDERR "^tests/corpus/include/needs_define.glsl:5: error: 'BLC_TEST_SCALE' : undeclared identifier")
blc_cli_test(include_dir EXIT 0 ARGS compile tests/corpus/include/uses_include.glsl -I ${inc}/lib
  STDOUT "normalized: 1 block")
blc_cli_test(include_error_location EXIT 2 ARGS compile tests/corpus/include/uses_broken_include.glsl -I${inc}/lib
  STDERR "^tests/corpus/include/lib/broken.glsl:4: error: ")
blc_cli_test(print_after_all EXIT 0 ARGS compile ${demo} --print-after-all -o ${cli_out}/p.spv
  STDERR "; ---- after glslang ----.*; ---- after merge-return ----.*; ---- after flatten-branches ----")
