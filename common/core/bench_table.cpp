#include "core/bench_table.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace ms::bench {

double processCpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3) +
           double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// Out of line and not inlined, with a body the compiler must keep, so that callgrind sees each call.
__attribute__((noinline)) void frameDone() { asm volatile(""); }

void printTable(const std::string& headline, Figures f, bool withHeader) {
    std::vector<double>& ms = f.frameMs;
    if (ms.empty()) return;
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    const double p95 = ms[std::min(ms.size() - 1, size_t(std::ceil(0.95 * double(ms.size()))) - 1)];
    const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("%s\n", headline.c_str());
    if (withHeader) std::printf("  %-28s %10s\n", "measure", "value");
    std::printf("  %-28s %7.1f ms\n", "startup to first frame", f.startupMs);
    std::printf("  %-28s %7.2f ms\n", "frame time median", median);
    std::printf("  %-28s %7.2f ms\n", "frame time p95", p95);
    std::printf("  %-28s %7.2f ms\n", "frame time mean", mean);
    std::printf("  %-28s %7.2f ms\n", "CPU per frame, all threads", f.cpuMsPerFrame);
    std::printf("  %-28s %7.1f MiB\n", "peak memory (RSS)", double(usage.ru_maxrss) / 1024.0);
}

}  // namespace ms::bench
