find_package(Catch2 2 CONFIG REQUIRED)
include(Catch)

find_program(FILECHECK FileCheck PATHS /usr/lib/llvm-14/bin REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(CLANG_FORMAT clang-format)
find_program(CLANG_TIDY clang-tidy)

# Unit tests: the IR, the front end's pieces, normalization through the library API.
add_executable(blc_unit_tests
  unit/main.cpp
  unit/ir_test.cpp
  unit/corpus_test.cpp
  unit/tradeoff_test.cpp
  unit/bench_report_test.cpp
  unit/cache_key_test.cpp
  unit/rule_table_test.cpp
  unit/runtime_names_test.cpp
  unit/inline_calls_test.cpp
  unit/dead_code_test.cpp
  unit/shared_residuals_test.cpp
  unit/source_index_test.cpp
  unit/gauss_hermite_test.cpp
  unit/glslang_module.cpp)
target_link_libraries(blc_unit_tests PRIVATE blc::blc Catch2::Catch2 SPIRV-Tools-static)
target_include_directories(blc_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(blc_unit_tests PRIVATE BLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(blc_unit_tests)

# Numeric tests on lavapipe, with the Vulkan validation layer on: any message fails the test.
add_executable(blc_numeric_tests
  unit/main.cpp
  unit/glslang_module.cpp
  numeric/lavapipe.cpp
  numeric/quadrature.cpp
  numeric/normalization_test.cpp
  numeric/ground_truth_test.cpp
  numeric/scene_reference_test.cpp
  numeric/bandlimit_test.cpp
  numeric/export_test.cpp
  numeric/glsl_export_test.cpp
  numeric/ranges_test.cpp
  numeric/clamped_domain_test.cpp
  numeric/correlation_test.cpp
  numeric/integer_test.cpp
  numeric/select_test.cpp
  numeric/tune_test.cpp
  numeric/first_order_test.cpp
  numeric/directional_quadrature_test.cpp
  numeric/timing_test.cpp)
target_link_libraries(blc_numeric_tests PRIVATE blc::blc Catch2::Catch2 glm::glm SPIRV-Tools-link SPIRV-Tools-opt SPIRV-Tools-static)
target_include_directories(blc_numeric_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_compile_definitions(blc_numeric_tests PRIVATE BLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(blc_numeric_tests TEST_SPEC "~[large]~[unoptimized]"
                     PROPERTIES ENVIRONMENT "BLC_VALIDATION=1")
# The corpus's two largest variants take LLVM's optimizer in lavapipe minutes (four for one of
# them); their zero-variance tests compare the original with the variant compiled alike, so they
# run without it (GALLIVM_PERF=nopt: 40 s instead of 245), as does the styles corpus's (a third of
# the time), and so do the zero-variance sweeps of the corpus under each set ([unoptimized]:
# blc's 25 s instead of 57 with an empty shader cache). Their arithmetic is exact (NoContraction
# on both sides), which the optimizer does not change.
catch_discover_tests(blc_numeric_tests TEST_SPEC "[large]"
                     PROPERTIES ENVIRONMENT "BLC_VALIDATION=1"
                                ENVIRONMENT_MODIFICATION "GALLIVM_PERF=set:nopt" COST 50)
catch_discover_tests(blc_numeric_tests TEST_SPEC "[unoptimized]"
                     PROPERTIES ENVIRONMENT "BLC_VALIDATION=1"
                                ENVIRONMENT_MODIFICATION "GALLIVM_PERF=set:nopt")

# Fuzz targets (tests/fuzz.sh runs them under libFuzzer). Here each replays the inputs that a
# fuzzing run found, kept in tests/fuzz/findings/TARGET/, as a regression test.
foreach(target compile_glsl read_spirv)
  if(BLC_FUZZ)
    add_executable(fuzz_${target} fuzz/${target}_fuzzer.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz/${target}_fuzzer.cpp fuzz/replay_main.cpp)
    add_test(NAME fuzz.findings.${target}
      COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/findings/${target})
  endif()
  target_link_libraries(fuzz_${target} PRIVATE blc::blc)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
endforeach()

# Rejected corpus: each file states the exit code and the exact first diagnostic line.
file(GLOB rejected CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/rejected/*.glsl)
foreach(file ${rejected})
  get_filename_component(name ${file} NAME_WE)
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${file})
  add_test(NAME rejected.${name}
    COMMAND ${CMAKE_COMMAND} -DBLC=$<TARGET_FILE:blc_cli> -DSHADER=${relative}
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/rejected -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_rejected.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# Textual IR tests: --print-after-all output checked by FileCheck against the file's CHECK lines.
file(GLOB filechecks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/filecheck/*.glsl)
foreach(file ${filechecks})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME filecheck.${name}
    COMMAND ${CMAKE_COMMAND} -DBLC=$<TARGET_FILE:blc_cli> -DFILECHECK=${FILECHECK} -DSHADER=${file}
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/filecheck -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/filecheck.cmake)
endforeach()
add_test(NAME filecheck.lint
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/filecheck -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/lint_checks.cmake)

# Command-line behaviour.
include(cli/cli_tests.cmake)

# Formatting and lint of the project's own sources.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp
  ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/tools/*.cpp
  ${PROJECT_SOURCE_DIR}/tools/*.hpp ${PROJECT_SOURCE_DIR}/tests/unit/*.cpp
  ${PROJECT_SOURCE_DIR}/tests/unit/*.hpp)
if(CLANG_FORMAT)
  add_test(NAME lint.clang-format COMMAND ${CLANG_FORMAT} --dry-run -Werror ${sources})
endif()
if(CLANG_TIDY)
  file(GLOB_RECURSE tidy_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/tools/*.cpp)
  add_test(NAME lint.clang-tidy COMMAND ${CLANG_TIDY} -p ${PROJECT_BINARY_DIR} --quiet ${tidy_sources})
  # The longest test: started first where ctest has no timings of its own yet (a clean clone).
  set_tests_properties(lint.clang-tidy PROPERTIES COST 200)
endif()

# The GLSL that `blc compile --emit glsl` and `--emit fragment` write (tests/cli/cli_tests.cmake)
# compiles as a fragment shader: the function included in one written by hand, and blc's own.
add_test(NAME glsl.include_function
  COMMAND ${GLSLANG_VALIDATOR} -V -I${CMAKE_CURRENT_BINARY_DIR}/cli
          ${CMAKE_CURRENT_SOURCE_DIR}/glsl/include_function.frag -o ${CMAKE_CURRENT_BINARY_DIR}/cli/include_function.spv)
set_tests_properties(glsl.include_function PROPERTIES FIXTURES_REQUIRED glsl_function)
add_test(NAME glsl.fragment_shader
  COMMAND ${GLSLANG_VALIDATOR} -V ${CMAKE_CURRENT_BINARY_DIR}/cli/default_bl.frag
          -o ${CMAKE_CURRENT_BINARY_DIR}/cli/default_bl.frag.spv)
set_tests_properties(glsl.fragment_shader PROPERTIES FIXTURES_REQUIRED fragment_shader)

# The installed package, as a renderer's build uses it (docs/renderer.md, "CMake").
add_test(NAME package.install_and_use
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/install_and_use.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# It builds two projects (20 s): started early, beside the long tests.
set_tests_properties(package.install_and_use PROPERTIES ENVIRONMENT "BLC_VALIDATION=1" COST 60)
