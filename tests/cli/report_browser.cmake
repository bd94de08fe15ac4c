# Opens blc bench's report (the one cli.bench_smoke writes to REPORT) in headless Chromium:
# report_check.js, loaded into a copy of index.html, must find every image loaded at a whole
# zoom, no figure beyond its row and the summary there. So that the check is known to fail when
# it should, copies with a broken image path, a figure wider than its column and no summary must
# each fail it for that reason. Chromium's own warnings (GPU, D-Bus) on stderr are ignored.
cmake_minimum_required(VERSION 3.25)
find_program(CHROMIUM NAMES chromium chromium-browser)
if(NOT CHROMIUM)
  message(FATAL_ERROR "no chromium: the report's browser test needs it (setup.sh installs it)")
endif()
if(NOT EXISTS ${REPORT}/index.html)
  message(FATAL_ERROR "no report at ${REPORT}: cli.bench_smoke writes it")
endif()
file(READ ${REPORT}/index.html html)
if(html MATCHES "<script")
  message(FATAL_ERROR "the report carries a script: it is meant to be read without one")
endif()
file(COPY_FILE ${CMAKE_CURRENT_LIST_DIR}/report_check.js ${REPORT}/report_check.js)
set(profile ${REPORT}/chromium_profile)
file(REMOVE_RECURSE ${profile})

# Writes PAGE (index.html's text, with the check) into the report and checks its verdict.
function(check page text expect)
  string(REPLACE "</body>" "<script src=\"report_check.js\"></script></body>" text "${text}")
  file(WRITE ${REPORT}/${page} "${text}")
  # Root needs --no-sandbox; the virtual time budget lets the images load before the DOM is read.
  execute_process(COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --no-first-run
                          --user-data-dir=${profile} --virtual-time-budget=5000
                          --dump-dom file://${REPORT}/${page}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE dom ERROR_VARIABLE log TIMEOUT 60)
  if(NOT dom MATCHES "<pre id=\"verdict\">([^<]*)</pre>")
    message(FATAL_ERROR "${page}: no verdict from the check (chromium exited ${rc}):\n${log}")
  endif()
  set(verdict "${CMAKE_MATCH_1}")
  if(NOT verdict MATCHES "${expect}")
    message(FATAL_ERROR "${page}: the check says\n${verdict}\nwhere it should match ${expect}")
  endif()
  string(REGEX REPLACE "\n.*" "" first "${verdict}")
  message(STATUS "${page}: ${first}")
endfunction()

check(check.html "${html}" "^PASS [0-9]+ images, [0-9]+ rows, [0-9]+ scenes$")
# One image path broken, the last: the check must name it and nothing else.
string(FIND "${html}" "<img src=\"" last REVERSE)
string(SUBSTRING "${html}" 0 ${last} before)
string(SUBSTRING "${html}" ${last} -1 after)
string(REPLACE "<img src=\"" "<img src=\"missing/" after "${after}")
check(check_broken_image.html "${before}${after}" "^FAIL\nimage not loaded: missing/[^\n]+$")
string(REPLACE "</style>" ".row figure{width:calc(var(--w) + 60px)}</style>" wide "${html}")
check(check_overflow.html "${wide}" "^FAIL\n(.*\n)?figure overflows its row: ")
string(REGEX REPLACE "<section id=\"summary\">.*</section>\n<section class=\"scene\"" "<section class=\"scene\"" bare "${html}")
check(check_no_summary.html "${bare}" "^FAIL\n(.*\n)?no summary saying which set to use")
file(REMOVE_RECURSE ${profile})
