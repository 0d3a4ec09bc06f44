#include "platform/context.hpp"

namespace ms {

const char* backendName(Backend b) {
    switch (b) {
        case Backend::Window: return "window";
        case Backend::Egl: return "egl";
        case Backend::OsMesa: return "osmesa";
        case Backend::Browser: return "browser";
    }
    return "?";
}

}  // namespace ms
