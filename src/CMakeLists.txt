# One static library per layer, linked one way: ir <- frontend, analysis <- rules <- codegen <-
# blc (the API, with eval, bench, tune and images beside it); numeric at the bottom with ir.
# Each layer compiles against a view of src/ that holds only its own folder and the folders of
# the layers below it (symbolic links), so an #include across a back-edge does not build.
# docs/architecture.md, "Layers".
function(blc_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 layer "" "" "FOLDERS;SOURCES;BELOW;LINKS")
  set(view ${CMAKE_CURRENT_BINARY_DIR}/layers/${name})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view})
  foreach(folder ${layer_FOLDERS})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${view}/${folder} SYMBOLIC)
  endforeach()
  add_library(${name} STATIC ${layer_SOURCES})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${view})
  target_link_libraries(${name} PUBLIC ${layer_BELOW} PRIVATE ${layer_LINKS})
endfunction()

blc_layer(blc_numeric FOLDERS numeric SOURCES numeric/gaussian_samples.cpp numeric/gauss_hermite.cpp)

blc_layer(blc_ir FOLDERS ir
  SOURCES ir/module.cpp ir/reader.cpp ir/writer.cpp ir/builder.cpp ir/def_use.cpp ir/text.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/glsl_std_450_names.cpp
  LINKS SPIRV-Tools-static)

blc_layer(blc_frontend FOLDERS frontend ir
  SOURCES
    frontend/source_file.cpp
    frontend/source_index.cpp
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
    frontend/normalize/check_inlined_size.cpp
    frontend/normalize/loops.cpp
    frontend/normalize/check_loops.cpp
    frontend/normalize/unroll_loops_with_exits.cpp
    frontend/normalize/flatten_branches.cpp
  BELOW blc_ir
  LINKS glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt
    SPIRV-Tools-static)

blc_layer(blc_analysis FOLDERS analysis ir
  SOURCES analysis/dependence.cpp analysis/ranges.cpp analysis/integer_cells.cpp
          analysis/periodic_angles.cpp analysis/shared_residuals.cpp
  BELOW blc_ir)

# The runtime atomics, compiled to SPIR-V when blc is built (tools/compile_runtime).
set(BLC_RUNTIME_FILE ${PROJECT_SOURCE_DIR}/runtime/bandlimit_atomics.glsl)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/runtime_spirv.cpp
  COMMAND blc_compile_runtime ${BLC_RUNTIME_FILE} ${CMAKE_CURRENT_BINARY_DIR}/runtime_spirv.cpp
  DEPENDS blc_compile_runtime ${BLC_RUNTIME_FILE}
  COMMENT "Compiling the runtime atomics to SPIR-V")

blc_layer(blc_rules FOLDERS rules analysis ir numeric
  SOURCES
    rules/emitter.cpp
    rules/runtime_library.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/runtime_spirv.cpp
    rules/rule_set_names.cpp
    rules/rule_table.cpp
    rules/core_instructions.cpp
    rules/glsl_functions.cpp
    rules/rule_helpers.cpp
    rules/linear_part.cpp
    rules/integer_rules.cpp
    rules/cell_enumeration.cpp
    rules/blc_rules.cpp
    rules/first_order_rules.cpp
    rules/yb18_rules.cpp
    rules/dorn_rules.cpp
    rules/li20_rules.cpp
    rules/taylor_rule.cpp
    rules/monte_carlo_rules.cpp
    rules/directional_quadrature_rules.cpp
  BELOW blc_analysis blc_numeric)

blc_layer(blc_codegen FOLDERS codegen rules analysis frontend ir numeric
  SOURCES codegen/bandlimit.cpp codegen/dead_code.cpp codegen/inline_calls.cpp codegen/kernel_layout.cpp
          codegen/sink_selects.cpp codegen/export_function.cpp
    codegen/glsl_function.cpp codegen/spirv_cross_glsl.cpp
  BELOW blc_rules blc_frontend
  LINKS spirv-cross-glsl spirv-cross-core)

blc_layer(blc_eval FOLDERS eval
  SOURCES eval/vulkan_device.cpp eval/compute_dispatch.cpp eval/result_cache.cpp
  LINKS Vulkan::Vulkan)

blc_layer(blc FOLDERS api bench tune image eval codegen rules analysis frontend ir numeric
  SOURCES
    api/compiler.cpp
    api/diagnostic.cpp
    api/evaluate.cpp
    api/output_file.cpp
    api/variant_file.cpp
    bench/bench_run.cpp
    bench/tradeoff.cpp
    bench/report.cpp
    bench/svg_plot.cpp
    bench/kernel_figure.cpp
    tune/kernel_cost.cpp
    tune/tune.cpp
    image/image_file.cpp
    image/image_difference.cpp
  BELOW blc_codegen blc_eval
  LINKS nlohmann_json::nlohmann_json Vulkan::Vulkan ${CMAKE_DL_LIBS})
target_compile_definitions(blc PRIVATE BLC_VERSION="${PROJECT_VERSION}")

# Image files through OpenImageIO, a module that the library loads on the first image it reads or
# writes (image/image_file.cpp): linked, OpenImageIO's libraries took 0.35 s of every start-up.
add_library(blc_image_io MODULE image/image_io_module.cpp)
target_include_directories(blc_image_io PRIVATE ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(blc_image_io PRIVATE PkgConfig::OpenImageIO)
add_dependencies(blc blc_image_io)
target_compile_definitions(blc PRIVATE
  BLC_IMAGE_IO_NAME="$<TARGET_FILE_NAME:blc_image_io>"
  BLC_IMAGE_IO_BUILD_PATH="$<TARGET_FILE:blc_image_io>"
  BLC_IMAGE_IO_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
  BLC_IMAGE_IO_INSTALL_PATH="${CMAKE_INSTALL_PREFIX}/${BLC_IMAGE_IO_INSTALL_DIR}/$<TARGET_FILE_NAME:blc_image_io>")
add_library(blc::blc ALIAS blc)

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
