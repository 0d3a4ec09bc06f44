// The tests' folders, fixed at configure time in one generated file (build/generated/test_config.cpp,
// from tests/support/test_config.cpp.in), beside the framework's roots (core/config.hpp): no -D
// flag carries a path, so the tests' compile commands do not depend on where the tree is.
#pragma once

#include "core/config.hpp"

namespace ms::test::config {
extern const char* const kOutputDir;         // build/test-output: every test's scratch files
extern const char* const kBinDir;            // build/bin: the demos under test
extern const char* const kGoldenDir;         // tests/golden
extern const char* const kExerciseCheck;     // build/bin/exercise_check
}  // namespace ms::test::config

#define MATHSYNTH_TEST_OUTPUT_DIR (::ms::test::config::kOutputDir)
#define MATHSYNTH_BIN_DIR (::ms::test::config::kBinDir)
#define MATHSYNTH_GOLDEN_DIR (::ms::test::config::kGoldenDir)
#define MATHSYNTH_EXERCISE_CHECK (::ms::test::config::kExerciseCheck)
