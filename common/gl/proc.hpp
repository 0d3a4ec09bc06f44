// The one type every backend hands to the GL loader (kept apart from gl.hpp so
// that backend code including <GL/gl.h>, like OSMesa's, never sees the loader's macros).
#pragma once

namespace ms::gl {
using GetProcAddress = void* (*)(const char* name);
}  // namespace ms::gl
