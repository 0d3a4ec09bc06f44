// "À faire / to do": what an untouched exercise stub throws (its TODO() line), so that the
// checker and the demo report it as not started rather than wrong.
#pragma once

#include <stdexcept>

namespace ms::exercise {
struct NotStarted : std::runtime_error {
    NotStarted() : std::runtime_error("not started") {}
};
}  // namespace ms::exercise
