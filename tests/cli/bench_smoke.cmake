# A small blc bench run (two checkerboard scenes, a tiny image, few samples, two rule sets, a
# variant file for a line of their pattern and a hand-written filtered checkerboard): the
# report's files are written and well formed. Progress goes to stderr a line per step, ground
# truth's with its expected time. results.csv has its header and one row of 16 fields per scene
# and method; every image index.html shows exists, at a whole multiple of its size; index.html
# starts with a summary linked to its scenes and has a plot per scene, titled, with a legend and
# round ticks; results.md starts with the summary table and which set to use, which the command
# also prints, with the report's path. tests/cli/report_browser.cmake opens this report.
cmake_minimum_required(VERSION 3.25)  # lists keep their empty elements (CMP0007)
set(dir ${OUT_DIR}/bench)
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${BLC} bench shaders/checkerboard_none.glsl shaders/checkerboard_ripples.glsl
                        --size 24x16 --gt-spp 64
                        --methods blc,yb18,tests/cli/points/checkerboard_variant.json,tests/cli/points/checkerboard_filtered.glsl
                        -o ${dir}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "blc bench failed (${rc}):\n${err}")
endif()
# On a stderr that is no terminal, a plain line per step of each scene, in order, and nothing
# else: the methods, their timing side by side, then ground truth with its expected time (or the
# cache).
set(steps original ss2 ss4 ss8 ss16 ss32 ss64 blc yb18 checkerboard_variant checkerboard_filtered
    timing)
string(REGEX REPLACE "\n$" "" lines "${err}")
string(REPLACE "\n" ";" lines "${lines}")
set(expected "")
foreach(scene IN ITEMS "1 of 2 \\(checkerboard_none\\)" "2 of 2 \\(checkerboard_ripples\\)")
  foreach(step ${steps})
    list(APPEND expected "^scene ${scene}: ${step}")
  endforeach()
  list(APPEND expected "^scene ${scene}: ground truth \\((about [0-9]+ s|under 1 s|from the cache)\\)")
endforeach()
list(LENGTH lines lineCount)
list(LENGTH expected expectedCount)
if(NOT err MATCHES "\n$" OR NOT lineCount EQUAL expectedCount)
  message(FATAL_ERROR "not a line per step (${expectedCount}) on a stderr that is no terminal:\n${err}")
endif()
foreach(i RANGE 1 ${lineCount})
  math(EXPR i "${i} - 1")
  list(GET lines ${i} line)
  list(GET expected ${i} want)
  # From the second scene on, the time the run has left.
  if(NOT line MATCHES "${want}(, (about|under) [^,]+ left in all)?$")
    message(FATAL_ERROR "progress line ${i} is '${line}', not ${want}:\n${err}")
  endif()
endforeach()
if(NOT out MATCHES "^Measured by `blc bench`.*\\| variant \\| scenes \\|.*\\| blc \\| 2 \\|.*\\| yb18 \\| 2 \\|.*\\| checkerboard_variant \\| 2 \\|.*\\| checkerboard_filtered \\| 2 \\|[^\n]*\n\n\\*\\*Which set to use.\\*\\* At equal time: \\*\\*[^*]+\\*\\*[^\n]*At equal error: [^\n]*\n\nthe report: ${dir}/index.html ")
  message(FATAL_ERROR "unexpected summary:\n${out}")
endif()

file(STRINGS ${dir}/results.csv rows)
list(LENGTH rows count)
# 2 scenes x (original, 6 supersampling counts, 2 rule sets, 1 variant file, 1 shader), and the
# header.
if(NOT count EQUAL 23)
  message(FATAL_ERROR "results.csv has ${count} lines, not 23")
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
# unfiltered shader on the smoke scenes (it is 3-5 times better), nor is the hand-written box
# filter on the flat scene it was written for (it is 3 times better), and 64 samples of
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
    if(method STREQUAL "blc" OR (method STREQUAL "checkerboard_filtered" AND scene STREQUAL "checkerboard_none"))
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
# Contents, then which set to use, a verdict row per variant (in its colour), then a row per
# scene linking to its section with its winners.
set(swatch "<span class=\"swatch\" style=\"background:#[0-9a-f]+\"></span>")
if(NOT html MATCHES "<nav id=\"contents\">.*<a href=\"#scene-checkerboard_none\">.*<a href=\"#scene-checkerboard_ripples\">.*</nav>.*<h2>Summary</h2>.*<strong>Which set to use.</strong> At equal time: ${swatch}<strong>[^<]+</strong>.*<tr><td>${swatch}blc</td><td>2</td>.*<tr><td>${swatch}yb18</td><td>2</td>.*<tr><td><a href=\"#scene-checkerboard_none\">checkerboard_none</a></td><td>[^<]*(${swatch})?<strong>[^<]+</strong>.*<a href=\"#scene-checkerboard_ripples\">.*id=\"scene-checkerboard_none\">\n<h2>checkerboard_none</h2>.*id=\"scene-checkerboard_ripples\">\n<h2>checkerboard_ripples</h2>")
  message(FATAL_ERROR "index.html has no contents and summary of both variants linked to both scenes")
endif()
# One colour per method, the same in the summary, the captions and the plot's legend.
string(REGEX MATCH "<span class=\"swatch\" style=\"background:(#[0-9a-f]+)\"></span>blc</td>" m "${html}")
set(blc_colour ${CMAKE_MATCH_1})
string(REGEX MATCH "<span class=\"swatch\" style=\"background:(#[0-9a-f]+)\"></span>yb18</td>" m "${html}")
if(blc_colour STREQUAL "" OR blc_colour STREQUAL CMAKE_MATCH_1)
  message(FATAL_ERROR "blc and yb18 have one colour, or none: '${blc_colour}', '${CMAKE_MATCH_1}'")
endif()
# Each plot: titled with its scene, a legend entry per variant in its colour (blc's as in the
# summary), the noise floor dashed, and error ticks at whole multiples of a power of ten (1, 2
# and 5 times, or every multiple over a narrow range).
foreach(scene checkerboard_none checkerboard_ripples)
  file(READ ${dir}/${scene}/plot.svg svg)
  if(NOT svg MATCHES "<title>${scene}: error against time</title>.*font-weight=\"bold\">${scene}</text>")
    message(FATAL_ERROR "${scene}'s plot has no title naming the scene")
  endif()
  foreach(method blc yb18 checkerboard_variant checkerboard_filtered)
    if(NOT svg MATCHES "fill=\"#[0-9a-f]+\"/><text [^>]+>${method}</text>")
      message(FATAL_ERROR "${scene}'s plot has no legend entry for ${method}")
    endif()
  endforeach()
  if(NOT svg MATCHES "fill=\"${blc_colour}\"/><text [^>]+>blc</text>")
    message(FATAL_ERROR "${scene}'s plot draws blc in another colour than the summary's ${blc_colour}")
  endif()
  if(NOT svg MATCHES "stroke-dasharray=[^>]+>.*ground truth's std. error")
    message(FATAL_ERROR "${scene}'s plot has no noise floor")
  endif()
  string(REGEX MATCHALL "text-anchor=\"end\">[0-9.e-]+</text>" ticks "${svg}")
  list(LENGTH ticks tickCount)
  if(tickCount LESS 2)
    message(FATAL_ERROR "${scene}'s plot has ${tickCount} error ticks")
  endif()
  foreach(tick ${ticks})
    string(REGEX REPLACE ".*>([0-9.e-]+)<.*" "\\1" value "${tick}")
    if(NOT value MATCHES "^(0\\.0*)?[1-9]0*$")
      message(FATAL_ERROR "${scene}'s plot has an error tick at ${value}")
    endif()
  endforeach()
endforeach()
# Each scene's heat maps turn white at one error: four times its most accurate method's
# rms_8bit (results.csv), rounded up to 1, 2 or 5 times a power of ten.
foreach(scene checkerboard_none checkerboard_ripples)
  string(REGEX MATCH "id=\"scene-${scene}\">.*" section "${html}")
  string(FIND "${section}" "<svg" plotAt)
  string(SUBSTRING "${section}" 0 ${plotAt} section)
  string(REGEX MATCHALL "white at [0-9.e-]+ and above" captions "${section}")
  list(REMOVE_DUPLICATES captions)
  list(LENGTH captions kinds)
  if(NOT kinds EQUAL 1)
    message(FATAL_ERROR "${scene}: heat maps at more than one scale, or none: ${captions}")
  endif()
  string(REGEX REPLACE "white at ([0-9.e-]+) and above" "\\1" scale "${captions}")
  if(NOT section MATCHES "<span>0</span><span>[0-9.e-]+</span><span>&ge; ${scale}</span>")
    message(FATAL_ERROR "${scene}: no colour bar from 0 to ${scale}")
  endif()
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
# Each image at a whole multiple of its 24 x 16 pixels (400 / 24 = 16): another scale adds moire.
string(REGEX MATCHALL "<img [^>]+>" tags "${html}")
foreach(tag ${tags})
  if(NOT tag MATCHES "width=\"384\" height=\"256\"")
    message(FATAL_ERROR "an image not shown at 16 times its size: ${tag}")
  endif()
endforeach()
# A row per method: the original, supersampling at each variant's equal time, each variant; every
# row but the original's with the map of where its error exceeds the original's.
foreach(scene checkerboard_none checkerboard_ripples)
  foreach(method blc yb18 checkerboard_variant checkerboard_filtered)
    if(NOT html MATCHES "<div class=\"row\"><figure><img src=\"${scene}/${method}.png\"[^\n]*<img src=\"${scene}/${method}_error.png\"[^\n]*<img src=\"${scene}/${method}_change.png\"")
      message(FATAL_ERROR "${scene}: no row of ${method}'s image and maps")
    endif()
  endforeach()
endforeach()
file(READ ${dir}/results.md md)
if(NOT md MATCHES "^Measured by[^\n]*\n\n\\| variant [^\n]*\n(\\|[^\n]*\n)+\n\\*\\*Which set to use.\\*\\*[^\n]*\n\n\\| scene \\| at equal time \\|[^\n]*\n\\|---[^\n]*\n\\| checkerboard_none \\| [^\n]*\n\\| checkerboard_ripples \\| ")
  message(FATAL_ERROR "results.md does not start with its summary, which set to use and the winners per scene")
endif()
# Then each scene's plot, beside it, where Markdown is rendered.
foreach(scene checkerboard_none checkerboard_ripples)
  if(NOT md MATCHES "\n!\\[${scene}: error against time\\]\\(${scene}/plot.svg\\)\n" OR NOT EXISTS ${dir}/${scene}/plot.svg)
    message(FATAL_ERROR "results.md shows no plot of ${scene}")
  endif()
endforeach()
