# The French catalog is complete (run by CTest: i18n.catalog):
#   cmake -DSOURCE_DIR=... -DOUT_DIR=... -DXGETTEXT=... -DMSGMERGE=... -DMSGATTRIB=... -DMSGFMT=...
#         -DKEYWORDS="-k_;..." -DSOURCES="common/x.cpp;..." -DSHELL_KEYWORDS="--language=Shell;..." -P check_catalog.cmake
# 1. msgfmt --check --statistics on po/fr.po: only "N translated messages", no fuzzy, no untranslated;
# 2. the strings are extracted afresh from the sources and the demos' presets files (not from the
#    committed .pot, which may be stale) and merged with po/fr.po: every English string must have its French, and fr.po must hold
#    no French for a string the sources no longer have. A failure names the strings.
set(po ${SOURCE_DIR}/po/fr.po)
file(MAKE_DIRECTORY ${OUT_DIR})

execute_process(COMMAND ${MSGFMT} --check --statistics -o ${OUT_DIR}/fr.mo ${po}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${out}${err}" stats)
message(STATUS "po/fr.po: ${stats}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "msgfmt --check rejects po/fr.po:\n${stats}")
endif()
if(stats MATCHES "fuzzy|untranslated" OR NOT stats MATCHES "^[0-9]+ translated messages\\.$")
  message(FATAL_ERROR "po/fr.po is not complete (expected only translated messages): ${stats}")
endif()

execute_process(COMMAND ${XGETTEXT} --from-code=UTF-8 --language=C++ ${KEYWORDS} --sort-by-file
                        --output=${OUT_DIR}/fresh.pot ${SOURCES}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "xgettext failed: ${err}")
endif()
# ...and ./run's messages (its say 'FORMAT' calls; po/CMakeLists.txt: MATHSYNTH_XGETTEXT_SHELL).
execute_process(COMMAND ${XGETTEXT} ${SHELL_KEYWORDS} --join-existing --output=${OUT_DIR}/fresh.pot run
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "xgettext failed on ./run: ${err}")
endif()
# ...and the demos' presets files (their titles and captions: po/extract_presets.cmake).
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${SOURCE_DIR} -DOUT=${OUT_DIR}/presets.po -P ${SOURCE_DIR}/po/extract_presets.cmake
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "po/extract_presets.cmake failed: ${err}")
endif()
execute_process(COMMAND ${XGETTEXT} --from-code=UTF-8 --language=PO --sort-by-file --join-existing --output=${OUT_DIR}/fresh.pot ${OUT_DIR}/presets.po
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "xgettext failed on the presets files: ${err}")
endif()
execute_process(COMMAND ${MSGMERGE} --quiet --no-fuzzy-matching --output-file=${OUT_DIR}/merged.po ${po} ${OUT_DIR}/fresh.pot
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "msgmerge failed: ${err}")
endif()

# The entries msgattrib selects, without the catalog's header, one "file:line  msgid" per line.
function(select_entries out)
  execute_process(COMMAND ${MSGATTRIB} ${ARGN} --no-wrap --output-file=${OUT_DIR}/selected.po ${OUT_DIR}/merged.po)
  set(lines "")
  set(where "")
  set(pending OFF)
  if(EXISTS ${OUT_DIR}/selected.po)
    file(STRINGS ${OUT_DIR}/selected.po po_lines ENCODING UTF-8)
    foreach(line IN LISTS po_lines)
      if(line MATCHES "^#: ([^ ]+)")
        set(where "${CMAKE_MATCH_1}  ")
      elseif(line MATCHES "^(#~ )?msgid (\".+\")$")
        string(APPEND lines "  ${where}${CMAKE_MATCH_2}\n")
        set(where "")
      elseif(line MATCHES "^(#~ )?msgid \"\"$")
        set(pending ON)  # a string with line breaks: its first line follows (the header's does not)
        continue()
      elseif(pending AND line MATCHES "^(#~ )?(\".+\")$")
        string(APPEND lines "  ${where}${CMAKE_MATCH_2} ...\n")
        set(where "")
      endif()
      set(pending OFF)
    endforeach()
    file(REMOVE ${OUT_DIR}/selected.po)
  endif()
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()

set(problems "")
select_entries(missing --untranslated --no-obsolete)
if(missing)
  string(APPEND problems "English strings without their French in po/fr.po "
         "(run `cmake --build build --target pot`, then translate them in po/fr.po):\n${missing}")
endif()
select_entries(fuzzy --only-fuzzy --no-obsolete)
if(fuzzy)
  string(APPEND problems "fuzzy (unchecked) French in po/fr.po:\n${fuzzy}")
endif()
select_entries(stale --only-obsolete)
if(stale)
  string(APPEND problems "French for strings the sources no longer have (remove them from po/fr.po):\n${stale}")
endif()
if(problems)
  message(FATAL_ERROR "po/fr.po does not match the sources:\n${problems}")
endif()
message(STATUS "every marked string of the sources has its French in po/fr.po")
