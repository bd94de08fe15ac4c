add_executable(blc_cli
  main.cpp
  command_line.cpp
  reporter.cpp
  compile_command.cpp
  evaluate_commands.cpp
  compare_command.cpp
  bench_command.cpp
  tune_command.cpp
  kernel_figure_command.cpp)
set_target_properties(blc_cli PROPERTIES OUTPUT_NAME blc RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                                         EXPORT_NAME cli)
add_executable(blc::cli ALIAS blc_cli)  # the name blc_add_shader runs, here as in the package
target_link_libraries(blc_cli PRIVATE blc::blc CLI11::CLI11)
