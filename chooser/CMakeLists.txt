# build/bin/mathsynth: the chooser window `./run` opens when there is a display and no demo name.
# Its pictures are rendered by the demos themselves, in its language and at its cards' size on screen,
# into the build tree (thumbnails/ID.LANG.WxH.KEY.png, KEY the demo binary's content).
add_executable(mathsynth_chooser chooser.cpp)
set_target_properties(mathsynth_chooser PROPERTIES OUTPUT_NAME mathsynth)
target_link_libraries(mathsynth_chooser PRIVATE mathsynth)
target_compile_options(mathsynth_chooser PRIVATE -Wall -Wextra)
target_compile_definitions(mathsynth_chooser PRIVATE MATHSYNTH_THUMBNAIL_DIR="${CMAKE_BINARY_DIR}/thumbnails")
foreach(entry IN LISTS MATHSYNTH_DEMOS)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  add_dependencies(mathsynth_chooser ${name})  # it opens them, and they draw its pictures
endforeach()
