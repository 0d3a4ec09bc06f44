// The --bench table, shared by the demos (common/app) and the bare baselines (tests/bench), so
// that one parser (tests/bench/bench.sh) reads both and the two measure the same way.
#pragma once

#include <string>
#include <vector>

namespace ms::bench {

// CPU time of the whole process (every thread: llvmpipe rasterises on its own), in ms. On a
// machine shared with others it moves less than the wall clock does.
double processCpuMs();

// Called once after each frame's glFinish, by the demos' offscreen loop and the baselines alike:
// `./run bench --instructions` asks callgrind to dump its counters after it
// (--dump-after=*frameDone*), so one run gives every frame's instructions apart, without the
// second run (and second start-up) that a difference of two runs' totals needs. Does nothing.
void frameDone();

// The timed frames of one run.
struct Figures {
    double startupMs = 0.0;          // to the first frame
    std::vector<double> frameMs;     // each timed frame, glFinish included
    double cpuMsPerFrame = 0.0;      // processCpuMs() over the timed frames, divided by their count
};

// "<headline>" then the rows: startup, frame time median / p95 / mean, CPU per frame, peak memory.
// `withHeader`: the "measure value" line under the headline (the demos print it).
void printTable(const std::string& headline, Figures figures, bool withHeader);

}  // namespace ms::bench
