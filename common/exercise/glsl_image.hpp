// GLSL exercises: a student's functions and the reference, rendered in the same offscreen
// context (EGL) into a float image, pixel by pixel comparable (no stored image, no driver drift).
#pragma once

#include <string>

#include "exercise/exercise.hpp"

namespace ms::exercise {

// A GLSL compile error in the student's file: reported as a compile error, naming its first line.
struct GlslCompileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Renders a size × size image. The fragment shader is: `functions` (the implementation, whose
// TODO() sets msTodo), then `main` whose `body` assigns `vec3 result` from `vec2 uv` in [0, 1]².
// Behaviour: the RGB floats, todo when any pixel ran a TODO().
Behaviour renderGlsl(const std::string& functions, const std::string& body, int size = 48);

// The text of a file under the shader root (MATHSYNTH_SHADER_DIR or the configured one).
std::string readShader(const std::string& relPath);

// `source` with the definition of `function` (from its "TYPE name(" line to the closing "}" at
// the start of a line) replaced by `replacement`: how a GLSL mistake is written once, as a variant.
std::string replaceFunction(const std::string& source, const std::string& function, const std::string& replacement);

}  // namespace ms::exercise
