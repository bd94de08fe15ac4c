cmake_minimum_required(VERSION 3.25)
project(blc VERSION 0.1.0 DESCRIPTION "band-limiting shader compiler" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(BLC_WERROR "Treat compiler warnings as errors" OFF)
option(BLC_BUILD_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra)
if(BLC_WERROR)
  add_compile_options(-Werror)
endif()

# glslang's package config uses Threads::Threads without finding it.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(SPIRV-Tools-link CONFIG REQUIRED)
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
# OpenImageIO's CMake config names /usr/include/opencv4, which Debian does not install with it;
# its pkg-config file is sound.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(glm CONFIG REQUIRED)

add_subdirectory(src)
add_subdirectory(tools/compile_runtime)
add_subdirectory(tools/blc)

if(BLC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
