cmake_minimum_required(VERSION 3.25)
# A project() call of its own lets this folder build alone (cmake -S examples/renderer) as well
# as through add_subdirectory() from a parent; everything below is directory- or target-scoped.
project(blc_example_renderer CXX)

find_package(Vulkan REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)
# OpenImageIO's CMake config is broken on Debian (it names /usr/include/opencv4); its
# pkg-config file is sound.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_program(BLC_GLSLANG_VALIDATOR NAMES glslangValidator REQUIRED)

set(vert_source "${CMAKE_CURRENT_SOURCE_DIR}/fullscreen.vert")
set(vert_spirv "${CMAKE_CURRENT_BINARY_DIR}/fullscreen.vert.spv")
set(vert_embedded "${CMAKE_CURRENT_BINARY_DIR}/fullscreen_vert_spirv.cpp")
set(embed_script "${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake")

add_custom_command(
  OUTPUT "${vert_spirv}"
  COMMAND "${BLC_GLSLANG_VALIDATOR}" -V "${vert_source}" -o "${vert_spirv}"
  DEPENDS "${vert_source}"
  COMMENT "Compiling fullscreen.vert to SPIR-V"
  VERBATIM)

add_custom_command(
  OUTPUT "${vert_embedded}"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${vert_spirv} -DOUTPUT=${vert_embedded}
          -DSYMBOL=fullscreen_vert_spirv -DHEADER=embedded_shaders.hpp -P "${embed_script}"
  DEPENDS "${vert_spirv}" "${embed_script}"
  COMMENT "Embedding fullscreen.vert.spv"
  VERBATIM)

add_executable(blc_example_renderer
  main.cpp
  offscreen_renderer.cpp
  offscreen_renderer.hpp
  embedded_shaders.hpp
  "${vert_embedded}")
target_include_directories(blc_example_renderer PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(blc_example_renderer PRIVATE cxx_std_20)
set_target_properties(blc_example_renderer PROPERTIES CXX_EXTENSIONS OFF)
target_link_libraries(blc_example_renderer PRIVATE Vulkan::Vulkan PkgConfig::OpenImageIO CLI11::CLI11)

# The default scene as it is and band-limited: fragment shaders that the installed blc writes
# when this project builds (blc_add_shader), compiled to SPIR-V beside the renderer:
#   blc_example_renderer default.frag.spv -o original.exr
#   blc_example_renderer default_bl.frag.spv -o bandlimited.exr
find_package(blc 0.1 REQUIRED CONFIG)
set(scene ${CMAKE_CURRENT_SOURCE_DIR}/../../shaders/default.glsl)
add_custom_target(default_scene ALL)
blc_add_shader(default_scene SOURCES ${scene} EMIT fragment OUTPUTS bandlimited)
blc_add_shader(default_scene SOURCES ${scene} EMIT fragment MODE original OUTPUTS original)
foreach(fragment ${bandlimited} ${original})
  add_custom_command(OUTPUT ${fragment}.spv
    COMMAND "${BLC_GLSLANG_VALIDATOR}" -V ${fragment} -o ${fragment}.spv
    DEPENDS ${fragment}
    COMMENT "Compiling ${fragment} to SPIR-V"
    VERBATIM)
  target_sources(default_scene PRIVATE ${fragment}.spv)
endforeach()
