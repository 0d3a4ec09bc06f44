# Every dependency is a Debian 12 or 13 package (Ubuntu 24.04 has the same ones; not tested) found
# through CMake or pkg-config.
# A missing one stops the configure step with one line naming the package and
# the command that installs it.
find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "pkg-config not found: install it with `sudo apt-get install pkg-config`")
endif()

function(mathsynth_require_pc prefix module debpkg)
  pkg_check_modules(${prefix} QUIET IMPORTED_TARGET GLOBAL ${module})
  if(NOT ${prefix}_FOUND)
    message(FATAL_ERROR "${module} not found: install it with `sudo apt-get install ${debpkg}`")
  endif()
endfunction()

mathsynth_require_pc(GLFW glfw3 libglfw3-dev)
mathsynth_require_pc(GLM glm libglm-dev)
mathsynth_require_pc(IMGUI imgui libimgui-dev)
mathsynth_require_pc(STB stb libstb-dev)
mathsynth_require_pc(EGL egl libegl-dev)

# OSMesa was removed from Mesa in 25.1: optional, built and tested when found.
# -DMATHSYNTH_WITH_OSMESA=OFF builds without it even where it is installed.
option(MATHSYNTH_WITH_OSMESA "Build the osmesa backend when OSMesa is found" ON)
if(MATHSYNTH_WITH_OSMESA)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET GLOBAL osmesa)
endif()
if(OSMESA_FOUND)
  set(MATHSYNTH_HAVE_OSMESA ON)
  message(STATUS "OSMesa ${OSMESA_VERSION}: the osmesa backend is built")
else()
  set(MATHSYNTH_HAVE_OSMESA OFF)
  message(STATUS "OSMesa not found (libosmesa6-dev): the osmesa backend is not built")
endif()

find_file(MATHSYNTH_GLCOREARB GL/glcorearb.h PATHS /usr/include)
if(NOT MATHSYNTH_GLCOREARB)
  message(FATAL_ERROR "GL/glcorearb.h not found: install it with `sudo apt-get install libgl-dev`")
endif()

# The ImGui OpenGL3 renderer is rebuilt from the source Debian ships, on our loader.
find_file(MATHSYNTH_IMGUI_GL3_SRC imgui_impl_opengl3.cpp
          PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH)
if(NOT MATHSYNTH_IMGUI_GL3_SRC)
  message(FATAL_ERROR "imgui_impl_opengl3.cpp not found: install it with `sudo apt-get install libimgui-dev`")
endif()

find_file(MATHSYNTH_FONT_FILE_FOUND DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
if(NOT MATHSYNTH_FONT_FILE_FOUND)
  message(FATAL_ERROR "DejaVuSans.ttf not found: install it with `sudo apt-get install fonts-dejavu-core`")
endif()

find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "GoogleTest not found: install it with `sudo apt-get install libgtest-dev`")
endif()
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen3 (test oracle) not found: install it with `sudo apt-get install libeigen3-dev`")
endif()
find_package(Threads REQUIRED)
