include(GoogleTest)

set(MATHSYNTH_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)

# unit: the course's formulas against GLM, Eigen and closed-form values.
add_executable(unit_tests
  unit/test_homogeneous.cpp
  unit/test_interpolation.cpp
  unit/test_soup.cpp
  unit/test_lighting.cpp
  unit/test_rotations.cpp
  unit/test_projections.cpp
  unit/test_transforms.cpp
  unit/test_image.cpp
  unit/test_params.cpp
  unit/test_language.cpp
  unit/test_number.cpp
  unit/test_font_file.cpp
  unit/test_json.cpp
  unit/test_transitions.cpp
  unit/test_preset_file.cpp
  unit/test_course.cpp
  unit/test_read_file.cpp
  unit/test_geom_notation.cpp
  unit/test_theme.cpp
  unit/test_label_layout.cpp
  unit/test_panel_cache.cpp
  unit/test_frame_readout.cpp
  unit/test_ui_scale.cpp
  unit/test_recorder.cpp
  unit/test_record.cpp
  unit/test_overlay.cpp
  unit/test_state.cpp
)
# demo_lighting: a real demo's declaration for the state builder's test (test_state.cpp).
target_link_libraries(unit_tests PRIVATE mathsynth mathsynth_test_support GTest::gtest_main Eigen3::Eigen demo_lighting)
add_dependencies(unit_tests mathsynth_locale)  # the French catalog the language tests read
gtest_discover_tests(unit_tests PROPERTIES LABELS unit)

# Support for tests that run demos as processes.
configure_file(support/test_config.cpp.in ${MATHSYNTH_GENERATED_DIR}/test_config.cpp @ONLY)
add_library(mathsynth_test_support STATIC support/process.cpp support/render_check.cpp support/font_mutants.cpp
            support/golden_regions.cpp
            support/json_read.cpp ${MATHSYNTH_GENERATED_DIR}/test_config.cpp)
target_include_directories(mathsynth_test_support PUBLIC support)
target_link_libraries(mathsynth_test_support PUBLIC mathsynth PkgConfig::GLM GTest::gtest)

# The golden policy's scene/panel split, on made-up images.
add_executable(golden_regions_tests unit/test_golden_regions.cpp)
target_link_libraries(golden_regions_tests PRIVATE mathsynth_test_support GTest::gtest_main)
gtest_discover_tests(golden_regions_tests PROPERTIES LABELS unit)

add_executable(golden_test render/golden_test.cpp)
target_link_libraries(golden_test PRIVATE mathsynth_test_support)

add_executable(cli_test cli/cli_test.cpp)
target_link_libraries(cli_test PRIVATE mathsynth_test_support)
target_compile_definitions(cli_test PRIVATE MATHSYNTH_HAVE_OSMESA=$<BOOL:${MATHSYNTH_HAVE_OSMESA}>)

add_executable(window_test window/window_test.cpp)
target_link_libraries(window_test PRIVATE mathsynth_test_support)

# The lecture hall: full screen, black screen, captions, chapter switch, in a
# 1920x1080 Xvfb driven by xdotool, the screen read back from the X server (libX11).
find_package(X11 REQUIRED)
add_executable(lecture_hall_test window/lecture_hall_test.cpp)
target_link_libraries(lecture_hall_test PRIVATE mathsynth_test_support X11::X11)
add_test(NAME window.lecture_hall
         COMMAND xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" $<TARGET_FILE:lecture_hall_test>
                 --bin-dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(window.lecture_hall PROPERTIES LABELS window TIMEOUT 600 RESOURCE_LOCK xvfb
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The docs: each chapter page in both languages against the slides' formulas listed
# by hand (tests/docs/slide_formulas.txt); and the glossary's symbols (README.md) in the panels'
# text, per language (notation.*: the demos run offscreen, their --report's panel_text read).
add_library(mathsynth_docs_text STATIC docs/docs_text.cpp)
target_link_libraries(mathsynth_docs_text PUBLIC mathsynth)
add_executable(docs_tests docs/docs_test.cpp)
target_link_libraries(docs_tests PRIVATE mathsynth_docs_text GTest::gtest_main)
gtest_discover_tests(docs_tests TEST_PREFIX docs. PROPERTIES LABELS "unit;docs")
add_executable(notation_tests docs/notation_test.cpp)
target_link_libraries(notation_tests PRIVATE mathsynth_docs_text mathsynth_test_support GTest::gtest_main)
add_dependencies(notation_tests homogeneous transforms projections rotations lighting shading)
gtest_discover_tests(notation_tests TEST_PREFIX notation. PROPERTIES LABELS "render;docs" TIMEOUT 120)

# Analytic render tests: pixels probed against the C++ formulas. One file per demo.
add_executable(render_tests
  render/test_homogeneous_render.cpp
  render/test_transforms_render.cpp
  render/test_projections_render.cpp
  render/test_rotations_render.cpp
  render/test_lighting_render.cpp
  render/test_shading_render.cpp
  render/test_report.cpp
  render/test_lecture_render.cpp
  render/test_probe.cpp
  render/test_exercise_views.cpp
  render/test_theme_render.cpp
  render/test_ui_scale_render.cpp
)
target_link_libraries(render_tests PRIVATE mathsynth_test_support mathsynth GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE MATHSYNTH_HAVE_OSMESA=$<BOOL:${MATHSYNTH_HAVE_OSMESA}>)
gtest_discover_tests(render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 30)
add_subdirectory(bench)

# i18n: po/fr.po complete against a fresh extraction from the sources; every displayed
# string (English and French) within the UI font's loaded glyphs.
find_program(MATHSYNTH_MSGATTRIB msgattrib)
add_test(NAME i18n.catalog
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${MATHSYNTH_TEST_OUTPUT_DIR}/i18n
                 -DXGETTEXT=${MATHSYNTH_XGETTEXT} -DMSGMERGE=${MATHSYNTH_MSGMERGE} -DMSGATTRIB=${MATHSYNTH_MSGATTRIB}
                 -DMSGFMT=${MATHSYNTH_MSGFMT} "-DKEYWORDS=${MATHSYNTH_XGETTEXT_KEYWORDS}"
                 "-DSOURCES=${MATHSYNTH_I18N_SOURCES}"
                 "-DSHELL_KEYWORDS=${MATHSYNTH_XGETTEXT_SHELL}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/i18n/check_catalog.cmake)
set_tests_properties(i18n.catalog PROPERTIES LABELS "unit;i18n")

# Deliberate bugs (tests/mutations/*.patch): each still applies to the tree. Killing them
# all is `./run mutations`, a maintainer's command (it rebuilds and runs tests per patch).
add_test(NAME mutations.apply COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutations/check_apply.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(mutations.apply PROPERTIES LABELS unit TIMEOUT 60)

# --gl-debug on every backend (the window one under Xvfb).
add_executable(gl_debug_test gl/gl_debug_test.cpp)
target_link_libraries(gl_debug_test PRIVATE mathsynth GTest::gtest)
add_test(NAME gl-debug.egl COMMAND gl_debug_test --backend egl)
set_tests_properties(gl-debug.egl PROPERTIES LABELS render)
if(MATHSYNTH_HAVE_OSMESA)
  add_test(NAME gl-debug.osmesa COMMAND gl_debug_test --backend osmesa)
  set_tests_properties(gl-debug.osmesa PROPERTIES LABELS render)
endif()
# -noreset: each test opens and closes its own display connection, and an Xvfb whose last client
# left regenerates itself; a connection made meanwhile is refused ("Failed to open display").
add_test(NAME gl-debug.window COMMAND xvfb-run -a -s "-noreset" $<TARGET_FILE:gl_debug_test> --backend window)
set_tests_properties(gl-debug.window PROPERTIES LABELS window RESOURCE_LOCK xvfb)

# Fuzz: corrupted fonts through a demo (once), and every demo's parameters (cmake/AddDemo.cmake).
add_executable(fuzz_test fuzz/fuzz_test.cpp)
target_link_libraries(fuzz_test PRIVATE mathsynth_test_support)
add_test(NAME fuzz.font COMMAND fuzz_test --demo $<TARGET_FILE:homogeneous> --font ${MATHSYNTH_FONT_FILE})
set_tests_properties(fuzz.font PROPERTIES LABELS fuzz TIMEOUT 600)
add_test(NAME fuzz.flags COMMAND fuzz_test --demo $<TARGET_FILE:homogeneous> --flags)
set_tests_properties(fuzz.flags PROPERTIES LABELS fuzz TIMEOUT 600)
add_test(NAME fuzz.inputs COMMAND fuzz_test --demo $<TARGET_FILE:homogeneous> --inputs)
set_tests_properties(fuzz.inputs PROPERTIES LABELS fuzz TIMEOUT 600)

# The sanitizer run's LD_PRELOAD shim (tests/sanitize/keep_loaded.c): itself not instrumented.
if(MATHSYNTH_SANITIZE)
  add_library(keep_loaded SHARED sanitize/keep_loaded.c)
  target_compile_options(keep_loaded PRIVATE -fno-sanitize=all)
  target_link_options(keep_loaded PRIVATE -fno-sanitize=all)
  set_target_properties(keep_loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endif()

# The exercises' self-checks: every exercise against its reference, its stub and
# its known mistakes; the checker run as a student runs it (compile error, crash, endless loop).
add_executable(exercise_tests unit/test_exercises.cpp)
target_link_libraries(exercise_tests PRIVATE mathsynth_exercises mathsynth_test_support GTest::gtest_main)
add_dependencies(exercise_tests exercise_check)
gtest_discover_tests(exercise_tests PROPERTIES LABELS unit TIMEOUT 900)

# The lecture-hall features offscreen (--record, --from, --presets), on one demo.
add_executable(lecture_test cli/lecture_test.cpp)
target_link_libraries(lecture_test PRIVATE mathsynth_test_support)
add_test(NAME lecture.offscreen COMMAND lecture_test --demo $<TARGET_FILE:rotations> --other $<TARGET_FILE:homogeneous>)
set_tests_properties(lecture.offscreen PROPERTIES LABELS cli TIMEOUT 300)

# The files a run leaves: nothing unnamed destroyed, a full disk an error with its cause.
add_executable(files_test cli/files_test.cpp)
target_link_libraries(files_test PRIVATE mathsynth_test_support)
add_test(NAME cli.files COMMAND files_test --demo $<TARGET_FILE:homogeneous> --probe-demo $<TARGET_FILE:lighting>)
set_tests_properties(cli.files PROPERTIES LABELS cli TIMEOUT 300)

# ...and in a window under Xvfb, keys sent with xdotool (animated steps, Ctrl+S).
add_executable(lecture_window_test window/lecture_window_test.cpp)
target_link_libraries(lecture_window_test PRIVATE mathsynth_test_support)
add_test(NAME window.lecture COMMAND lecture_window_test --demo $<TARGET_FILE:homogeneous>)
set_tests_properties(window.lecture PROPERTIES LABELS window TIMEOUT 300 RESOURCE_LOCK xvfb
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# ./run grade: a synthetic class's CSV cell by cell, and the sandbox (a student
# writing outside it leaves no file). Needs bubblewrap (./run's package list).
add_executable(grade_test cli/grade_test.cpp)
target_link_libraries(grade_test PRIVATE mathsynth_exercises mathsynth_test_support GTest::gtest_main)
add_dependencies(grade_test exercise_grade exercise_check)
gtest_discover_tests(grade_test PROPERTIES LABELS cli TIMEOUT 300)

# The host (build/bin/mathsynth --chapter ID): the six chapters in one process and GL context,
# offscreen; each picture after a switch against the standalone program's, the switch timed,
# no GL object or memory leaked over 50 switches, a failing chapter survived.
add_executable(host_test render/host_test.cpp)
target_link_libraries(host_test PRIVATE mathsynth_test_support GTest::gtest)
gtest_discover_tests(host_test
                     EXTRA_ARGS --host $<TARGET_FILE:mathsynth_chooser> --bin-dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                     TEST_PREFIX render. PROPERTIES LABELS render TIMEOUT 300 DISCOVERY_TIMEOUT 30)
add_dependencies(host_test mathsynth_chooser)

# The browser edition (./run web --build writes build-web/site/): every shader of the project
# compiled as GLSL ES 3.00 in headless Chromium (tests/web/shaders.mjs). Skipped (exit 2) while
# the site or web/node_modules (puppeteer-core) is not there.
find_program(MATHSYNTH_NODE node)
if(MATHSYNTH_NODE)
  add_test(NAME web.shaders COMMAND ${MATHSYNTH_NODE} ${PROJECT_SOURCE_DIR}/tests/web/shaders.mjs ${PROJECT_SOURCE_DIR}/build-web/site)
  set_tests_properties(web.shaders PROPERTIES LABELS web TIMEOUT 180 SKIP_RETURN_CODE 2)
endif()
