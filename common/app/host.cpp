// The host's offscreen tour (`mathsynth --chapter ID --offscreen --tour A,B@PRESET,...`): the
// chapters switched through in one process and one GL context, as a lecture would, each switch
// timed from the old demo's end to the new one's first frame finished, each picture written,
// and the evidence the tests read printed: that the context is the same one, and how many GL
// objects and how much memory the process holds (a leak shows as a count that grows).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "app/app.hpp"
#include "core/errors.hpp"
#include "gl/gl.hpp"

using ms::i18n::format;

namespace ms {

namespace {

// The names in [1, limit] that are live objects of one kind (glIsBuffer, glIsTexture...).
int countNames(GLboolean (*isName)(GLuint), GLuint limit) {
    int n = 0;
    for (GLuint name = 1; name <= limit; ++name) n += isName(name) ? 1 : 0;
    return n;
}

struct GlCounts {
    int buffers = 0, textures = 0, vertexArrays = 0, programs = 0, shaders = 0, framebuffers = 0;
    int total() const { return buffers + textures + vertexArrays + programs + shaders + framebuffers; }
};

// Every live GL object of the context, by kind. Names are scanned up to past the highest a
// fresh glGen* hands out now (drivers give growing names), and at least 4096.
GlCounts countGlObjects() {
    GLuint probe[4] = {};
    glGenBuffers(1, &probe[0]);
    glGenTextures(1, &probe[1]);
    glGenVertexArrays(1, &probe[2]);
    glGenFramebuffers(1, &probe[3]);
    const GLuint shaderProbe = glCreateShader(GL_VERTEX_SHADER);  // programs and shaders share their names
    GLuint limit = 4096;
    for (GLuint p : probe) limit = std::max(limit, p + 256);
    limit = std::max(limit, shaderProbe + 256);
    glDeleteBuffers(1, &probe[0]);
    glDeleteTextures(1, &probe[1]);
    glDeleteVertexArrays(1, &probe[2]);
    glDeleteFramebuffers(1, &probe[3]);
    glDeleteShader(shaderProbe);
    GlCounts c;
    c.buffers = countNames(glIsBuffer, limit);
    c.textures = countNames(glIsTexture, limit);
    c.vertexArrays = countNames(glIsVertexArray, limit);
    c.programs = countNames(glIsProgram, limit);
    c.shaders = countNames(glIsShader, limit);
    c.framebuffers = countNames(glIsFramebuffer, limit);
    return c;
}

// The process's resident memory (VmRSS in /proc/self/status), in kB; -1 when unreadable.
long residentKb() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
    return -1;
}

}  // namespace

int App::runTour() {
    // The first chapter as a fresh offscreen run draws it: two settling frames, then one.
    auto drawSettled = [&] {
        for (int i = 0; i < 2; ++i) frameStep(kFixedStep, false);
        frameStep(kFixedStep, true);
        glFinish();
    };
    auto write = [&](size_t k) {
        if (tourDir_.empty()) return;
        char name[32];
        std::snprintf(name, sizeof name, "%02zu-", k);
        saveScreenshot(tourDir_ + "/" + name + info_.id + ".png");
    };
    drawSettled();
    write(0);
    // The same context throughout: a texture made now is still one after every switch, and the
    // GlContext is the same object.
    GLuint sentinel = 0;
    glGenTextures(1, &sentinel);
    glBindTexture(GL_TEXTURE_2D, sentinel);
    const unsigned char texel[4] = {255, 0, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glBindTexture(GL_TEXTURE_2D, 0);
    const GlContext* context = context_.get();
    for (size_t k = 0; k < tour_.size(); ++k) {
        const std::string id = tour_[k].substr(0, tour_[k].find('@'));
        const std::string preset =
            tour_[k].find('@') == std::string::npos ? "" : tour_[k].substr(tour_[k].find('@') + 1);
        const auto t0 = Clock::now();
        const bool opened = openChapter(chapterIndex(id));
        drawSettled();
        const double switchMs = msSince(t0);
        if (opened && !preset.empty()) {
            goToPresetNamed(preset);  // as PageDown would; offscreen the step is instant
            drawSettled();
        }
        write(k + 1);
        const bool kept = context_.get() == context && glIsTexture(sentinel);
        const GlCounts c = countGlObjects();
        std::printf(
            "tour %zu: %s %s in %.1f ms; context %s; GL objects %d (buffers %d, textures %d, vertex arrays %d, "
            "programs %d, shaders %d, framebuffers %d); RSS %ld kB\n",
            k + 1, info_.id, opened ? "opened" : "NOT opened", switchMs, kept ? "kept" : "NEW", c.total() - 1,
            c.buffers, c.textures - 1, c.vertexArrays, c.programs, c.shaders, c.framebuffers, residentKb());
        std::fflush(stdout);
        checkGl("tour step " + std::to_string(k + 1));
    }
    glDeleteTextures(1, &sentinel);
    gl::checkError("the tour's last frame");
    if (!opt_.report.empty()) writeReport(opt_.report);
    return 0;
}

}  // namespace ms
