# Student exercises: the checks' framework (common/exercise), every exercise's check
# (exercises/checks), the checker `exercise_check` behind ./run check, and the self-checks.
# The student's own code is not built here: the checker compiles each exercise file into its own
# shared object under build/exercises/ (so a compile error in one leaves the others checkable),
# linked with the course's math library (hence position-independent code there).
set_property(TARGET mathsynth_math PROPERTY POSITION_INDEPENDENT_CODE ON)
set(MATHSYNTH_EXERCISE_LIB_DIR ${CMAKE_BINARY_DIR}/exercises)

# The checks' framework and every exercise's check are part of the framework library: the demos'
# exercise panel (common/exercise/session) reads the same registry as the checker.
file(GLOB MATHSYNTH_EXERCISE_CHECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/checks/*.cpp)
target_sources(mathsynth PRIVATE
  ${PROJECT_SOURCE_DIR}/common/exercise/checks.cpp
  ${PROJECT_SOURCE_DIR}/common/exercise/glsl_image.cpp
  ${PROJECT_SOURCE_DIR}/common/exercise/runner.cpp
  ${PROJECT_SOURCE_DIR}/common/exercise/session.cpp
  ${MATHSYNTH_EXERCISE_CHECKS}
)
add_library(mathsynth_exercises INTERFACE)
target_link_libraries(mathsynth_exercises INTERFACE mathsynth)

add_executable(exercise_check checker.cpp)
target_link_libraries(exercise_check PRIVATE mathsynth)
target_compile_options(exercise_check PRIVATE -Wall -Wextra)
get_target_property(glm_includes PkgConfig::GLM INTERFACE_INCLUDE_DIRECTORIES)
set(glm_flags "")
foreach(dir IN LISTS glm_includes)
  if(dir)
    string(APPEND glm_flags " -I${dir}")
  endif()
endforeach()
target_compile_definitions(exercise_check PRIVATE
  MATHSYNTH_EXERCISE_CXX="${CMAKE_CXX_COMPILER}"
  MATHSYNTH_EXERCISE_FLAGS="${glm_flags}")
add_dependencies(exercise_check mathsynth_math)  # the library students link (core/config.hpp: exerciseMathLib)
add_dependencies(exercise_check mathsynth_locale)

# The teacher's class table (./run grade): every student's folder checked by exercise_check,
# one exercise at a time, inside bubblewrap.
add_executable(exercise_grade grade.cpp grade_report.cpp)
target_link_libraries(exercise_grade PRIVATE mathsynth)
target_compile_options(exercise_grade PRIVATE -Wall -Wextra)
add_dependencies(exercise_grade exercise_check mathsynth_locale)
