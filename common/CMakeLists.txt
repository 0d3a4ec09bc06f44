# The course's formulas, written out: no GL, no UI. Used by demos and unit tests.
add_library(mathsynth_math STATIC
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
