cmake_minimum_required(VERSION 3.25)
project(blc VERSION 0.1.0 DESCRIPTION "band-limiting shader compiler" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

include(GNUInstallDirs)

option(BLC_WERROR "Treat compiler warnings as errors" OFF)
option(BLC_BUILD_TESTS "Build the test suite" ON)
# With clang and -fsanitize=fuzzer-no-link in the flags: the fuzz targets link libFuzzer
# (tests/fuzz.sh). Without it they replay the recorded findings in the test suite.
option(BLC_FUZZ "Link the fuzz targets with libFuzzer" OFF)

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

# Where the image module installs (src/CMakeLists.txt).
set(BLC_IMAGE_IO_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/blc)
add_subdirectory(src)
add_subdirectory(tools/compile_runtime)
add_subdirectory(tools/blc)

# The package that a renderer's build finds: the library and its layers, the public headers, the
# command-line compiler, the runtime's source and blc_add_shader (docs/renderer.md, "CMake").
include(CMakePackageConfigHelpers)
include(cmake/blcShader.cmake)
set(BLC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/blc)
set(BLC_INSTALL_RUNTIME ${CMAKE_INSTALL_DATADIR}/blc/bandlimit_atomics.glsl)
install(TARGETS blc blc_codegen blc_rules blc_analysis blc_frontend blc_eval blc_ir blc_numeric
        EXPORT blcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS blc_cli EXPORT blcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS blc_image_io LIBRARY DESTINATION ${BLC_IMAGE_IO_INSTALL_DIR})
install(DIRECTORY include/blc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES runtime/bandlimit_atomics.glsl DESTINATION ${CMAKE_INSTALL_DATADIR}/blc)
install(EXPORT blcTargets NAMESPACE blc:: DESTINATION ${BLC_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/blcConfig.cmake.in ${PROJECT_BINARY_DIR}/blcConfig.cmake
  INSTALL_DESTINATION ${BLC_INSTALL_CMAKEDIR} PATH_VARS BLC_INSTALL_RUNTIME)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/blcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/blcConfig.cmake ${PROJECT_BINARY_DIR}/blcConfigVersion.cmake
        cmake/blcShader.cmake DESTINATION ${BLC_INSTALL_CMAKEDIR})

if(BLC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
