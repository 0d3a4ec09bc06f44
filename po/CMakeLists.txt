# Translations (GNU gettext). English is the source language; po/fr.po holds the French.
#   build/locale/fr/LC_MESSAGES/mathsynth.mo   compiled from fr.po at every build (msgfmt --check)
#   cmake --build build --target pot           re-extracts po/mathsynth.pot from the sources and
#                                               merges it into fr.po (msgmerge): translate what is new
# The extraction keywords are the markers of common/core/language.hpp (_ and N_) and the
# Param API's label() and help(): a string passed there is extracted without a marker. The
# demos' presets files (demos/NN_topic/presets.ini) give their titles and captions through
# extract_presets.cmake, joined to the same .pot. tests/i18n checks fr.po against a fresh extraction.
find_program(MATHSYNTH_MSGFMT msgfmt)
find_program(MATHSYNTH_XGETTEXT xgettext)
find_program(MATHSYNTH_MSGMERGE msgmerge)
if(NOT MATHSYNTH_MSGFMT OR NOT MATHSYNTH_XGETTEXT OR NOT MATHSYNTH_MSGMERGE)
  message(FATAL_ERROR "msgfmt / xgettext not found: install them with `sudo apt-get install gettext`")
endif()

# A parameter's name is its label when it has none: the add* calls are keywords too.
set(MATHSYNTH_XGETTEXT_KEYWORDS -k_ -kN_ -kngettext:1,2 -klabel -khelp -kaddFloat -kaddInt -kaddBool -kaddEnum -kaddColor
    -kaddVec3 -kaddVec4 CACHE INTERNAL "")
# ./run's own messages: its say 'FORMAT' calls (the script's gettext; no default shell keyword,
# so that its `gettext -d mathsynth` call itself is not taken for a message).
set(MATHSYNTH_XGETTEXT_SHELL --from-code=UTF-8 --language=Shell -k -ksay:1 --sort-by-file CACHE INTERNAL "")
# The sources strings are extracted from, relative to the source root (the .pot names them so).
file(GLOB_RECURSE MATHSYNTH_I18N_SOURCES RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/common/*.cpp ${PROJECT_SOURCE_DIR}/common/*.hpp ${PROJECT_SOURCE_DIR}/demos/*.cpp
     ${PROJECT_SOURCE_DIR}/exercises/checks/*.cpp ${PROJECT_SOURCE_DIR}/exercises/checker.cpp
     ${PROJECT_SOURCE_DIR}/exercises/grade*.cpp
     ${PROJECT_SOURCE_DIR}/chooser/*.cpp)
list(SORT MATHSYNTH_I18N_SOURCES)
set(MATHSYNTH_I18N_SOURCES ${MATHSYNTH_I18N_SOURCES} CACHE INTERNAL "")

# A copy of the C.UTF-8 locale under a name of its own, for LC_MESSAGES (see common/core/language.cpp:
# glibc 2.39+ ignores LANGUAGE under C.UTF-8, and a fresh Debian has no other locale).
if(IS_DIRECTORY /usr/lib/locale/C.utf8)
  file(REMOVE_RECURSE ${MATHSYNTH_LOCALE_DIR}/runtime/mathsynth.utf8)
  file(COPY /usr/lib/locale/C.utf8/ DESTINATION ${MATHSYNTH_LOCALE_DIR}/runtime/mathsynth.utf8)
endif()

set(mo ${MATHSYNTH_LOCALE_DIR}/fr/LC_MESSAGES/mathsynth.mo)
add_custom_command(OUTPUT ${mo}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MATHSYNTH_LOCALE_DIR}/fr/LC_MESSAGES
  COMMAND ${MATHSYNTH_MSGFMT} --check --output-file=${mo} ${CMAKE_CURRENT_SOURCE_DIR}/fr.po
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fr.po
  COMMENT "Compiling po/fr.po")
add_custom_target(mathsynth_locale ALL DEPENDS ${mo})

add_custom_target(pot
  COMMAND ${MATHSYNTH_XGETTEXT} --from-code=UTF-8 --language=C++ ${MATHSYNTH_XGETTEXT_KEYWORDS} --sort-by-file
          --package-name=mathsynth --package-version=${PROJECT_VERSION} --msgid-bugs-address=
          --output=${CMAKE_CURRENT_SOURCE_DIR}/mathsynth.pot ${MATHSYNTH_I18N_SOURCES}
  COMMAND ${MATHSYNTH_XGETTEXT} ${MATHSYNTH_XGETTEXT_SHELL} --join-existing --output=${CMAKE_CURRENT_SOURCE_DIR}/mathsynth.pot run
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/presets.po
          -P ${CMAKE_CURRENT_SOURCE_DIR}/extract_presets.cmake
  COMMAND ${MATHSYNTH_XGETTEXT} --from-code=UTF-8 --language=PO --sort-by-file --join-existing
          --output=${CMAKE_CURRENT_SOURCE_DIR}/mathsynth.pot ${CMAKE_CURRENT_BINARY_DIR}/presets.po
  COMMAND ${MATHSYNTH_MSGMERGE} --quiet --update --backup=none --no-fuzzy-matching
          ${CMAKE_CURRENT_SOURCE_DIR}/fr.po ${CMAKE_CURRENT_SOURCE_DIR}/mathsynth.pot
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Extracting po/mathsynth.pot and merging it into po/fr.po"
  VERBATIM)
