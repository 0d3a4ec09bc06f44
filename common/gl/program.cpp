#include "gl/program.hpp"

#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>

#include <glm/gtc/type_ptr.hpp>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"

namespace fs = std::filesystem;

namespace ms::gl {

Program::~Program() {
    if (id_) glDeleteProgram(id_);
}

void Program::replace(GLuint id) {
    if (id_) glDeleteProgram(id_);
    id_ = id;
    locations_.clear();
}

GLint Program::location(const char* name) {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    const GLint loc = glGetUniformLocation(id_, name);
    locations_.emplace(name, loc);
    return loc;
}

void Program::checkFinite(const char* name, const float* v, int n) const {
    if (!strict_) return;
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i]))
            throw RuntimeError(i18n::format(
                _("non-finite value ({1}) sent to uniform '{2}': a NaN or infinity would reach the screen"),
                {std::isnan(v[i]) ? "nan" : "inf", name}));
}

void Program::set(const char* name, float v) {
    checkFinite(name, &v, 1);
    glUniform1f(location(name), v);
}
void Program::set(const char* name, int v) { glUniform1i(location(name), v); }
void Program::set(const char* name, const glm::vec2& v) {
    checkFinite(name, glm::value_ptr(v), 2);
    glUniform2fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec3& v) {
    checkFinite(name, glm::value_ptr(v), 3);
    glUniform3fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec4& v) {
    checkFinite(name, glm::value_ptr(v), 4);
    glUniform4fv(location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat3& m) {
    checkFinite(name, glm::value_ptr(m), 9);
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(const char* name, const glm::mat4& m) {
    checkFinite(name, glm::value_ptr(m), 16);
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

namespace {
constexpr std::uint64_t kMaxShaderBytes = 1000000;
// GLSL ES 3.00 has no default float precision in fragment shaders: high everywhere, as desktop GL.
constexpr const char* kGlslEsHeader =
    "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;";
}  // namespace

ShaderLibrary::ShaderLibrary(fs::path root) : root_(std::move(root)) {
    std::error_code ec;
    if (!fs::is_directory(root_, ec))
        throw RuntimeError(i18n::format(_("shader folder not found: {1} (set --shader-dir or MATHSYNTH_SHADER_DIR)"),
                                        {root_.string()}));
}

std::string ShaderLibrary::preprocess(const fs::path& file, std::vector<fs::path>& files, int depth,
                                      const std::string& defines) {
    if (depth > 8) throw RuntimeError(i18n::format(_("shader include nesting deeper than 8 at {1}"), {file.string()}));
    std::error_code ec;
    if (!fs::exists(file, ec)) throw RuntimeError(i18n::format(_("shader file not found: {1}"), {file.string()}));
    // A FIFO or a device in the shader folder is refused, not waited on; no shader is near 1 MB.
    std::istringstream in(readRegularFile(file.string(), _("shader file"), kMaxShaderBytes));
    const int index = int(files.size());
    files.push_back(file);
    // WebGL's compiler reads `#version 300 es` only on the very first line (a comment before it
    // makes the shader GLSL ES 1.00): the header goes first, the file's own lines keep their numbers.
    std::ostringstream out;
    if (es_ && depth == 0) out << kGlslEsHeader << "\n#line 1 " << index << '\n';
    static const std::regex includeLine(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        std::smatch m;
        if (std::regex_match(line, m, includeLine)) {
            const bool replaced = !overrideFile_.empty() && m[1].str() == overrideInclude_;
            out << preprocess(replaced ? overrideFile_ : root_ / m[1].str(), files, depth + 1);
            out << "#line " << lineNo + 1 << ' ' << index << '\n';
        } else if (es_ && depth == 0 && line.rfind("#version", 0) == 0) {
            out << defines << "#line " << lineNo + 1 << ' ' << index << '\n';  // the ES header is already first
        } else {
            out << line << '\n';
            // #version must stay first; a variant's defines follow it, and the following lines keep this file's
            // numbers.
            if ((lineNo == 1 || !defines.empty()) && line.rfind("#version", 0) == 0)
                out << defines << "#line " << lineNo + 1 << ' ' << index << '\n';
        }
    }
    return out.str();
}

namespace {
// Mesa and NVIDIA write "0:12(3): error" / "0(12) : error"; put the file name in. Source
// string 0 is `stage`'s own file until its first #line (the stage's first lines, an empty
// file): each stage numbers its files from its own place in `files`, so 0 means files[0]
// only for the first stage.
std::string mapLog(const std::string& log, const std::vector<fs::path>& files, size_t stage) {
    static const std::regex where(R"((\d+)[:(](\d+)\)?)");
    std::istringstream in(log);
    std::ostringstream out;
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_search(line, m, where) && m.position(0) == 0) {
            const size_t idx = std::stoul(m[1].str());
            const size_t file = idx == 0 ? stage : idx;
            if (file < files.size()) line = files[file].string() + ":" + m[2].str() + m.suffix().str();
        }
        out << line << '\n';
    }
    return out.str();
}
std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }
// The line of a driver's log that says what failed: its first error, else its first line.
std::string errorLine(const std::string& log) {
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);)
        if (line.find("error") != std::string::npos) return line;
    return firstLine(log);
}

// The info log of a shader (glGetShaderiv/glGetShaderInfoLog) or a program (the Program pair).
template <typename GetIv, typename GetLog>
std::string infoLog(GLuint id, GetIv getIv, GetLog getLog) {
    GLint len = 0;
    getIv(id, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(len > 1 ? len : 1), '\0');
    getLog(id, len, nullptr, log.data());
    return log.c_str();
}

// `id` when its compile or link `status` is good; else `id` is deleted and its log thrown.
template <typename GetIv, typename GetLog, typename Delete>
GLuint checked(GLuint id, GLenum status, GetIv getIv, GetLog getLog, Delete remove) {
    GLint ok = 0;
    getIv(id, status, &ok);
    if (ok) return id;
    const std::string log = infoLog(id, getIv, getLog);
    remove(id);
    throw ShaderBuildError(log);
}
}  // namespace

ShaderBuildError::ShaderBuildError(const std::string& infoLog) : RuntimeError(firstLine(infoLog)), log(infoLog) {}

GLuint compileShader(GLenum type, const std::string& source) {
    const GLuint shader = glCreateShader(type);
    const char* src = source.c_str();
    glShaderSource(shader, 1, &src, nullptr);
    glCompileShader(shader);
    return checked(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader);
}

GLuint linkProgram(GLuint vertexShader, GLuint fragmentShader) {
    const GLuint program = glCreateProgram();
    glAttachShader(program, vertexShader);
    glAttachShader(program, fragmentShader);
    // Fixed attribute slots shared by every mesh (gl/mesh.hpp).
    glBindAttribLocation(program, 0, "inPosition");
    glBindAttribLocation(program, 1, "inNormal");
    glBindAttribLocation(program, 2, "inColor");
    glBindAttribLocation(program, 3, "inUv");
    glLinkProgram(program);
    glDeleteShader(vertexShader);
    glDeleteShader(fragmentShader);
    return checked(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram);
}

GLuint ShaderLibrary::compile(GLenum type, const std::string& path, const std::string& defines,
                              std::vector<fs::path>& files) {
    const size_t stage = files.size();  // this stage's own file, once preprocess has listed it
    const std::string source =
        preprocess(root_ / path, files, 0, defines + (overrideFile_.empty() ? "" : overrideDefine_));
    try {
        return compileShader(type, source);
    } catch (const ShaderBuildError& e) {
        // #line numbered the files by their place in `files` (shared by the program's stages).
        const std::string mapped = mapLog(e.log, files, stage);
        if (verbose_) std::fprintf(stderr, "%s", mapped.c_str());  // the driver's whole log, under --verbose
        throw RuntimeError(i18n::format(_("GLSL compile error: {1}"), {errorLine(mapped)}));
    }
}

GLuint ShaderLibrary::build(const std::string& vert, const std::string& frag, const std::string& defines,
                            std::vector<fs::path>& files) {
    files.clear();
    const GLuint vs = compile(GL_VERTEX_SHADER, vert, defines, files);
    GLuint fs_ = 0;
    try {
        fs_ = compile(GL_FRAGMENT_SHADER, frag, defines, files);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    try {
        return linkProgram(vs, fs_);
    } catch (const ShaderBuildError& e) {
        if (verbose_) std::fprintf(stderr, "%s", e.log.c_str());
        throw RuntimeError(i18n::format(_("GLSL link error in {1} + {2}: {3}"),
                                        {(root_ / vert).string(), (root_ / frag).string(), errorLine(e.log)}));
    }
}

fs::file_time_type ShaderLibrary::newestStamp(const std::vector<fs::path>& files) const {
    auto newest = fs::file_time_type::min();  // not {}: libstdc++'s file clock epoch is in 2174
    for (const auto& f : files) {
        std::error_code ec;
        const auto t = fs::last_write_time(f, ec);
        if (!ec && t > newest) newest = t;
    }
    return newest;
}

Program& ShaderLibrary::load(const std::string& vertPath, const std::string& fragPath, const std::string& defines) {
    for (auto& e : entries_)
        if (e.vert == vertPath && e.frag == fragPath && e.defines == defines) return *e.program;
    Entry e;
    e.vert = vertPath;
    e.frag = fragPath;
    e.defines = defines;
    e.program = std::make_unique<Program>();
    e.program->strict_ = strict_;
    e.program->replace(build(vertPath, fragPath, defines, e.files));
    e.stamp = newestStamp(e.files);
    entries_.push_back(std::move(e));
    return *entries_.back().program;
}

std::vector<std::string> ShaderLibrary::reloadChanged() {
    std::vector<std::string> reloaded;
    for (auto& e : entries_) {
        const auto stamp = newestStamp(e.files);
        if (stamp == e.stamp) continue;
        e.stamp = stamp;
        std::vector<fs::path> files;
        try {
            e.program->replace(build(e.vert, e.frag, e.defines, files));
            e.files = files;
            error_.clear();
            reloaded.push_back(e.vert + " + " + e.frag);
        } catch (const RuntimeError& err) {
            error_ = err.what();  // keep the last good program running
        }
    }
    return reloaded;
}

void ShaderLibrary::setIncludeOverride(const std::string& include, const fs::path& file, const std::string& define) {
    overrideInclude_ = include;
    overrideFile_ = file;
    overrideDefine_ = define.empty() || define.back() == '\n' ? define : define + "\n";
    for (auto& e : entries_) e.stamp = {};  // rebuilt at the next reloadChanged()
}

}  // namespace ms::gl
