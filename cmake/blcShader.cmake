# blc_add_shader(TARGET SOURCES file... [EMIT glsl|fragment|library] [RULES set | VARIANT file]
#                [MODE original] [INCLUDE_DIRS dir...] [DEFINES NAME[=VALUE]...]
#                [OPTIONS arg...] [OUTPUT_DIR dir] [OUTPUTS var])
# Runs `blc compile` on each shader when the target builds, as glslc's CMake integration does:
# SHADER.glsl becomes OUTPUT_DIR/SHADER_bl.glsl (EMIT glsl, the default), SHADER_bl.frag
# (fragment) or SHADER_bl.spv (library); MODE original writes the normalized shader instead,
# without the _bl. Each is rebuilt when the shader, an include it reads (a depfile
# written by blc -MD), the variant file or blc changes. OPTIONS passes more of blc compile's
# options (--smooth, --entry, --output-variance, ...). OUTPUTS names a variable to receive the
# files written. docs/renderer.md, "CMake".
function(blc_add_shader target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EMIT;RULES;VARIANT;MODE;OUTPUT_DIR;OUTPUTS"
                        "SOURCES;INCLUDE_DIRS;DEFINES;OPTIONS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "blc_add_shader: unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "blc_add_shader: no SOURCES")
  endif()
  if(NOT arg_EMIT)
    set(arg_EMIT glsl)
  endif()
  set(extensions glsl .glsl fragment .frag library .spv)
  list(FIND extensions ${arg_EMIT} found)
  if(found LESS 0 OR arg_EMIT MATCHES "^\\.")
    message(FATAL_ERROR "blc_add_shader: EMIT ${arg_EMIT}; it takes glsl, fragment or library")
  endif()
  math(EXPR found "${found} + 1")
  list(GET extensions ${found} extension)
  if(arg_RULES AND arg_VARIANT)
    message(FATAL_ERROR "blc_add_shader: RULES and VARIANT exclude each other")
  endif()
  set(suffix _bl)
  if(arg_MODE STREQUAL "original")
    set(suffix "")
  elseif(arg_MODE)
    message(FATAL_ERROR "blc_add_shader: MODE ${arg_MODE}; it takes original (or nothing)")
  endif()
  if(NOT arg_OUTPUT_DIR)
    set(arg_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  set(blc $<TARGET_FILE:blc::cli>)

  set(options --emit ${arg_EMIT})
  if(arg_MODE)
    list(APPEND options --mode ${arg_MODE})
  endif()
  set(depends blc::cli)
  if(arg_RULES)
    list(APPEND options --rules ${arg_RULES})
  endif()
  if(arg_VARIANT)
    get_filename_component(variant ${arg_VARIANT} ABSOLUTE)
    list(APPEND options --variant ${variant})
    list(APPEND depends ${variant})
  endif()
  foreach(dir ${arg_INCLUDE_DIRS})
    get_filename_component(dir ${dir} ABSOLUTE)
    list(APPEND options -I ${dir})
  endforeach()
  foreach(define ${arg_DEFINES})
    list(APPEND options -D ${define})
  endforeach()
  list(APPEND options ${arg_OPTIONS})

  set(outputs "")
  foreach(source ${arg_SOURCES})
    get_filename_component(path ${source} ABSOLUTE)
    get_filename_component(name ${source} NAME_WE)
    set(output ${arg_OUTPUT_DIR}/${name}${suffix}${extension})
    add_custom_command(OUTPUT ${output}
      COMMAND ${blc} compile ${path} ${options} -o ${output} -MD -MF ${output}.d
      DEPENDS ${path} ${depends}
      DEPFILE ${output}.d
      COMMENT "blc: band-limiting ${source} (${arg_EMIT})"
      VERBATIM)
    list(APPEND outputs ${output})
  endforeach()
  target_sources(${target} PRIVATE ${outputs})
  if(arg_OUTPUTS)
    set(${arg_OUTPUTS} ${outputs} PARENT_SCOPE)
  endif()
endfunction()
