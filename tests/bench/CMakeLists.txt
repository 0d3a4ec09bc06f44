# The baselines of `./run bench`: one bare program per demo (see bare.hpp). They use the
# framework's GL loader, meshes, camera numbers and math, and nothing of its main loop or UI.
add_library(mathsynth_bare STATIC bare.cpp)
target_include_directories(mathsynth_bare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mathsynth_bare PUBLIC mathsynth)
target_compile_options(mathsynth_bare PRIVATE -Wall -Wextra)

foreach(demo homogeneous transforms projections rotations lighting shading)
  add_executable(bare_${demo} bare_${demo}.cpp)
  target_link_libraries(bare_${demo} PRIVATE mathsynth_bare)
  target_compile_options(bare_${demo} PRIVATE -Wall -Wextra)
endforeach()

# ./run bench's bad arguments (one line, exit 2); nothing is timed.
add_test(NAME cli.bench_arguments COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(cli.bench_arguments PROPERTIES LABELS cli TIMEOUT 60)
