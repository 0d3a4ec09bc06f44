#include "bare.hpp"

#include "core/bench_table.hpp"

#include "gl/framebuffer.hpp"
#include "image/image.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

namespace bare {

namespace {
using Clock = std::chrono::steady_clock;
const Clock::time_point kStart = Clock::now();
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

[[noreturn]] void fail(const std::string& what, int code) {
    std::fprintf(stderr, "bare: error: %s\n", what.c_str());
    std::exit(code);
}

void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
}  // namespace

Args parseArgs(int argc, char** argv, const std::vector<std::string>& presets) {
    Args a;
    if (!presets.empty()) a.preset = presets.front();
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc)
            fail(arg + " needs a value (allowed: --bench N, --size WxH, --preset NAME, --screenshot PATH.png)", 2);
        const std::string v = argv[++i];
        char* end = nullptr;
        if (arg == "--bench") {
            a.frames = int(std::strtol(v.c_str(), &end, 10));
            if (*end || a.frames < 1) fail("bad value '" + v + "' for --bench: allowed a frame count >= 1", 2);
        } else if (arg == "--size") {
            if (std::sscanf(v.c_str(), "%dx%d", &a.size.x, &a.size.y) != 2 || a.size.x < 16 || a.size.y < 16)
                fail("bad value '" + v + "' for --size: allowed WxH, e.g. 1280x720", 2);
        } else if (arg == "--screenshot") {
            a.screenshot = v;
        } else if (arg == "--preset") {
            if (std::find(presets.begin(), presets.end(), v) == presets.end()) {
                std::string list;
                for (const auto& p : presets) list += (list.empty() ? "" : "|") + p;
                fail("unknown preset '" + v + "': allowed " + list, 2);
            }
            a.preset = v;
        } else {
            fail("unknown flag '" + arg + "': allowed --bench N, --size WxH, --preset NAME, --screenshot PATH.png", 2);
        }
    }
    return a;
}

void openContext(glm::ivec2 size) {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDisplay display = getPlatformDisplay
                             ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                             : eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) fail("EGL: no display", 1);
    eglBindAPI(EGL_OPENGL_API);
    const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, nullptr, EGL_NO_CONTEXT, attribs);
    if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        fail("EGL: no OpenGL 3.3 core context", 1);
    ms::gl::loadFunctions(&eglProc);
    GLuint fbo = 0, color = 0, depth = 0;
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.x, size.y);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size.x, size.y);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("incomplete framebuffer", 1);
    glViewport(0, 0, size.x, size.y);
    glEnable(GL_DEPTH_TEST);
}

GLuint program(const char* vert, const char* frag) {
    auto compile = [](GLenum type, const char* src) {
        const GLuint s = glCreateShader(type);
        glShaderSource(s, 1, &src, nullptr);
        glCompileShader(s);
        GLint ok = 0;
        glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048];
            glGetShaderInfoLog(s, sizeof log, nullptr, log);
            fail(std::string("shader: ") + log, 1);
        }
        return s;
    };
    const GLuint p = glCreateProgram();
    glAttachShader(p, compile(GL_VERTEX_SHADER, vert));
    glAttachShader(p, compile(GL_FRAGMENT_SHADER, frag));
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) fail("program does not link", 1);
    return p;
}

GLint uniform(GLuint p, const char* name) { return glGetUniformLocation(p, name); }

Mesh upload(const ms::geometry::MeshData& data) {
    using ms::geometry::Vertex;
    Mesh m;
    GLuint buffers[2];
    glGenVertexArrays(1, &m.vao);
    glGenBuffers(2, buffers);
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.vertices.size() * sizeof(Vertex)), data.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.indices.size() * sizeof(std::uint32_t)), data.indices.data(),
                 GL_STATIC_DRAW);
    const auto stride = GLsizei(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, color)));
    glBindVertexArray(0);
    m.count = GLsizei(data.indices.size());
    m.mode = data.primitive == ms::geometry::Primitive::Lines ? GL_LINES : GL_TRIANGLES;
    return m;
}

void Mesh::draw() const {
    glBindVertexArray(vao);
    glDrawElements(mode, count, GL_UNSIGNED_INT, nullptr);
}

namespace {
const char* kSolidVert = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
uniform mat4 model, view, proj;
out vec3 normalView, color;
void main() {
    normalView = mat3(view) * (transpose(inverse(mat3(model))) * aNormal);
    color = aColor;
    gl_Position = proj * view * model * vec4(aPosition, 1.0);
})";
const char* kSolidFrag = R"(#version 330 core
in vec3 normalView, color;
uniform vec3 tint;
uniform float tintMix, alpha;
out vec4 fragColor;
void main() { fragColor = vec4(mix(color, tint, tintMix) * (0.35 + 0.65 * abs(normalize(normalView).z)), alpha); })";
const char* kLineVert = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec3 aColor;
uniform mat4 viewProj;
out vec3 color;
void main() { color = aColor; gl_Position = viewProj * vec4(aPosition, 1.0); })";
const char* kLineFrag = R"(#version 330 core
in vec3 color;
out vec4 fragColor;
void main() { fragColor = vec4(color, 1.0); })";

// The unit +y segment onto [from, to] with radius r (as the gizmos place arrow parts).
glm::mat4 alongY(const glm::vec3& from, const glm::vec3& to, float r) {
    const glm::vec3 d = to - from, y = glm::normalize(d);
    const glm::vec3 helper = std::fabs(y.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 x = glm::normalize(glm::cross(helper, y)), z = glm::cross(x, y);
    return glm::mat4(glm::vec4(x * r, 0), glm::vec4(d, 0), glm::vec4(z * r, 0), glm::vec4(from, 1));
}
}  // namespace

Sketch::Sketch()
    : solidProgram_(program(kSolidVert, kSolidFrag)), lineProgram_(program(kLineVert, kLineFrag)),
      sphere_(upload(ms::geometry::makeSphere(24, 12))), cylinder_(upload(ms::geometry::makeCylinder(16))),
      cone_(upload(ms::geometry::makeCone(16))) {}

void Sketch::line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color) {
    const auto base = std::uint32_t(lineData_.vertices.size());
    lineData_.vertices.push_back({a, {}, color, {}});
    lineData_.vertices.push_back({b, {}, color, {}});
    lineData_.indices.insert(lineData_.indices.end(), {base, base + 1});
}

void Sketch::dashedLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color, float dash) {
    const int n = std::min(400, int(glm::length(b - a) / dash));
    if (n < 2) return line(a, b, color);
    for (int i = 0; i < n; i += 2)
        line(a + (b - a) * (float(i) / n), a + (b - a) * (float(std::min(i + 1, n)) / n), color);
}

void Sketch::arrow(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color, float radius) {
    const float len = glm::length(to - from), head = std::min(len * 0.35f, radius * 6.0f);
    const glm::vec3 neck = to - (to - from) / len * head;
    solid(cylinder_, alongY(from, neck, radius), color);
    solid(cone_, alongY(neck, to, radius * 2.6f), color);
}

void Sketch::point(const glm::vec3& p, const glm::vec3& color, float radius) {
    solid(sphere_, glm::scale(glm::translate(glm::mat4(1.0f), p), glm::vec3(radius)), color);
}

void Sketch::solid(const Mesh& mesh, const glm::mat4& model, const glm::vec3& tint, float tintMix, float alpha) {
    items_.push_back({&mesh, model, tint, tintMix, alpha});
}

void Sketch::grid(int half, float step, const glm::vec3& color) {
    const float e = float(half) * step;
    for (int i = -half; i <= half; ++i) {
        const float t = float(i) * step;
        const glm::vec3 c = i == 0 ? color * 1.5f : color;
        line({t, 0, -e}, {t, 0, e}, c);
        line({-e, 0, t}, {e, 0, t}, c);
    }
}

void Sketch::axes(const glm::vec3& o, float length) {
    const glm::vec3 colors[3] = {{0.95f, 0.3f, 0.3f}, {0.35f, 0.9f, 0.35f}, {0.35f, 0.55f, 1.0f}};
    for (int a = 0; a < 3; ++a) {
        glm::vec3 d(0.0f);
        d[a] = length;
        arrow(o, o + d, colors[a], 0.02f * length);
    }
}

void Sketch::draw(const glm::mat4& view, const glm::mat4& proj) {
    if (!uploaded_ && !lineData_.indices.empty()) lines_ = upload(lineData_);
    uploaded_ = true;
    if (lines_.count) {
        glUseProgram(lineProgram_);
        glUniformMatrix4fv(uniform(lineProgram_, "viewProj"), 1, GL_FALSE, &(proj * view)[0][0]);
        lines_.draw();
    }
    glUseProgram(solidProgram_);
    glUniformMatrix4fv(uniform(solidProgram_, "view"), 1, GL_FALSE, &view[0][0]);
    glUniformMatrix4fv(uniform(solidProgram_, "proj"), 1, GL_FALSE, &proj[0][0]);
    const GLint model = uniform(solidProgram_, "model"), tint = uniform(solidProgram_, "tint"),
                mix = uniform(solidProgram_, "tintMix"), alpha = uniform(solidProgram_, "alpha");
    for (const bool blended : {false, true}) {
        if (blended) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }
        for (const Item& it : items_) {
            if ((it.alpha < 1.0f) != blended) continue;
            glUniformMatrix4fv(model, 1, GL_FALSE, &it.model[0][0]);
            glUniform3fv(tint, 1, &it.tint[0]);
            glUniform1f(mix, it.tintMix);
            glUniform1f(alpha, it.alpha);
            it.mesh->draw();
        }
    }
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

void clear() {
    glClearColor(0.11f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

int run(const char* name, const Args& args, const std::function<void()>& drawFrame) {
    std::vector<double> frameMs;
    double startupMs = 0.0, cpuStartMs = 0.0;
    for (int i = 0; i < args.frames + 10; ++i) {
        if (i == 10) cpuStartMs = ms::bench::processCpuMs();
        const auto f0 = Clock::now();
        drawFrame();
        glFinish();
        ms::bench::frameDone();
        if (i == 0) startupMs = msSince(kStart);
        if (i >= 10) frameMs.push_back(msSince(f0));
    }
    const double cpuPerFrame = (ms::bench::processCpuMs() - cpuStartMs) / double(args.frames);
    if (glGetError() != GL_NO_ERROR) fail("a GL error in the frame", 1);
    const std::string headline = std::string(name) + " bench: bare egl, " + ms::gl::rendererString() + ", " +
                                 std::to_string(args.size.x) + "x" + std::to_string(args.size.y) + ", preset " +
                                 args.preset + ", " + std::to_string(frameMs.size()) + " frames";
    ms::bench::printTable(headline, {startupMs, std::move(frameMs), cpuPerFrame}, false);
    if (!args.screenshot.empty()) {
        ms::image::Image img;
        img.width = args.size.x;
        img.height = args.size.y;
        img.rgba = ms::gl::readPixelsTopDown(args.size);
        ms::image::writePng(args.screenshot, img, {{"Software", name}});
    }
    return 0;
}

}  // namespace bare
