// Where the running program finds its data (CONVENTIONS: never the current folder), each root
// overridable at run time by its flag or environment variable where the code reads it.
//
// Two layouts, told apart from the running program's own path (/proc/self/exe):
//   - the build tree: build/bin/PROGRAM uses the roots fixed at configure time (the source tree's
//     shaders/ and exercises/, build/locale, the font found at configure time), as `./run` does;
//   - an installed copy (`cmake --install`, the Debian package): PREFIX/bin/PROGRAM finds
//     everything relative to itself, PREFIX/share/mathsynth/..., PREFIX/share/locale, PREFIX/include/mathsynth,
//     PREFIX/LIBDIR/mathsynth, and the user's files under $HOME: it never reads the source tree.
// The configure-time strings live in one generated file (build/generated/config.cpp, from
// common/core/config.cpp.in) rather than in -D flags on every target: a compile command then does
// not depend on where the tree or the build folder is, so two checkouts share one compiler cache.
#pragma once

#include <string>
#include <vector>

namespace ms::config {
extern const char* const kSourceDir;  // the source tree, for the tests (they run from the build tree only)

// True when the running program is an installed copy (PREFIX/bin beside PREFIX/share/mathsynth).
bool installed();
const char* shaderDir();          // shaders/ | PREFIX/share/mathsynth/shaders
const char* demoDir();            // demos/ | PREFIX/share/mathsynth/demos: NN_topic/presets.ini
const char* localeDir();          // build/locale | PREFIX/share/locale (fr/LC_MESSAGES/mathsynth.mo)
const char*
ownLocaleDir();  // build/locale/runtime | PREFIX/LIBDIR/mathsynth/locale (mathsynth.utf8, core/language.cpp)
const char* fontFile();           // the UI font: found at configure time (fonts-dejavu-core's file when installed)
const char* stubsDir();           // exercises/ | PREFIX/share/mathsynth/exercises: the pristine stubs
const char* defaultWorkFolder();  // my-exercises/ in the tree | ~/mathsynth-exercises
const char* exerciseLibDir();     // build/exercises | ~/.cache/mathsynth/exercises: the compiled exercises
const char* exerciseCheckBin();   // build/bin/exercise_check | PREFIX/bin/mathsynth-check
const char* exerciseMathLib();    // the course's math library the student's code links
const char* thumbnailDir();       // build/thumbnails | ~/.cache/mathsynth/thumbnails: the chooser's pictures
// `text` (a usage) with the installed programs' names when installed: ./run check -> mathsynth-check,
// ./run grade -> mathsynth-grade, my-exercises/ -> ~/mathsynth-exercises/; unchanged in the build tree.
std::string withInstalledNames(std::string text);
// The -I folders the student's code compiles with (exercise.hpp, exercise/todo.hpp, math/*.hpp).
const std::vector<std::string>& exerciseIncludeDirs();
}  // namespace ms::config

#define MATHSYNTH_SHADER_DIR (::ms::config::shaderDir())
#define MATHSYNTH_DEMO_DIR (::ms::config::demoDir())
#define MATHSYNTH_LOCALE_DIR (::ms::config::localeDir())
#define MATHSYNTH_FONT_FILE (::ms::config::fontFile())
#define MATHSYNTH_SOURCE_DIR (::ms::config::kSourceDir)
#define MATHSYNTH_EXERCISE_LIB_DIR (::ms::config::exerciseLibDir())
#define MATHSYNTH_EXERCISE_CHECK_BIN (::ms::config::exerciseCheckBin())
