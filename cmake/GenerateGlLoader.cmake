# Generates the GL function loader from the system's GL/glcorearb.h (run with cmake -P).
#   -DHEADER=/usr/include/GL/glcorearb.h -DOUT_H=.../gl_functions.h -DOUT_CPP=.../gl_functions.cpp
# Every `GLAPI ... APIENTRY glName (...)` prototype becomes a function pointer
# `msgl_glName` of the header's own PFNGLNAMEPROC type, and `glName` a macro for it.
# Nothing is typed by hand, so the list always matches the installed header.
file(STRINGS "${HEADER}" lines REGEX "^GLAPI .*APIENTRY gl[A-Za-z0-9_]+ *\\(")
set(decls "")
set(defs "")
set(table "")
set(count 0)
foreach(line IN LISTS lines)
  string(REGEX MATCH "APIENTRY (gl[A-Za-z0-9_]+)" _ "${line}")
  set(name "${CMAKE_MATCH_1}")
  string(TOUPPER "${name}" upper)
  string(APPEND decls "extern PFN${upper}PROC msgl_${name};\n#define ${name} msgl_${name}\n")
  string(APPEND defs "PFN${upper}PROC msgl_${name} = nullptr;\n")
  string(APPEND table "    {\"${name}\", reinterpret_cast<void**>(&msgl_${name})},\n")
  math(EXPR count "${count} + 1")
endforeach()
if(count LESS 300)
  message(FATAL_ERROR "only ${count} GL prototypes found in ${HEADER}")
endif()
file(WRITE "${OUT_H}.tmp" "// Generated from ${HEADER} by cmake/GenerateGlLoader.cmake. Do not edit.
#pragma once
#include <GL/glcorearb.h>

${decls}
namespace ms::gl::generated {
struct Entry { const char* name; void** slot; };
extern const Entry kEntries[];
constexpr int kEntryCount = ${count};
}  // namespace ms::gl::generated
")
file(WRITE "${OUT_CPP}.tmp" "// Generated from ${HEADER} by cmake/GenerateGlLoader.cmake. Do not edit.
#include \"gl_functions.h\"

${defs}
namespace ms::gl::generated {
const Entry kEntries[] = {
${table}};
}  // namespace ms::gl::generated
")
# Only touch the outputs when they change, so builds stay incremental.
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT_H}.tmp" "${OUT_H}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT_CPP}.tmp" "${OUT_CPP}")
file(REMOVE "${OUT_H}.tmp" "${OUT_CPP}.tmp")
