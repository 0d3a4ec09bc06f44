# cmake -DHELP2MAN=... -DGZIP=... -DPROGRAM=path -DVERSION=x -DLANG_CODE=en|fr -DOUT=page.1.gz -P ManPage.cmake
# A program's man page from its --help in that language (help2man), gzip -9n (as Debian ships them);
# help2man's own headings (NAME, DESCRIPTION) stay English without a French locale on the build machine.
# The NAME line is what the program says of itself: the title after "NAME — " on a demo's first
# line, else the line after "usage: ...".
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LANG=C.UTF-8 LC_ALL=C.UTF-8 LANGUAGE= ${PROGRAM} --lang ${LANG_CODE} --help
                OUTPUT_VARIABLE help ERROR_VARIABLE help_err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed (${rc}): ${help_err}")
endif()
string(APPEND help "${help_err}")
string(REGEX MATCH "^[^\n]*" first "${help}")
if(first MATCHES "^usage ?:")
  string(REGEX MATCH "^[^\n]*\n([^\n]*)" unused "${help}")
  set(name "${CMAKE_MATCH_1}")
elseif(first MATCHES " — (.*)$")
  set(name "${CMAKE_MATCH_1}")
else()
  set(name "${first}")
endif()
string(REGEX REPLACE "[.:]$" "" name "${name}")
get_filename_component(dir ${OUT} DIRECTORY)
get_filename_component(base ${PROGRAM} NAME)
set(page ${dir}/${base}.1)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LANG=C.UTF-8 LC_ALL=C.UTF-8 LANGUAGE=
                        ${HELP2MAN} --locale=C.UTF-8 --no-info --no-discard-stderr --section=1
                        "--help-option=--lang ${LANG_CODE} --help" "--version-string=${VERSION}" --output=${page} ${PROGRAM}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${PROGRAM}: ${err}")
endif()
# In the build tree the program calls itself by its build name (homogeneous, exercise_check,
# ./run check): the page says the installed one.
file(READ ${page} text)
string(REGEX REPLACE "^mathsynth-" "" short "${base}")
# The NAME line set here, not by help2man's --name, which mangles what is not ASCII.
string(REGEX REPLACE "\n\\.SH NAME\n[^\n]*\n" "\n.SH NAME\n${base} \\\\- ${name}\n" text "${text}")
string(REPLACE "usage: ${short} " "usage: ${base} " text "${text}")
string(REPLACE "usage : ${short} " "usage : ${base} " text "${text}")
string(REPLACE "\n${short} — " "\n${base} — " text "${text}")
string(REPLACE "./run check" "mathsynth-check" text "${text}")
string(REPLACE "./run grade" "mathsynth-grade" text "${text}")
string(REPLACE "my\\-exercises/" "~/mathsynth\\-exercises/" text "${text}")
string(REPLACE "my-exercises/" "~/mathsynth-exercises/" text "${text}")
file(WRITE ${page} "${text}")
execute_process(COMMAND ${GZIP} -9nf ${page} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed on ${page}")
endif()
file(RENAME ${page}.gz ${OUT})
