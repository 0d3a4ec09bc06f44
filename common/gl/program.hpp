// Shader programs loaded from the shader root (an absolute path fixed at
// configure time, overridable by --shader-dir or MATHSYNTH_SHADER_DIR).
// `#include "common/x.glsl"` lines are resolved against the root, and compile
// errors name the real file and line. In a window, changed files are reloaded;
// a broken edit keeps the last good program and reports the error.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/errors.hpp"
#include "gl/gl.hpp"

namespace ms::gl {

// The GL's own compile and link, shared by ShaderLibrary and the GLSL exercises (a caller
// that knows the files names them in its own message).
// A stage or a program the driver refused: what() is the first line of its info log.
struct ShaderBuildError : RuntimeError {
    explicit ShaderBuildError(const std::string& infoLog);
    std::string log;  // the driver's info log, whole
};
// One stage from its whole source. Throws ShaderBuildError.
GLuint compileShader(GLenum type, const std::string& source);
// The program of two compiled stages, which it deletes, with the vertex inputs on the fixed
// slots every mesh uses (gl/mesh.hpp). Throws ShaderBuildError.
GLuint linkProgram(GLuint vertexShader, GLuint fragmentShader);

class Program {
public:
    Program() = default;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    ~Program();

    GLuint id() const { return id_; }
    void use() const { glUseProgram(id_); }

    // Uniform setters; a uniform the compiler optimised away is ignored.
    void set(const char* name, float v);
    void set(const char* name, int v);
    void set(const char* name, bool v) { set(name, v ? 1 : 0); }
    void set(const char* name, const glm::vec2& v);
    void set(const char* name, const glm::vec3& v);
    void set(const char* name, const glm::vec4& v);
    void set(const char* name, const glm::mat3& m);
    void set(const char* name, const glm::mat4& m);

private:
    friend class ShaderLibrary;
    GLint location(const char* name);
    void replace(GLuint id);
    void checkFinite(const char* name, const float* v, int n) const;

    GLuint id_ = 0;
    bool strict_ = false;  // ShaderLibrary::setStrict
    std::unordered_map<std::string, GLint> locations_;
};

class ShaderLibrary {
public:
    // Throws RuntimeError if `root` is not a folder.
    explicit ShaderLibrary(std::filesystem::path root);

    // Strict (--gl-debug): a NaN or infinity sent to any uniform throws RuntimeError
    // naming the uniform, instead of reaching the screen. Applies to programs loaded after.
    void setStrict(bool strict) { strict_ = strict; }
    // Verbose (--verbose): a compile or link error also prints the driver's whole log on
    // stderr; the error itself is always one line (file, line, the first error).
    void setVerbose(bool verbose) { verbose_ = verbose; }
    // WebGL 2 (the browser): every shader's `#version 330 core` becomes `#version 300 es` with
    // default precisions (high, as desktop GL computes); what else ES lacks is handled in the
    // shader sources themselves, under `#ifdef GL_ES`.
    void setGlslEs(bool es) { es_ = es; }
    // One stage of `path` (under the root) compiled on its own, as load() would: the check of
    // every shader file (the web build's). The caller deletes the shader. Throws RuntimeError.
    GLuint compileStage(GLenum type, const std::string& path, const std::string& defines = "") {
        std::vector<std::filesystem::path> files;
        return compile(type, path, defines, files);
    }

    // Paths relative to the root, e.g. "01_homogeneous/homogeneous.vert". Throws
    // RuntimeError naming the file and line on a missing file or a GLSL error.
    // `defines` ("#define NAME VALUE" lines) go right after #version in both stages: a
    // variant of the program, compiled on its first load and returned by the next ones
    // (the same paths and defines give the same Program). Hot reload rebuilds every variant.
    Program& load(const std::string& vertPath, const std::string& fragPath, const std::string& defines = "");

    // Recompiles programs whose files (includes too) changed and returns the
    // ones that now run. On failure keeps the previous program; error() says why.
    std::vector<std::string> reloadChanged();

    // A student's exercise file in the place of a shared include (`./run exercise NAME`):
    // `#include "<include>"` reads `file` instead, and `define` (a "#define NAME 1" line) goes
    // into every program. An empty `file` goes back to the reference. Every program is rebuilt
    // at the next reloadChanged(), and the file is then watched like any other.
    void setIncludeOverride(const std::string& include, const std::filesystem::path& file, const std::string& define);
    const std::string& error() const { return error_; }

private:
    struct Entry {
        std::unique_ptr<Program> program;
        std::string vert, frag, defines;
        std::vector<std::filesystem::path> files;
        std::filesystem::file_time_type stamp;
    };
    GLuint build(const std::string& vert, const std::string& frag, const std::string& defines,
                 std::vector<std::filesystem::path>& files);
    GLuint compile(GLenum type, const std::string& path, const std::string& defines,
                   std::vector<std::filesystem::path>& files);
    std::string preprocess(const std::filesystem::path& file, std::vector<std::filesystem::path>& files, int depth,
                           const std::string& defines = "");
    std::filesystem::file_time_type newestStamp(const std::vector<std::filesystem::path>& files) const;

    std::filesystem::path root_;
    std::string overrideInclude_, overrideDefine_;
    std::filesystem::path overrideFile_;
    std::vector<Entry> entries_;
    std::string error_;
    bool strict_ = false;
    bool verbose_ = false;
    bool es_ = false;
};

}  // namespace ms::gl
