#include "gpu_timer.hpp"

#include <algorithm>

namespace ms::gl {

GpuTimer::~GpuTimer() {
    if (queries_[0]) glDeleteQueries(2, queries_);
}

// WebGL 2 has no timer query (EXT_disjoint_timer_query_webgl2 is an extension, absent from
// SwiftShader) and its occlusion query only answers yes or no, a frame later: in the browser a
// draw's cost is its glFinish time alone, and its fragments are not counted (count() stays -1).
#ifdef __EMSCRIPTEN__
void GpuTimer::begin() {
    glFinish();
    start_ = std::chrono::steady_clock::now();
}

void GpuTimer::end() {
    glFinish();
    finishMs_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
}
#else
void GpuTimer::begin() {
    if (!queries_[0]) glGenQueries(2, queries_);
    if (pending_[next_]) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries_[next_], GL_QUERY_RESULT, &ns);
        queryMs_.push_back(double(ns) * 1e-6);
    }
    glFinish();
    start_ = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, queries_[next_]);
}

void GpuTimer::end() {
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    finishMs_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
    pending_[next_] = true;
    next_ = 1 - next_;
}
#endif

double GpuTimer::medianOf(std::vector<double> s, size_t window) {
    if (s.size() > window) s.erase(s.begin(), s.end() - long(window));
    if (s.empty()) return 0.0;
    std::nth_element(s.begin(), s.begin() + long(s.size() / 2), s.end());
    return s[s.size() / 2];
}

SampleCounter::~SampleCounter() {
    if (query_) glDeleteQueries(1, &query_);
}

#ifdef __EMSCRIPTEN__
void SampleCounter::begin() {}
void SampleCounter::end() {}
#else
void SampleCounter::begin() {
    if (!query_) glGenQueries(1, &query_);
    glBeginQuery(GL_SAMPLES_PASSED, query_);
}

void SampleCounter::end() {
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint n = 0;
    glGetQueryObjectuiv(query_, GL_QUERY_RESULT, &n);  // waits for this draw
    count_ = long(n);
}
#endif

}  // namespace ms::gl
