#include "exercise/glsl_image.hpp"

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"
#include "gl/gl.hpp"
#include "gl/program.hpp"
#include "platform/context.hpp"
#include "core/config.hpp"

namespace ms::exercise {
namespace {

const char* kVertex = R"(#version 330 core
void main() {
    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

// A stage of the checker's program; the student's errors are theirs to read, the reference's are ours.
GLuint compile(GLenum stage, const std::string& text, bool student) {
    try {
        return gl::compileShader(stage, text);
    } catch (const gl::ShaderBuildError& e) {
        if (student) throw GlslCompileError(e.what());
        throw RuntimeError(std::string("reference shader: ") + e.what());
    }
}

// The one offscreen context of a checker process (created in the child that runs the checks).
struct Offscreen {
    std::unique_ptr<GlContext> context;
    GLuint fbo = 0, color = 0, vao = 0;
    int size = 0;
    void ensure(int n) {
        if (!context) {
            context = createEglContext({n, n});
            gl::loadFunctions(context->procAddress());
            glGenVertexArrays(1, &vao);
        }
        if (size != n) {
            if (fbo) glDeleteFramebuffers(1, &fbo), glDeleteTextures(1, &color);
            glGenTextures(1, &color);
            glBindTexture(GL_TEXTURE_2D, color);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, n, n, 0, GL_RGBA, GL_FLOAT, nullptr);
            glGenFramebuffers(1, &fbo);
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
            size = n;
        }
    }
};
Offscreen& offscreen() {
    static Offscreen o;  // one per process: each exercise's checks run in their own child
    return o;
}

}  // namespace

std::string readShader(const std::string& relPath) {
    const char* env = std::getenv("MATHSYNTH_SHADER_DIR");
    std::string root = env && *env ? env : MATHSYNTH_SHADER_DIR;
    return readRegularFile(root + "/" + relPath, _("shader file"), 1000000);  // a regular file, at most 1 MB
}

std::string replaceFunction(const std::string& source, const std::string& function, const std::string& replacement) {
    std::size_t at = source.find(" " + function + "(");
    if (at == std::string::npos) throw RuntimeError("replaceFunction: no " + function);
    std::size_t begin = source.rfind('\n', at);
    begin = begin == std::string::npos ? 0 : begin + 1;
    std::size_t end = source.find("\n}", at);
    if (end == std::string::npos) throw RuntimeError("replaceFunction: no end of " + function);
    return source.substr(0, begin) + replacement + source.substr(end + 2);
}

Behaviour renderGlsl(const std::string& functions, const std::string& body, int size) {
    Offscreen& o = offscreen();
    o.ensure(size);
    // The student's file keeps its own line numbers (#line 1): an error names the line they see.
    std::string frag = "#version 330 core\nbool msTodo = false;\n#define TODO() msTodo = true\n#line 1\n" + functions +
                       "\n#line 10000\nout vec4 fragColor;\nuniform vec2 msSize;\nvoid main() {\n    vec2 uv = "
                       "gl_FragCoord.xy / msSize;\n"
                       "    vec3 result = vec3(0.0);\n" +
                       body + "\n    fragColor = vec4(result, msTodo ? 1.0 : 0.0);\n}\n";
    // The student's stage first: when it fails, nothing has been made yet.
    const GLuint fs = compile(GL_FRAGMENT_SHADER, frag, true);
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertex, false);
    GLuint prog = 0;
    try {
        prog = gl::linkProgram(vs, fs);
    } catch (const gl::ShaderBuildError& e) {
        throw GlslCompileError(e.log);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, o.fbo);
    glViewport(0, 0, size, size);
    glUseProgram(prog);
    glUniform2f(glGetUniformLocation(prog, "msSize"), float(size), float(size));
    glBindVertexArray(o.vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> rgba(std::size_t(size) * size * 4);
    glReadPixels(0, 0, size, size, GL_RGBA, GL_FLOAT, rgba.data());
    glDeleteProgram(prog);
    gl::checkError("renderGlsl");
    Behaviour b;
    b.width = b.height = size;
    b.values.reserve(std::size_t(size) * size * 3);
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        b.values.insert(b.values.end(), {rgba[i], rgba[i + 1], rgba[i + 2]});
        if (rgba[i + 3] > 0.5f) b.todo = true;
    }
    b.text = i18n::format(_("a {1}×{1} image"), {std::to_string(size)});
    return b;
}

}  // namespace ms::exercise
