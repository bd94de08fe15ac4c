# A small blc bench run (two checkerboard scenes, a tiny image, few samples, two rule sets and a
# variant file for a line of their pattern): the report's files are written
# and well formed. results.csv has its header and one row of 16 fields per scene and method;
# every image index.html shows exists; index.html has a plot per scene; results.md starts with
# the summary table, which the command also prints.
cmake_minimum_required(VERSION 3.25)  # lists keep their empty elements (CMP0007)
set(dir ${OUT_DIR}/bench)
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${BLC} bench shaders/checkerboard_none.glsl shaders/checkerboard_ripples.glsl
                        --size 24x16 --gt-spp 64
                        --methods blc,yb18,tests/cli/points/checkerboard_variant.json -o ${dir}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "blc bench failed (${rc}):\n${err}")
endif()
if(NOT err STREQUAL "")
  message(FATAL_ERROR "progress or messages on a stderr that is no terminal:\n${err}")
endif()
if(NOT out MATCHES "^Measured by `blc bench`.*\\| variant \\| scenes \\|.*\\| blc \\| 2 \\|.*\\| yb18 \\| 2 \\|.*\\| checkerboard_variant \\| 2 \\|")
  message(FATAL_ERROR "unexpected summary:\n${out}")
endif()

file(STRINGS ${dir}/results.csv rows)
list(LENGTH rows count)
# 2 scenes x (original, 6 supersampling counts, 2 rule sets, 1 variant file), and the header.
if(NOT count EQUAL 21)
  message(FATAL_ERROR "results.csv has ${count} lines, not 21")
endif()
list(GET rows 0 header)
if(NOT header STREQUAL "scene,method,spp,rms,rms_8bit,psnr_db,frame_ms,time_ratio,compile_ms,pareto,equal_time_spp,equal_time_error_ratio,equal_error_spp,equal_error_reached,equal_error_speedup,error_over_original")
  message(FATAL_ERROR "unexpected header: ${header}")
endif()
foreach(row ${rows})
  string(REPLACE "," ";" fields "${row},end")
  list(LENGTH fields n)
  if(NOT n EQUAL 17)
    message(FATAL_ERROR "a row without 16 fields: ${row}")
  endif()
endforeach()
# error_over_original is the variant's rms_8bit over the original's in the same scene, and blc
# is no worse than the unfiltered shader on the smoke scenes (it is 3-5 times better).
foreach(row ${rows})
  string(REPLACE "," ";" fields "${row}")
  list(GET fields 0 scene)
  list(GET fields 1 method)
  list(GET fields 4 error)
  if(method STREQUAL "original")
    set(original_${scene} ${error})
  elseif(method STREQUAL "blc")
    list(GET fields 15 ratio)
    # CMake has no float arithmetic: awk checks ratio <= 1 and ratio x original = error.
    execute_process(COMMAND awk "BEGIN { r = ${ratio}; o = ${original_${scene}}; e = ${error};
                                         exit !(r <= 1.0 && (r * o - e) ^ 2 < (0.002 * o) ^ 2) }"
                    RESULT_VARIABLE bad)
    if(bad)
      message(FATAL_ERROR "blc on ${scene}: error ${error}, original ${original_${scene}}, "
                          "error_over_original ${ratio}")
    endif()
  endif()
endforeach()

file(READ ${dir}/index.html html)
string(REGEX MATCHALL "<svg " plots "${html}")
list(LENGTH plots plotCount)
if(NOT plotCount EQUAL 2)
  message(FATAL_ERROR "index.html has ${plotCount} plots, not 2")
endif()
string(REGEX MATCHALL "src=\"[^\"]+\"" images "${html}")
list(LENGTH images imageCount)
if(imageCount LESS 10)
  message(FATAL_ERROR "index.html shows only ${imageCount} images")
endif()
foreach(image ${images})
  string(REGEX REPLACE "src=\"([^\"]+)\"" "\\1" path "${image}")
  if(NOT EXISTS ${dir}/${path})
    message(FATAL_ERROR "index.html shows ${path}, which is not there")
  endif()
endforeach()
file(READ ${dir}/results.md md)
if(NOT md MATCHES "^Measured by")
  message(FATAL_ERROR "results.md does not start with its summary")
endif()
