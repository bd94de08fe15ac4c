# A small blc bench run (two checkerboard scenes, a tiny image, few samples, two rule sets and a
# variant file for a line of their pattern): the report's files are written
# and well formed. results.csv has its header and one row of 16 fields per scene and method;
# every image index.html shows exists, at a whole multiple of its size; index.html starts with a
# summary linked to its scenes and has a plot per scene; results.md starts with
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
# The values, as the README's table of results.csv states them: rms and rms_8bit are errors of
# values clamped to [0, 1], so in [0, 1]; psnr_db is 20 log10(1 / rms) (rms printed to 6
# decimals and psnr to 3: within 0.001 above an rms of 0.01); spp is 1 for the original, N for
# ssN and 0 for a variant; time_ratio is 1 for the original (its frame time over its own);
# pareto and equal_error_reached are 0 or 1; error_over_original is empty but for variants,
# where it is their rms_8bit over the original's in the scene (printed to 3 decimals: within
# 0.002 of the original's rms_8bit, four times the rounding). blc is no worse than the
# unfiltered shader on the smoke scenes (it is 3-5 times better), and 64 samples of
# supersampling are better than none.
foreach(row ${rows})
  if(row STREQUAL header)
    continue()
  endif()
  string(REPLACE "," ";" fields "${row}")
  list(GET fields 0 scene)
  list(GET fields 1 method)
  list(GET fields 2 spp)
  list(GET fields 3 rms)
  list(GET fields 4 error)
  list(GET fields 5 psnr)
  list(GET fields 7 time_ratio)
  list(GET fields 9 pareto)
  list(GET fields 13 reached)
  list(GET fields 15 ratio)
  foreach(value IN ITEMS ${rms} ${error})
    if(NOT value MATCHES "^(0(\\.[0-9]+)?|1(\\.0+)?)$")
      message(FATAL_ERROR "${scene} ${method}: error ${value} is not a number in [0, 1]: ${row}")
    endif()
  endforeach()
  execute_process(COMMAND awk "BEGIN { p = 20 * log(1 / ${rms}) / log(10); exit !((p - ${psnr}) ^ 2 < 0.001 ^ 2) }"
                  RESULT_VARIABLE bad)
  if(bad)
    message(FATAL_ERROR "${scene} ${method}: psnr ${psnr} dB is not 20 log10(1 / ${rms})")
  endif()
  if(NOT pareto MATCHES "^[01]$")
    message(FATAL_ERROR "${scene} ${method}: pareto is ${pareto}, not 0 or 1")
  endif()
  if(method STREQUAL "original")
    set(original_${scene} ${error})
    set(original_rms_${scene} ${rms})
    if(NOT spp STREQUAL "1" OR NOT time_ratio STREQUAL "1.000" OR NOT ratio STREQUAL "")
      message(FATAL_ERROR "the original of ${scene}: spp ${spp}, time_ratio ${time_ratio}, "
                          "error_over_original '${ratio}' (expected 1, 1.000 and none)")
    endif()
  elseif(method MATCHES "^ss([0-9]+)$")
    if(NOT spp STREQUAL CMAKE_MATCH_1 OR NOT ratio STREQUAL "")
      message(FATAL_ERROR "${scene} ${method}: spp ${spp}, error_over_original '${ratio}'")
    endif()
    set(${method}_rms_${scene} ${rms})
  else()
    if(NOT spp STREQUAL "0" OR NOT reached MATCHES "^[01]$")
      message(FATAL_ERROR "${scene} ${method}: spp ${spp}, equal_error_reached ${reached}")
    endif()
    # CMake has no float arithmetic: awk checks ratio x original = error, and ratio <= 1 for blc.
    set(best 1)
    if(method STREQUAL "blc")
      set(best "r <= 1.0")
    endif()
    execute_process(COMMAND awk "BEGIN { r = ${ratio}; o = ${original_${scene}}; e = ${error};
                                         exit !(${best} && (r * o - e) ^ 2 < (0.002 * o) ^ 2) }"
                    RESULT_VARIABLE bad)
    if(bad)
      message(FATAL_ERROR "${method} on ${scene}: error ${error}, original ${original_${scene}}, "
                          "error_over_original ${ratio}")
    endif()
  endif()
endforeach()
foreach(scene checkerboard_none checkerboard_ripples)
  execute_process(COMMAND awk "BEGIN { exit !(${ss64_rms_${scene}} < ${original_rms_${scene}}) }" RESULT_VARIABLE bad)
  if(bad)
    message(FATAL_ERROR "${scene}: 64 samples err by ${ss64_rms_${scene}}, the original by ${original_rms_${scene}}")
  endif()
endforeach()

file(READ ${dir}/index.html html)
string(REGEX MATCHALL "<svg " plots "${html}")
list(LENGTH plots plotCount)
if(NOT plotCount EQUAL 2)
  message(FATAL_ERROR "index.html has ${plotCount} plots, not 2")
endif()
# The summary first: a verdict row per variant, then a row per scene linking to its section.
if(NOT html MATCHES "<h2>Summary</h2>.*<tr><td>blc</td><td>2</td>.*<tr><td>yb18</td><td>2</td>.*<tr><td><a href=\"#scene-checkerboard_none\">.*<a href=\"#scene-checkerboard_ripples\">.*<h2 id=\"scene-checkerboard_none\">.*<h2 id=\"scene-checkerboard_ripples\">")
  message(FATAL_ERROR "index.html has no summary of both variants linked to both scenes")
endif()
# Each scene's heat maps turn white at one error: four times its most accurate method's
# rms_8bit (results.csv), rounded up to 1, 2 or 5 times a power of ten.
foreach(scene checkerboard_none checkerboard_ripples)
  string(REGEX MATCH "<h2 id=\"scene-${scene}\">.*" section "${html}")
  string(FIND "${section}" "<svg" plotAt)
  string(SUBSTRING "${section}" 0 ${plotAt} section)
  string(REGEX MATCHALL "error \\(white = [0-9.e-]+\\)" captions "${section}")
  list(REMOVE_DUPLICATES captions)
  list(LENGTH captions kinds)
  if(NOT kinds EQUAL 1)
    message(FATAL_ERROR "${scene}: heat maps at more than one scale, or none: ${captions}")
  endif()
  string(REGEX REPLACE ".*= ([0-9.e-]+).*" "\\1" scale "${captions}")
  execute_process(COMMAND awk -F, -v scene=${scene} -v scale=${scale} [=[
    $1 == scene && (best == "" || $5 < best) { best = $5 }
    END {
      t = 4 * best; d = 10 ^ int(log(t) / log(10) - (t < 1 ? 1 : 0)); want = 10 * d
      if (5 * d >= t) want = 5 * d; if (2 * d >= t) want = 2 * d; if (d >= t) want = d
      if (want > 1) want = 1
      exit !((scale - want) ^ 2 < (1e-6 * want) ^ 2)
    }]=] ${dir}/results.csv RESULT_VARIABLE bad)
  if(bad)
    message(FATAL_ERROR "${scene}: heat maps white at ${scale}, not four times the best rms_8bit rounded up")
  endif()
endforeach()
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
# Each image at a whole multiple of its 24 x 16 pixels (480 / 24 = 20): another scale adds moire.
string(REGEX MATCHALL "<img [^>]+>" tags "${html}")
foreach(tag ${tags})
  if(NOT tag MATCHES "width=\"480\" height=\"320\"")
    message(FATAL_ERROR "an image not shown at 20 times its size: ${tag}")
  endif()
endforeach()
file(READ ${dir}/results.md md)
if(NOT md MATCHES "^Measured by")
  message(FATAL_ERROR "results.md does not start with its summary")
endif()
