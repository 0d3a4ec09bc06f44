# add_demo(NAME DIR): the one helper every demo uses.
#   demos/DIR/NAME.cpp + shaders/DIR/  ->  build/bin/NAME
# and registers its screenshot tests: every preset against tests/golden/DIR/
# on each headless backend, and egl against osmesa.
set(MATHSYNTH_DEMOS "" CACHE INTERNAL "")
function(add_demo name dir)
  # demos/DIR/NAME.cpp holds MATHSYNTH_DEMO; a demo split into one file per view has its other
  # files beside it (demos/04_rotations/*.cpp).
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/${dir}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE mathsynth)
  add_dependencies(${name} mathsynth_locale)  # its French catalog
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set(MATHSYNTH_DEMOS ${MATHSYNTH_DEMOS} "${name}:${dir}" CACHE INTERNAL "")
  if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
    mathsynth_register_demo_tests(${name} ${dir})
  endif()
endfunction()

# The tests every demo gets (called by add_demo): the command-line contract,
# a real window under Xvfb, the goldens on each headless backend, egl vs osmesa.
function(mathsynth_register_demo_tests name dir)
  set(golden ${PROJECT_SOURCE_DIR}/tests/golden/${dir})
  add_test(NAME cli.${name} COMMAND cli_test --demo $<TARGET_FILE:${name}>)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 300)
  add_test(NAME fuzz.params.${name} COMMAND fuzz_test --demo $<TARGET_FILE:${name}> --params)
  set_tests_properties(fuzz.params.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
  add_test(NAME window.${name} COMMAND window_test --demo $<TARGET_FILE:${name}>)
  # A GTEST_SKIP (no xvfb-run) shows as skipped, never as passed; `./run tests` then fails.
  set_tests_properties(window.${name} PROPERTIES LABELS window TIMEOUT 300 RESOURCE_LOCK xvfb
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  set(backends egl)
  if(MATHSYNTH_HAVE_OSMESA)
    list(APPEND backends osmesa)
  endif()
  foreach(backend IN LISTS backends)
    add_test(NAME golden.${name}.${backend}
             COMMAND golden_test --demo $<TARGET_FILE:${name}> --golden-dir ${golden} --backend ${backend})
    set_tests_properties(golden.${name}.${backend} PROPERTIES LABELS render TIMEOUT 600)
  endforeach()
  # French: a few presets (those tests/golden/DIR/fr/ holds), on egl.
  add_test(NAME golden.${name}.fr.egl
           COMMAND golden_test --demo $<TARGET_FILE:${name}> --golden-dir ${golden}/fr --backend egl --lang fr)
  set_tests_properties(golden.${name}.fr.egl PROPERTIES LABELS render TIMEOUT 600)
  if(MATHSYNTH_HAVE_OSMESA)
    add_test(NAME cross-backend.${name} COMMAND golden_test --demo $<TARGET_FILE:${name}> --golden-dir ${golden} --cross)
    set_tests_properties(cross-backend.${name} PROPERTIES LABELS render TIMEOUT 600)
  endif()
  # `cmake --build build --target goldens` (what `./run goldens` calls) regenerates them on egl.
  if(NOT TARGET goldens)
    add_custom_target(goldens)
  endif()
  add_custom_target(goldens-${name}
    COMMAND golden_test --demo $<TARGET_FILE:${name}> --golden-dir ${golden} --backend egl --update
    COMMAND golden_test --demo $<TARGET_FILE:${name}> --golden-dir ${golden}/fr --backend egl --lang fr --update
    DEPENDS ${name} golden_test USES_TERMINAL
    COMMENT "Regenerating tests/golden/${dir} on egl")
  add_dependencies(goldens goldens-${name})
endfunction()
