# Uses the installed blc package twice: the library, in a program that compiles a shader and
# writes its band-limited GLSL, and blc_add_shader, which runs blc when this project builds.
#   cmake -S examples/library -B build-example -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(blc_library_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(blc 0.1 REQUIRED CONFIG)

add_executable(compile_to_glsl compile_to_glsl.cpp)
target_link_libraries(compile_to_glsl PRIVATE blc::blc)

# The default scene's band-limited fragment shader and GLSL function, made at build time.
set(scene ${CMAKE_CURRENT_SOURCE_DIR}/../../shaders/default.glsl)
add_custom_target(shaders ALL)
blc_add_shader(shaders SOURCES ${scene} EMIT fragment OUTPUTS fragment)
blc_add_shader(shaders SOURCES ${scene} EMIT glsl RULES li20:box OUTPUTS function)
message(STATUS "blc_add_shader writes ${fragment} and ${function}")
