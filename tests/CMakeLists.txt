include(GoogleTest)

set(MATHSYNTH_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)

# unit: the course's formulas against GLM, Eigen and closed-form values.
add_executable(unit_tests
  unit/test_homogeneous.cpp
  unit/test_interpolation.cpp
  unit/test_lighting.cpp
  unit/test_rotations.cpp
  unit/test_projections.cpp
  unit/test_transforms.cpp
  unit/test_image.cpp
  unit/test_params.cpp
)
target_link_libraries(unit_tests PRIVATE mathsynth GTest::gtest_main Eigen3::Eigen)
target_compile_definitions(unit_tests PRIVATE MATHSYNTH_TEST_OUTPUT_DIR="${MATHSYNTH_TEST_OUTPUT_DIR}"
                           MATHSYNTH_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(unit_tests PROPERTIES LABELS unit)

# Support for tests that run demos as processes.
add_library(mathsynth_test_support STATIC support/process.cpp support/render_check.cpp support/golden_regions.cpp)
target_include_directories(mathsynth_test_support PUBLIC support)
target_link_libraries(mathsynth_test_support PUBLIC mathsynth PkgConfig::GLM GTest::gtest)
target_compile_definitions(mathsynth_test_support PUBLIC MATHSYNTH_TEST_OUTPUT_DIR="${MATHSYNTH_TEST_OUTPUT_DIR}")

# The golden policy's scene/panel split, on made-up images.
add_executable(golden_regions_tests unit/test_golden_regions.cpp)
target_link_libraries(golden_regions_tests PRIVATE mathsynth_test_support GTest::gtest_main)
gtest_discover_tests(golden_regions_tests PROPERTIES LABELS unit)

add_executable(golden_test render/golden_test.cpp)
target_link_libraries(golden_test PRIVATE mathsynth_test_support)

add_executable(cli_test cli/cli_test.cpp)
target_link_libraries(cli_test PRIVATE mathsynth_test_support)
target_compile_definitions(cli_test PRIVATE MATHSYNTH_HAVE_OSMESA=$<BOOL:${MATHSYNTH_HAVE_OSMESA}>
                           MATHSYNTH_SHADER_DIR="${MATHSYNTH_SHADER_DIR}")

add_executable(window_test window/window_test.cpp)
target_link_libraries(window_test PRIVATE mathsynth_test_support)

# Analytic render tests: pixels probed against the C++ formulas. One file per demo.
add_executable(render_tests
  render/test_homogeneous_render.cpp
  render/test_transforms_render.cpp
  render/test_projections_render.cpp
  render/test_rotations_render.cpp
  render/test_lighting_render.cpp
  render/test_shading_render.cpp
)
target_link_libraries(render_tests PRIVATE mathsynth_test_support mathsynth GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE MATHSYNTH_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           MATHSYNTH_HAVE_OSMESA=$<BOOL:${MATHSYNTH_HAVE_OSMESA}>)
gtest_discover_tests(render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 30)

# Deliberate bugs (tests/mutations/*.patch): each still applies to the tree. Killing them
# all is `./run mutations`, a maintainer's command (it rebuilds and runs tests per patch).
add_test(NAME mutations.apply COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutations/check_apply.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(mutations.apply PROPERTIES LABELS unit TIMEOUT 60)
