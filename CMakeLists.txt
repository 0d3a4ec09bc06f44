cmake_minimum_required(VERSION 3.20)
project(mathsynth VERSION 0.1.0 DESCRIPTION "OpenGL demos for the mathematics of image synthesis"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(cmake/WriteIfChanged.cmake)
include(cmake/DemoClass.cmake)

# The browser edition (`emcmake cmake -S . -B build-web`, what `./run web` does): the same demos
# and framework, built by emscripten into one WebAssembly module and a static site. Web.cmake
# sets it up and gives its add_demo; the native set-up below is skipped.
if(EMSCRIPTEN)
  include(cmake/Web.cmake)
else()
  # GCC 12 warns falsely on `"literal" + std::string` at -O2 (GCC bug 105329): silence that one warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-restrict)
  endif()
  # Debian's link-time hardening (relocations read-only and bound at start), as its packages have it.
  add_link_options(-Wl,-z,relro -Wl,-z,now)

  include(cmake/Dependencies.cmake)
  include(GNUInstallDirs)  # the installed layout (cmake --install, ./run package): core/config.hpp

  # `./run sanitize` builds into build-sanitize/ with this on: AddressSanitizer and
  # UndefinedBehaviorSanitizer over our code (the framework, the demos, the tests).
  option(MATHSYNTH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
  if(MATHSYNTH_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  endif()

  # Absolute roots fixed at configure time (CONVENTIONS: never the current folder).
  set(MATHSYNTH_SHADER_DIR "${CMAKE_SOURCE_DIR}/shaders" CACHE PATH "Default shader root")
  # Each demo's own presets, demos/NN_topic/presets.ini: data read at startup, like the shaders.
  set(MATHSYNTH_DEMO_DIR "${CMAKE_SOURCE_DIR}/demos" CACHE PATH "Default root of the demos' presets files")
  set(MATHSYNTH_FONT_FILE "${MATHSYNTH_FONT_FILE_FOUND}" CACHE FILEPATH "UI font (TTF with Greek glyphs)")
  # The compiled translations (po/fr.po -> LOCALE_DIR/fr/LC_MESSAGES/mathsynth.mo).
  set(MATHSYNTH_LOCALE_DIR "${CMAKE_BINARY_DIR}/locale" CACHE PATH "Default root of the compiled translations")

  # Sources written at configure time (the chapter table: cmake/Chapters.cmake).
  set(MATHSYNTH_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
  add_subdirectory(common)
  add_subdirectory(po)
  add_subdirectory(exercises)

  include(cmake/AddDemo.cmake)

  enable_testing()
  add_subdirectory(tests)
endif()

# The demos, one line each, in course order.
add_demo(homogeneous 01_homogeneous)
add_demo(transforms 02_transforms)
add_demo(projections 03_projections)
add_demo(rotations 04_rotations)
add_demo(lighting 05_lighting)
add_demo(shading 06_shading)
if(EMSCRIPTEN)
  mathsynth_web_module()  # the chapters that build for the web, in one module, and the site
  return()
endif()

# Their table, for the chapter menu, Ctrl+PageUp/PageDown and the chooser (build/bin/mathsynth).
include(cmake/Chapters.cmake)
add_subdirectory(chooser)

# cmake --install (FHS) and ./run package (a .deb): cmake/Install.cmake, docs/packaging.md.
include(cmake/Install.cmake)
