include(GoogleTest)

# unit: the course's formulas against GLM, Eigen and closed-form values.
add_executable(unit_tests
  unit/test_homogeneous.cpp
  unit/test_interpolation.cpp
  unit/test_lighting.cpp
  unit/test_rotations.cpp
  unit/test_projections.cpp
  unit/test_transforms.cpp
)
target_link_libraries(unit_tests PRIVATE mathsynth_math GTest::gtest_main Eigen3::Eigen)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit)
