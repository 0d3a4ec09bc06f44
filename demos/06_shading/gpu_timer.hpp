// The cost of one draw, measured two ways: GPU time from GL_TIME_ELAPSED queries (read two
// frames late, so the CPU does not wait), and wall time between two glFinish calls. On a GPU
// the two agree; llvmpipe's timer queries do not isolate one draw (it rasterises the whole
// frame's bins at once), so there the glFinish time is the one to read. Two glFinish calls
// split llvmpipe's frame in three, so a demo times one frame in a few (GpuTimer::kEvery).
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

#include "gl/gl.hpp"

namespace ms::gl {

class GpuTimer {
public:
    static constexpr long kEvery = 32;  // time one frame in 32: the others run at full speed
#ifdef __EMSCRIPTEN__
    static constexpr bool kQueries = false;  // WebGL 2 has no timer query: glFinish times only (the .cpp)
#else
    static constexpr bool kQueries = true;
#endif

    GpuTimer() = default;
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;
    ~GpuTimer();

    void begin();
    void end();
    bool empty() const { return finishMs_.empty(); }
    size_t samples() const { return finishMs_.size(); }
    // Medians of the last `window` samples (16: about 8 s at 60 frames per second, one in 32).
    double queryMedianMs(size_t window = 16) const { return medianOf(queryMs_, window); }
    double finishMedianMs(size_t window = 16) const { return medianOf(finishMs_, window); }

    // Median of the last `window` values of `s` (0 when empty).
    static double medianOf(std::vector<double> s, size_t window);

private:
    GLuint queries_[2] = {0, 0};
    [[maybe_unused]] bool pending_[2] = {false, false};  // the queries' (none in the browser)
    [[maybe_unused]] int next_ = 0;
    std::chrono::steady_clock::time_point start_;
    std::vector<double> queryMs_, finishMs_;
};

// The other measure of a draw's cost: how many of its fragments reached the image
// (GL_SAMPLES_PASSED, one sample per pixel without multisampling). count() waits for the
// result, so a demo counts only when it shows the count (shading's `cost` preset).
class SampleCounter {
public:
    SampleCounter() = default;
    SampleCounter(const SampleCounter&) = delete;
    SampleCounter& operator=(const SampleCounter&) = delete;
    ~SampleCounter();

    void begin();
    void end();  // then count() is the draw's
    long count() const { return count_; }  // -1 before the first end()

private:
    GLuint query_ = 0;
    long count_ = -1;
};

}  // namespace ms::gl
