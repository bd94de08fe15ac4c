# Run when blc is built: the runtime atomics to SPIR-V for the rules layer (src/CMakeLists.txt).
add_executable(blc_compile_runtime compile_runtime.cpp prepare_runtime.cpp)
target_link_libraries(blc_compile_runtime PRIVATE blc_frontend SPIRV-Tools-opt)
target_include_directories(blc_compile_runtime PRIVATE ${PROJECT_BINARY_DIR}/src/layers/blc_frontend)
