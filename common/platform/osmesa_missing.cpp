// Compiled instead of osmesa.cpp when OSMesa was not found at configure time.
#include "core/errors.hpp"
#include "core/language.hpp"
#include "platform/context.hpp"

namespace ms {

bool osmesaBuilt() { return false; }
std::unique_ptr<GlContext> createOsMesaContext(glm::ivec2) {
    throw UsageError(
        _("backend 'osmesa' was not built (OSMesa not found at configure time; Mesa removed it in 25.1): use --backend "
          "egl"));
}

}  // namespace ms
