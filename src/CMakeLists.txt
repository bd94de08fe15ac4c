# The runtime atomics are compiled into the library, so the installed compiler needs no data files.
set(BLC_RUNTIME_FILE ${PROJECT_SOURCE_DIR}/runtime/bandlimit_atomics.glsl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BLC_RUNTIME_FILE})
file(READ ${BLC_RUNTIME_FILE} BLC_RUNTIME_SOURCE)
configure_file(frontend/runtime_source.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/runtime_source.cpp @ONLY)

add_library(blc STATIC
  api/compiler.cpp
  api/diagnostic.cpp
  api/evaluate.cpp
  api/variant_file.cpp
  ir/module.cpp
  ir/reader.cpp
  ir/writer.cpp
  ir/builder.cpp
  ir/def_use.cpp
  ir/text.cpp
  frontend/source_file.cpp
  frontend/composer.cpp
  frontend/front_end.cpp
  frontend/glsl_compiler.cpp
  frontend/entry_point.cpp
  frontend/exact_arithmetic.cpp
  frontend/normalize/pipeline.cpp
  frontend/normalize/optimizer_step.cpp
  frontend/normalize/mark_loops_for_unroll.cpp
  frontend/normalize/cfg.cpp
  frontend/normalize/check_unsupported.cpp
  frontend/normalize/check_loops.cpp
  frontend/normalize/flatten_branches.cpp
  analysis/dependence.cpp
  analysis/ranges.cpp
  rules/rule_table.cpp
  rules/rule_helpers.cpp
  rules/linear_part.cpp
  rules/blc_rules.cpp
  rules/first_order_rules.cpp
  rules/yb18_rules.cpp
  rules/dorn_rules.cpp
  rules/li20_rules.cpp
  rules/taylor_rule.cpp
  rules/monte_carlo_rules.cpp
  codegen/emitter.cpp
  codegen/runtime_library.cpp
  codegen/bandlimit.cpp
  codegen/kernel_layout.cpp
  codegen/export_function.cpp
  eval/vulkan_device.cpp
  eval/compute_dispatch.cpp
  eval/gaussian_samples.cpp
  eval/result_cache.cpp
  bench/tradeoff.cpp
  bench/report.cpp
  bench/svg_plot.cpp
  bench/kernel_figure.cpp
  tune/kernel_cost.cpp
  tune/tune.cpp
  image/image_file.cpp
  image/image_difference.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/runtime_source.cpp
)
add_library(blc::blc ALIAS blc)
target_include_directories(blc
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(blc PRIVATE BLC_VERSION="${PROJECT_VERSION}")
target_link_libraries(blc PRIVATE
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static Vulkan::Vulkan PkgConfig::OpenImageIO
  nlohmann_json::nlohmann_json)

# GLSL.std.450 instruction names, from SPIRV-Headers' grammar (for statistics and reports).
find_file(BLC_GLSL_STD_450_GRAMMAR extinst.glsl.std.450.grammar.json PATHS /usr/include/spirv/unified1 REQUIRED)
file(READ ${BLC_GLSL_STD_450_GRAMMAR} grammar_json)
string(JSON count LENGTH "${grammar_json}" instructions)
math(EXPR last "${count} - 1")
set(BLC_GLSL_STD_450_NAMES "")
foreach(i RANGE ${last})
  string(JSON opname GET "${grammar_json}" instructions ${i} opname)
  string(JSON opcode GET "${grammar_json}" instructions ${i} opcode)
  string(APPEND BLC_GLSL_STD_450_NAMES "        case ${opcode}: return \"${opname}\";\n")
endforeach()
configure_file(ir/glsl_std_450_names.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/glsl_std_450_names.cpp @ONLY)
target_sources(blc PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/glsl_std_450_names.cpp)
