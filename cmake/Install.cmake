# `cmake --install` to the FHS layout, and `./run package` (CPack's DEB generator): the lab's
# machines (docs/packaging.md). core/config.hpp finds all of it relative to the installed program:
#   bin/mathsynth (the chooser and host), bin/mathsynth-CHAPTER, bin/mathsynth-check, bin/mathsynth-grade
#   share/mathsynth/{shaders,demos,exercises}  the shaders, each demo's presets.ini, the pristine exercise stubs
#   include/mathsynth, LIBDIR/mathsynth     what a student's code compiles against and links
#   share/locale/fr/LC_MESSAGES/mathsynth.mo, LIBDIR/mathsynth/locale (core/language.cpp)
#   share/applications, share/icons/hicolor, share/metainfo, share/man/man1, share/bash-completion
# The build tree keeps its names (build/bin/homogeneous, ./run): only the installed copies are renamed.
set(pkg ${PROJECT_SOURCE_DIR}/packaging)
set(gen ${CMAKE_BINARY_DIR}/packaging)
set(MATHSYNTH_APP_ID fr.univ_evry.mathsynth)  # AppStream's id; the desktop files are named after it

# The programs: NAME -> installed name. The chapters get a "mathsynth-" prefix (homogeneous, lighting,
# ... are too generic for /usr/bin); common/app/chapters.cpp finds either name beside itself.
set(programs "mathsynth_chooser:mathsynth" "exercise_check:mathsynth-check" "exercise_grade:mathsynth-grade")
set(chapter_ids "")
foreach(entry IN LISTS MATHSYNTH_DEMOS)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(APPEND programs "${name}:mathsynth-${name}")
  list(APPEND chapter_ids ${name})
endforeach()
set(installed_names "")
foreach(entry IN LISTS programs)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 target)
  list(GET parts 1 installed)
  list(APPEND installed_names ${installed})
  install(PROGRAMS $<TARGET_FILE:${target}> DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME ${installed})
endforeach()
# install(PROGRAMS) is not stripped by `--strip` / CPACK_STRIP_FILES as install(TARGETS) is: strip here.
install(CODE "
  if(CMAKE_INSTALL_DO_STRIP)
    foreach(p ${installed_names})
      execute_process(COMMAND ${CMAKE_STRIP} --strip-unneeded --remove-section=.comment --remove-section=.note
                      \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/\${p}\" RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR \"strip failed on \${p}\")
      endif()
    endforeach()
  endif()")

set(datadir ${CMAKE_INSTALL_DATADIR}/mathsynth)
set(libdir ${CMAKE_INSTALL_LIBDIR}/mathsynth)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${datadir}/shaders)
# Each demo's presets and captions (demos/NN_topic/presets.ini, core/config.hpp: demoDir).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/demos/ DESTINATION ${datadir}/demos FILES_MATCHING PATTERN presets.ini)
# The stubs (exercises/NN_topic/*), what mathsynth-check copies into ~/mathsynth-exercises.
file(GLOB stub_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/exercises/[0-9][0-9]_*)
install(DIRECTORY ${stub_dirs} DESTINATION ${datadir}/exercises)
install(FILES ${PROJECT_SOURCE_DIR}/exercises/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME exercises.md)
# What exercise.hpp includes, in one -I folder (core/config.cpp.in: exerciseIncludeDirs).
install(FILES ${PROJECT_SOURCE_DIR}/exercises/exercise.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mathsynth)
install(FILES ${PROJECT_SOURCE_DIR}/common/exercise/todo.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mathsynth/exercise)
file(GLOB math_headers ${PROJECT_SOURCE_DIR}/common/math/*.hpp)
install(FILES ${math_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mathsynth/math)
install(TARGETS mathsynth_math ARCHIVE DESTINATION ${libdir})
install(CODE "
  if(CMAKE_INSTALL_DO_STRIP)  # what Debian strips from a static library (lintian: static-library-has-unneeded-sections)
    execute_process(COMMAND ${CMAKE_STRIP} --strip-debug --remove-section=.comment --remove-section=.note --enable-deterministic-archives
                    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${libdir}/libmathsynth_math.a\" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR \"strip failed on libmathsynth_math.a\")
    endif()
  endif()")
install(FILES ${MATHSYNTH_LOCALE_DIR}/fr/LC_MESSAGES/mathsynth.mo DESTINATION ${CMAKE_INSTALL_LOCALEDIR}/fr/LC_MESSAGES)
install(DIRECTORY ${MATHSYNTH_LOCALE_DIR}/runtime/mathsynth.utf8 DESTINATION ${libdir}/locale OPTIONAL)

# Desktop entries (the chooser, one per chapter), the icon, AppStream metainfo, bash completion.
install(DIRECTORY ${pkg}/applications/ DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${pkg}/${MATHSYNTH_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${pkg}/mathsynth.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(name IN LISTS installed_names)
  install(FILES ${pkg}/bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME ${name})
endforeach()

# Rendered and generated at build time when the Debian tools are there (./run package installs them):
# PNG icons (rsvg-convert, librsvg2-bin), man pages from each program's --help (help2man), the
# Debian changelog (gzip -9n). Without them a plain build is unchanged and the install skips them.
find_program(MATHSYNTH_RSVG rsvg-convert)
find_program(MATHSYNTH_HELP2MAN help2man)
find_program(MATHSYNTH_GZIP gzip)
set(generated "")
if(MATHSYNTH_RSVG)
  foreach(size 16 32 48 64 128 256)
    set(png ${gen}/icons/${size}x${size}/mathsynth.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/icons/${size}x${size}
      COMMAND ${MATHSYNTH_RSVG} -w ${size} -h ${size} -o ${png} ${pkg}/mathsynth.svg
      DEPENDS ${pkg}/mathsynth.svg VERBATIM)
    list(APPEND generated ${png})
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps OPTIONAL)
  endforeach()
endif()
if(MATHSYNTH_HELP2MAN AND MATHSYNTH_GZIP)
  foreach(entry IN LISTS programs)
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 target)
    list(GET parts 1 installed)
    foreach(lang en fr)
      set(page ${gen}/man/${lang}/${installed}.1.gz)
      # help2man names the page after the file it runs: a link with the installed name (the
      # program still runs from build/bin, /proc/self/exe resolves the link).
      add_custom_command(OUTPUT ${page}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/man/bin ${gen}/man/${lang}
        COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:${target}> ${gen}/man/bin/${installed}
        COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${MATHSYNTH_HELP2MAN} -DGZIP=${MATHSYNTH_GZIP} -DPROGRAM=${gen}/man/bin/${installed}
                -DVERSION=${PROJECT_VERSION} -DLANG_CODE=${lang} -DOUT=${page} -P ${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake
        DEPENDS ${target} mathsynth_locale ${PROJECT_SOURCE_DIR}/cmake/ManPage.cmake VERBATIM)
      list(APPEND generated ${page})
    endforeach()
    install(FILES ${gen}/man/en/${installed}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 OPTIONAL)
    install(FILES ${gen}/man/fr/${installed}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/fr/man1 OPTIONAL)
  endforeach()
endif()

# The package's version for this release: 0.1.0-1~deb12 on bookworm, 0.1.0-1~deb13 on trixie.
set(os_id "")
set(os_version "")
if(EXISTS /etc/os-release)
  file(STRINGS /etc/os-release os_lines)
  foreach(line IN LISTS os_lines)
    if(line MATCHES "^ID=\"?([a-z]+)")
      set(os_id ${CMAKE_MATCH_1})
    elseif(line MATCHES "^VERSION_ID=\"?([0-9.]+)")
      set(os_version ${CMAKE_MATCH_1})
    elseif(line MATCHES "^VERSION_CODENAME=\"?([a-z]+)")
      set(os_codename ${CMAKE_MATCH_1})
    endif()
  endforeach()
endif()
set(deb_release 1)
if(os_id STREQUAL "debian" AND os_version)
  set(deb_release "1~deb${os_version}")
elseif(os_id AND os_version)
  string(REPLACE "." "" flat ${os_version})
  set(deb_release "1~${os_id}${flat}")
endif()
if(NOT os_codename)
  set(os_codename unstable)
endif()
string(TIMESTAMP changelog_date "%a, %d %b %Y %H:%M:%S +0000" UTC)  # SOURCE_DATE_EPOCH when set
set(MATHSYNTH_DEB_VERSION ${PROJECT_VERSION}-${deb_release})
set(MATHSYNTH_DEB_DISTRIBUTION ${os_codename})
set(MATHSYNTH_CHANGELOG_DATE ${changelog_date})
configure_file(${pkg}/changelog.Debian.in ${gen}/changelog.Debian @ONLY)
if(MATHSYNTH_GZIP)
  add_custom_command(OUTPUT ${gen}/changelog.Debian.gz
    COMMAND ${MATHSYNTH_GZIP} -9nc ${gen}/changelog.Debian > ${gen}/changelog.Debian.gz
    DEPENDS ${gen}/changelog.Debian)
  list(APPEND generated ${gen}/changelog.Debian.gz)
  install(FILES ${gen}/changelog.Debian.gz DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)
endif()
install(FILES ${pkg}/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
add_custom_target(package_data ALL DEPENDS ${generated})

# CPack: one binary package, its dependencies from dpkg-shlibdeps, the font and the compiler by name.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME mathsynth)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "mathsynth maintainers <maintainers@users.noreply.mathsynth.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "OpenGL demos for the mathematics of image synthesis")
# The extended description (CPack indents each line by one space; "." is a blank line).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "One program per chapter of the course Mathematiques pour la synthese
d'images: homogeneous coordinates, transformations, projections, rotations
(Euler angles, axis-angle, quaternions), the illumination model and shading.
Each has sliders bound to its parameters, the live mathematics in a panel and
the lecture's steps as presets, in French and English.
.
The package also holds the students' exercises and their checker,
mathsynth-check, which copies the stubs into ~/mathsynth-exercises.")
set(CPACK_DEBIAN_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_RELEASE ${deb_release})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The UI font (not copied), GLM (exercise.hpp includes it), the GL drivers the programs load at run time
# (dlopen: dpkg-shlibdeps cannot see them), and bubblewrap for mathsynth-grade's sandbox.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libglm-dev, libgl1-mesa-dri, libegl-mesa0, bubblewrap")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "build-essential")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_FILE_NAME mathsynth)  # overridden by DEB-DEFAULT; also names the staging folder
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/package)
include(CPack)
