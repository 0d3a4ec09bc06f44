// Runs a demo binary as a user would, for the render, cli and window tests.
#pragma once

#include <string>
#include <vector>

namespace ms::test {

struct ProcessResult {
    int exitCode = -1;      // -1: killed by a signal or timed out
    bool timedOut = false;
    std::string out, err;
};

// Runs argv[0] with the arguments, `extraEnv` ("NAME=value", "-NAME" to unset)
// applied on top of this environment and MATHSYNTH_GL_DEBUG=1 (so every demo a
// test runs has --gl-debug on: a GL error fails it); kills it after `timeoutSec`.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extraEnv = {},
                         int timeoutSec = 60);

// A fresh folder under the build tree's test output (never the current folder).
std::string outputDir(const std::string& name);

}  // namespace ms::test
