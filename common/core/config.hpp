// The absolute roots fixed at configure time (CONVENTIONS: never the current folder), each one
// overridable at run time by its flag or environment variable where the code reads it.
//
// They live in one generated file (build/generated/config.cpp, from common/core/config.cpp.in)
// rather than in -D flags on every target: a compile command then does not depend on where the
// tree or the build folder is, so two checkouts share one compiler cache, and moving the build
// recompiles one file.
#pragma once

namespace ms::config {
extern const char* const kShaderDir;        // shaders/ of the source tree
extern const char* const kDemoDir;          // demos/ of the source tree: NN_topic/presets.ini
extern const char* const kLocaleDir;        // build/locale: fr/LC_MESSAGES/mathsynth.mo
extern const char* const kFontFile;         // the UI font found at configure time
extern const char* const kSourceDir;        // the source tree (the exercises' stubs and headers)
extern const char* const kExerciseLibDir;   // build/exercises
extern const char* const kExerciseCheckBin; // build/bin/exercise_check
}  // namespace ms::config

#define MATHSYNTH_SHADER_DIR (::ms::config::kShaderDir)
#define MATHSYNTH_DEMO_DIR (::ms::config::kDemoDir)
#define MATHSYNTH_LOCALE_DIR (::ms::config::kLocaleDir)
#define MATHSYNTH_FONT_FILE (::ms::config::kFontFile)
#define MATHSYNTH_SOURCE_DIR (::ms::config::kSourceDir)
#define MATHSYNTH_EXERCISE_LIB_DIR (::ms::config::kExerciseLibDir)
#define MATHSYNTH_EXERCISE_CHECK_BIN (::ms::config::kExerciseCheckBin)
