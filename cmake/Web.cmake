# The browser edition (emcmake cmake -S . -B build-web; ./run web): Debian's emscripten builds
# the framework's scene part (common/CMakeLists.txt: mathsynth_scene, no ImGui, no window system,
# no file written), the browser backend (common/platform/browser.cpp), the web host
# (common/web/) and every demo whose sources need no ImGui into one module,
# build-web/site/mathsynth.{js,wasm,data}, beside the pages of web/site/. Nothing is downloaded:
# WebGL 2 and the HTML5 API are emscripten's own libraries; GLM is Debian's header package.

# Headers from Debian's packages, seen through a folder of their own: /usr/include itself would
# put glibc's headers before emscripten's libc.
set(MATHSYNTH_WEB_INCLUDE ${CMAKE_BINARY_DIR}/system-include)
file(MAKE_DIRECTORY ${MATHSYNTH_WEB_INCLUDE})
if(NOT EXISTS /usr/include/glm/glm.hpp)
  message(FATAL_ERROR "GLM not found: install it with `sudo apt-get install libglm-dev`")
endif()
file(CREATE_LINK /usr/include/glm ${MATHSYNTH_WEB_INCLUDE}/glm SYMBOLIC)
add_library(PkgConfig::GLM INTERFACE IMPORTED GLOBAL)
target_include_directories(PkgConfig::GLM SYSTEM INTERFACE ${MATHSYNTH_WEB_INCLUDE})

# C++ exceptions carry every error (one line each) up to the JS API: caught, not aborted.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

# The roots inside the module's file system (the embedded data, below).
set(MATHSYNTH_SHADER_DIR /shaders)
set(MATHSYNTH_DEMO_DIR /demos)
set(MATHSYNTH_LOCALE_DIR /locale)
set(MATHSYNTH_FONT_FILE "")
set(MATHSYNTH_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
include(GNUInstallDirs)
add_subdirectory(common)
# The French catalogue, compiled by po/ into the build tree, embedded as /locale.
set(MATHSYNTH_LOCALE_DIR ${CMAKE_BINARY_DIR}/locale)
add_subdirectory(po)
set(MATHSYNTH_WEB_SITE ${CMAKE_BINARY_DIR}/site)

# add_demo(NAME DIR), the web's: a demo comes in when none of its sources includes imgui.h (it
# declares its panel as a record, app/record.hpp), and stays out, with a note, until then.
set(MATHSYNTH_WEB_DEMOS "" CACHE INTERNAL "")
set(MATHSYNTH_WEB_LEFT_OUT "" CACHE INTERNAL "")
function(add_demo name dir)
  # projections' probe reads its depth (gl/webgl/canvas_target.cpp; web/tests: equal to native
  # --probe) and rotations' link reopens its state (Params::changedSincePreset), but their canvases
  # fail the browser rule against their goldens yet: projections' overlay ring and horizon as the page
  # draws them (0.137 % of the pixels, clusters up to 34 px), rotations' label "u, θ = …" placed 7 px
  # left of ImGui's (a 621 px cluster): both stay out until the page draws them as ImGui does.
  if(name STREQUAL "projections" OR name STREQUAL "rotations")
    message(STATUS "web: ${name} left out (its canvas against its golden, docs/web.md)")
    set(MATHSYNTH_WEB_LEFT_OUT ${MATHSYNTH_WEB_LEFT_OUT} ${name} CACHE INTERNAL "")
    return()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/${dir}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/${dir}/*.hpp)
  foreach(file IN LISTS sources headers)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})  # a conversion re-runs the check
    file(READ ${file} text)
    if(text MATCHES "#include[ \t]*<imgui.h>")
      message(STATUS "web: ${name} left out (${file} includes imgui.h)")
      set(MATHSYNTH_WEB_LEFT_OUT ${MATHSYNTH_WEB_LEFT_OUT} ${name} CACHE INTERNAL "")
      return()
    endif()
  endforeach()
  mathsynth_demo_class(${name} ${dir} class)
  add_library(demo_${name} OBJECT ${sources})
  target_link_libraries(demo_${name} PUBLIC mathsynth_scene)
  target_compile_options(demo_${name} PRIVATE -Wall -Wextra)
  set(MATHSYNTH_WEB_DEMOS ${MATHSYNTH_WEB_DEMOS} "${name}:${dir}:${class}" CACHE INTERNAL "")
endfunction()

# The module: the web host, the browser backend and every web demo's objects; its data (the
# shaders, the demos' presets files and the French catalogue, 250 KB) are embedded in the wasm
# (--embed-file), not preloaded as a mathsynth.data beside it: emscripten 3.1.69's loader (Debian
# 13) streams that file with fetch() and a body reader, and Debian 13's Chromium 156 then reports
# the finished request as cancelled (net::ERR_ABORTED in the console, on a page that works);
# 3.1.6's (Debian 12) used an XHR. One file fewer to fetch, with either emscripten.
function(mathsynth_web_module)
  set(decls "")
  set(rows "")
  set(objects "")
  set(embed "")
  set(ids "")
  foreach(entry IN LISTS MATHSYNTH_WEB_DEMOS)
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 dir)
    list(GET parts 2 class)
    string(APPEND decls "ms::DemoEntry mathsynthDemo_${class}();\n")
    string(APPEND rows "    mathsynthDemo_${class}(), \\\n")
    list(APPEND objects $<TARGET_OBJECTS:demo_${name}>)
    list(APPEND embed "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/demos/${dir}/presets.ini@/demos/${dir}/presets.ini")
    list(APPEND ids ${name})
  endforeach()
  write_if_changed(${MATHSYNTH_GENERATED_DIR}/web_demos.inc
    "// Generated by cmake/Web.cmake from add_demo's list (the demos with no ImGui): do not edit.\n${decls}#define MATHSYNTH_WEB_ENTRIES \\\n${rows}\n")
  add_executable(mathsynth_web common/web/exports.cpp common/web/session.cpp common/web/shader_check.cpp
                 common/platform/browser.cpp ${objects})
  target_include_directories(mathsynth_web PRIVATE ${PROJECT_SOURCE_DIR}/common ${MATHSYNTH_GENERATED_DIR})
  target_link_libraries(mathsynth_web PRIVATE mathsynth_scene)
  target_compile_options(mathsynth_web PRIVATE -Wall -Wextra)
  set(exports _ms_init _ms_chapters _ms_language _ms_open _ms_error _ms_close _ms_state _ms_set _ms_apply _ms_preset
              _ms_step _ms_reset _ms_click _ms_orbit _ms_zoom _ms_resize _ms_frame _ms_check_shaders _malloc _free)
  string(REPLACE ";" "," exports "${exports}")
  target_link_options(mathsynth_web PRIVATE
    -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createMathsynth
    -sEXPORTED_FUNCTIONS=${exports} -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString
    "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/shaders@/shaders"
    "SHELL:--embed-file ${CMAKE_BINARY_DIR}/locale/fr/LC_MESSAGES/mathsynth.mo@/locale/fr/LC_MESSAGES/mathsynth.mo"
    ${embed})
  set_target_properties(mathsynth_web PROPERTIES OUTPUT_NAME mathsynth SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${MATHSYNTH_WEB_SITE})
  add_dependencies(mathsynth_web mathsynth_locale)
  # Relinked when the data change (the embedded files are read at link time).
  file(GLOB_RECURSE data CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/* ${PROJECT_SOURCE_DIR}/demos/*/presets.ini)
  set_property(TARGET mathsynth_web APPEND PROPERTY LINK_DEPENDS ${data} ${CMAKE_BINARY_DIR}/locale/fr/LC_MESSAGES/mathsynth.mo)
  # The site: web/site/ copied beside the module (cmake/WebSite.cmake; every file local).
  # The ids comma-separated: a ";" list would reach the script as several arguments (VERBATIM).
  string(REPLACE ";" "," id_text "${ids}")
  add_custom_target(site ALL
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DSITE=${MATHSYNTH_WEB_SITE} -DCHAPTERS=${id_text}
            -P ${PROJECT_SOURCE_DIR}/cmake/WebSite.cmake
    DEPENDS mathsynth_web VERBATIM
    COMMENT "Assembling the site in ${MATHSYNTH_WEB_SITE}")
  string(REPLACE ";" ", " shown "${ids}")
  message(STATUS "web: chapters built: ${shown}")
endfunction()
