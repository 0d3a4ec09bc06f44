// The two kinds of failure every room of the framework reports: one line, then a non-zero
// exit (runDemo turns them into exit codes). A core header: any folder may include it.
#pragma once

#include <stdexcept>
#include <string>

namespace ms {

// Bad command line, bad parameter value: exit status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Anything that went wrong while running (no display, no GL 3.3, shader error...): exit status 1.
struct RuntimeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace ms
