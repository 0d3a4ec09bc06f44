# The course's formulas, written out: no GL, no UI. Used by demos and unit tests.
add_library(mathsynth_math STATIC
  math/course.cpp
  math/homogeneous.cpp
  math/interpolation.cpp
  math/lighting.cpp
  math/rotations.cpp
  math/projections.cpp
  math/transforms.cpp
)
target_include_directories(mathsynth_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mathsynth_math PUBLIC PkgConfig::GLM)
target_compile_options(mathsynth_math PRIVATE -Wall -Wextra)

# The roots fixed at configure time (core/config.hpp), in one generated file: no -D flag carries a
# path, so a compile command is the same whatever the tree's place (one compiler cache for every checkout).
set(MATHSYNTH_BUILD_MATH_LIB
    ${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_STATIC_LIBRARY_PREFIX}mathsynth_math${CMAKE_STATIC_LIBRARY_SUFFIX})
configure_file(core/config.cpp.in ${MATHSYNTH_GENERATED_DIR}/config.cpp @ONLY)
add_library(mathsynth_config STATIC ${MATHSYNTH_GENERATED_DIR}/config.cpp)
target_include_directories(mathsynth_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_property(TARGET mathsynth_config PROPERTY POSITION_INDEPENDENT_CODE ON)

# The two languages (GNU gettext, part of glibc), and the bounded file reader whose errors
# speak them: no GL, no UI; used by everything that speaks or reads a file.
add_library(mathsynth_i18n STATIC core/language.cpp core/read_file.cpp
            $<IF:$<BOOL:${EMSCRIPTEN}>,core/catalog_mo.cpp,core/catalog_gettext.cpp>)
target_include_directories(mathsynth_i18n PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mathsynth_i18n PUBLIC mathsynth_config)
target_compile_options(mathsynth_i18n PRIVATE -Wall -Wextra)

# Colour as a reader sees it (contrast, colour-vision deficiencies) and the themes built on it:
# no GL, no UI; used by the framework and the unit tests.
add_library(mathsynth_theme STATIC core/colour.cpp core/theme.cpp)
target_include_directories(mathsynth_theme PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mathsynth_theme PUBLIC PkgConfig::GLM)
target_compile_options(mathsynth_theme PRIVATE -Wall -Wextra)

# The GL entry points: natively a loader generated from the system's GL/glcorearb.h at build
# time; in the browser emscripten's own WebGL 2 functions (gl/webgl/gl_functions.h).
if(EMSCRIPTEN)
  set(GL_GEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/gl/webgl)
  set(GL_LOADER_SOURCES gl/webgl/gl_loader.cpp gl/webgl/canvas_target.cpp)
else()
  # The GL loader, generated from the system's GL/glcorearb.h at build time.
  set(GL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(
    OUTPUT ${GL_GEN_DIR}/gl_functions.h ${GL_GEN_DIR}/gl_functions.cpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${GL_GEN_DIR}
    COMMAND ${CMAKE_COMMAND} -DHEADER=${MATHSYNTH_GLCOREARB} -DOUT_H=${GL_GEN_DIR}/gl_functions.h
            -DOUT_CPP=${GL_GEN_DIR}/gl_functions.cpp -P ${PROJECT_SOURCE_DIR}/cmake/GenerateGlLoader.cmake
    DEPENDS ${MATHSYNTH_GLCOREARB} ${PROJECT_SOURCE_DIR}/cmake/GenerateGlLoader.cmake
    COMMENT "Generating the GL loader from ${MATHSYNTH_GLCOREARB}")
  set(GL_LOADER_SOURCES gl/gl_loader.cpp gl/readback_depth.cpp ${GL_GEN_DIR}/gl_functions.cpp)
endif()

# The part of the framework with no ImGui, no window system and no file written: the demo's
# parameters, presets, record and report, the GL helpers and the meshes. Every host builds on
# it: the native framework below, and the browser's (web/, cmake/Web.cmake).
add_library(mathsynth_scene STATIC
  app/camera.cpp
  app/demo.cpp
  app/pane.cpp
  app/params.cpp
  app/param_text.cpp
  app/preset_file.cpp
  app/preset_step.cpp
  app/probe.cpp
  app/record.cpp
  app/report.cpp
  app/transitions.cpp
  core/json.cpp
  core/number.cpp
  geometry/bodies.cpp
  geometry/mesh_data.cpp
  geometry/soup.cpp
  gl/framebuffer.cpp
  gl/gizmos.cpp
  gl/gl.cpp
  gl/overlay.cpp
  gl/mesh.cpp
  gl/program.cpp
  gl/readback.cpp
  gl/state.cpp
  platform/context.cpp
  ui/label_layout.cpp
  ui/panel_cache.cpp
  ui/math_names.cpp
  ui/numbers.cpp
  ${GL_LOADER_SOURCES}
)
target_include_directories(mathsynth_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GL_GEN_DIR})
target_link_libraries(mathsynth_scene PUBLIC mathsynth_math mathsynth_theme mathsynth_i18n)
target_compile_definitions(mathsynth_scene PUBLIC MATHSYNTH_VERSION="${PROJECT_VERSION}")
target_compile_options(mathsynth_scene PRIVATE -Wall -Wextra)
if(EMSCRIPTEN)
  return()  # the rest is the native framework (ImGui, GLFW windows, EGL, OSMesa, recordings)
endif()

# Atomic, checked file writes (temporary file beside the target, fsync, rename): every writer's.
add_library(mathsynth_files STATIC core/atomic_file.cpp)
target_include_directories(mathsynth_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mathsynth_files PUBLIC mathsynth_i18n)
target_compile_options(mathsynth_files PRIVATE -Wall -Wextra)

# PNG I/O and the golden-image comparator: no GL, used by the framework and the tests.
add_library(mathsynth_image STATIC image/image.cpp)
target_include_directories(mathsynth_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mathsynth_image PUBLIC PkgConfig::STB mathsynth_i18n mathsynth_files)
target_compile_options(mathsynth_image PRIVATE -Wall -Wextra)

if(MATHSYNTH_HAVE_OSMESA)
  set(OSMESA_SOURCE platform/osmesa.cpp)
else()
  set(OSMESA_SOURCE platform/osmesa_missing.cpp)
endif()

# The framework every demo links: app, gl, platform, ui, geometry.
add_library(mathsynth STATIC
  app/chapter_switch.cpp
  app/chapters.cpp
  app/frame_step.cpp
  app/host.cpp
  app/input.cpp
  app/notices.cpp
  app/offscreen_loop.cpp
  app/options.cpp
  app/outputs.cpp
  app/panel.cpp
  app/record_panel.cpp
  app/param_widgets.cpp
  app/preset_save.cpp
  app/preset_steps.cpp
  app/run.cpp
  app/window_loop.cpp
  core/bench_table.cpp
  app/recorder.cpp
  app/shot_state.cpp
  gl/debug_output.cpp
  platform/egl.cpp
  platform/window_glfw.cpp
  ${OSMESA_SOURCE}
  ui/font_file.cpp
  ui/imgui_compat.cpp
  ui/imgui_gl3.cpp
  ui/plot.cpp
  ui/theme_style.cpp
  ui/ui_scale.cpp
  ui/ui_layer.cpp
  ui/widgets.cpp
)
target_include_directories(mathsynth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(mathsynth PRIVATE ${MATHSYNTH_GENERATED_DIR})  # chapters.inc
target_link_libraries(mathsynth PUBLIC mathsynth_scene mathsynth_image mathsynth_files
                      PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::EGL
                      Threads::Threads ${CMAKE_DL_LIBS})
if(MATHSYNTH_HAVE_OSMESA)
  target_link_libraries(mathsynth PUBLIC PkgConfig::OSMESA)
endif()
target_compile_definitions(mathsynth PUBLIC
  MATHSYNTH_HAVE_OSMESA=$<BOOL:${MATHSYNTH_HAVE_OSMESA}>)
set_source_files_properties(ui/imgui_gl3.cpp PROPERTIES
  COMPILE_DEFINITIONS "MATHSYNTH_IMGUI_GL3_SOURCE=\"${MATHSYNTH_IMGUI_GL3_SRC}\""
  INCLUDE_DIRECTORIES "/usr/include/imgui/backends")
target_compile_options(mathsynth PRIVATE -Wall -Wextra)
