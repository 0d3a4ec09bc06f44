// The checks' runner: in this process (runChecks, for the references and the known mistakes) or
// with the student's code in a contained child that only observes (runIsolated): the verdict is
// always computed here, from the cases' behaviours, never read from the child.
#include "exercise/exercise.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <set>
#include <sys/stat.h>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/config.hpp"
#include "core/number.hpp"
#include "core/language.hpp"
#include "exercise/glsl_image.hpp"
#include "exercise/todo.hpp"
#include "image/image.hpp"

extern char** environ;

namespace ms::exercise {

std::string Exercise::file() const {
    return std::string(chapter) + "/" + id + (kind == Kind::Glsl ? ".glsl" : ".cpp");
}

const Exercise* find(const std::string& id) {
    for (const Exercise* ex : all())
        if (id == ex->id) return ex;
    return nullptr;
}

const char* statusId(Status s) {
    switch (s) {
        case Status::Done: return "done";
        case Status::Failing: return "failing";
        case Status::Todo: return "todo";
        case Status::CompileError: return "compile-error";
        case Status::Crashed: return "crashed";
        case Status::TimedOut: return "timeout";
        case Status::Missing: return "missing";
    }
    return "?";
}

bool sameBehaviour(const Behaviour& a, const Behaviour& b, float tol, std::size_t* worst) {
    if (a.values.size() != b.values.size()) {
        if (worst) *worst = 0;
        return false;
    }
    bool same = true;
    float worstDiff = -1.0f;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        float x = a.values[i], y = b.values[i];
        float diff;
        if (std::isfinite(x) && std::isfinite(y)) {
            diff = std::fabs(x - y);
            if (diff > tol * std::max(1.0f, std::fabs(x))) same = false;
        } else {
            // Undefined the same way (both NaN, or the same infinity: a point sent to infinity) or not at all.
            bool alike = (std::isnan(x) && std::isnan(y)) || x == y;
            diff = alike ? 0.0f : INFINITY;
            if (!alike) same = false;
        }
        if (diff > worstDiff) {
            worstDiff = diff;
            if (worst) *worst = i;
        }
    }
    return same;
}

namespace {

// Where a value of a behaviour sits, for the report: an image's pixel, or the value's index.
std::string whereOf(const Behaviour& b, std::size_t i) {
    if (b.width > 0) {
        std::size_t pixel = i / 3;
        static const char* kChannel[] = {"r", "g", "b"};
        return i18n::format(_("pixel ({1}, {2}), channel {3}"),
                            {std::to_string(pixel % b.width), std::to_string(pixel / b.width), kChannel[i % 3]});
    }
    return {};
}

// A number as the student reads it: the language's decimal separator.
std::string number(float v) { return num::displayFormatted("%.6g", double(v)); }

void writeDiff(const Behaviour& expected, const Behaviour& got, const std::string& path) {
    image::Image img;
    img.width = expected.width;
    img.height = expected.height;
    img.rgba.assign(std::size_t(img.width) * img.height * 4, 255);
    for (int y = 0; y < expected.height; ++y)
        for (int x = 0; x < expected.width; ++x)
            for (int c = 0; c < 3; ++c) {
                std::size_t i = (std::size_t(y) * expected.width + x) * 3 + c;
                float d = std::fabs(expected.values[i] - got.values[i]);
                if (!std::isfinite(d)) d = 1.0f;
                // PNG row 0 is the top; the image's row 0 is the bottom.
                img.at(x, expected.height - 1 - y)[c] =
                    static_cast<std::uint8_t>(std::lround(std::clamp(d * 4.0f, 0.0f, 1.0f) * 255.0f));
            }
    image::writePng(path, img);
}

// What one case observed of one implementation.
struct Observed {
    enum class Kind { Ran, Threw } kind = Kind::Ran;
    Behaviour b;
    std::string error;  // Threw: the exception's text
};

// The first value of `got` that is NaN or infinite where `expected`'s is finite: "NaN", "+inf", "-inf".
std::string nonFiniteIn(const Behaviour& expected, const Behaviour& got) {
    if (expected.values.size() != got.values.size()) return {};
    for (std::size_t i = 0; i < got.values.size(); ++i)
        if (std::isfinite(expected.values[i]) && !std::isfinite(got.values[i]))
            return std::isnan(got.values[i]) ? "NaN" : got.values[i] > 0 ? "+inf" : "-inf";
    return {};
}

// The verdict, from the student's observations and the expected behaviours (computed by the
// caller, never by the student's process). `mistakeOn(m, i)` is mistake m's behaviour on case i.
Outcome judge(const Exercise& ex, const std::vector<Case>& cases, const std::vector<Observed>& got,
              const std::vector<Behaviour>& expected,
              const std::function<Behaviour(std::size_t, std::size_t)>& mistakeOn, const std::string& outDir) {
    Outcome out;
    out.total = static_cast<int>(cases.size());
    int firstFail = -1, firstNonFinite = -1;
    std::size_t worst = 0, firstWorst = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        bool pass = got[i].kind == Observed::Kind::Ran && sameBehaviour(expected[i], got[i].b, ex.tol, &worst);
        out.cases.push_back({cases[i].label, pass});
        if (pass) {
            ++out.passed;
            continue;
        }
        ++out.failed;
        if (firstFail < 0) firstFail = static_cast<int>(i), firstWorst = worst;
        if (firstNonFinite < 0 && got[i].kind == Observed::Kind::Ran && !nonFiniteIn(expected[i], got[i].b).empty())
            firstNonFinite = static_cast<int>(i);
    }
    if (firstFail < 0) {
        out.status = Status::Done;
        return out;
    }
    // A NaN or an infinity says more than any mismatch: that case is the one shown.
    const int shown = firstNonFinite >= 0 ? firstNonFinite : firstFail;
    if (shown != firstFail) sameBehaviour(expected[shown], got[shown].b, ex.tol, &firstWorst);
    const Case& c = cases[shown];
    out.status = Status::Failing;
    out.caseLabel = c.label;
    out.input = c.input;
    if (c.hint) out.caseHint = _(c.hint);
    const Observed& g = got[shown];
    if (g.kind == Observed::Kind::Threw) {
        out.message = i18n::format(_("threw an exception: {1}"), {g.error});
    } else {
        out.expected = expected[shown].text;
        out.got = g.b.text;
        out.nonFinite = nonFiniteIn(expected[shown], g.b);
        if (!out.nonFinite.empty())
            out.message = i18n::format(_("your function returned {1} for {2}"), {out.nonFinite, c.label});
        const Behaviour& e = expected[shown];
        if (e.width > 0 && g.b.values.size() == e.values.size() && !e.values.empty()) {
            std::size_t wi = std::min(firstWorst, e.values.size() - 1);
            out.where = i18n::format(_("worst {1}: expected {2}, got {3}"),
                                     {whereOf(e, wi), number(e.values[wi]), number(g.b.values[wi])});
            if (!outDir.empty()) {
                std::error_code ec;
                std::filesystem::create_directories(outDir, ec);
                out.diffImage = outDir + "/" + ex.id + "-diff.png";
                try {
                    writeDiff(e, g.b, out.diffImage);
                } catch (const std::exception&) {
                    out.diffImage.clear();
                }
            }
        }
    }
    // A known mistake is the student's answer when it behaves like the student's on EVERY case.
    for (std::size_t m = 0; m < ex.mistakes.size() && out.mistakeId.empty(); ++m) {
        bool matches = got.size() == cases.size();
        for (std::size_t i = 0; i < got.size() && matches; ++i)
            matches = got[i].kind == Observed::Kind::Ran && sameBehaviour(mistakeOn(m, i), got[i].b, ex.tol);
        if (matches) out.mistakeId = ex.mistakes[m].id;
    }
    return out;
}

std::vector<Behaviour> expectedInProcess(const std::vector<Case>& cases, const Impl& reference) {
    std::vector<Behaviour> e;
    e.reserve(cases.size());
    for (const Case& c : cases) e.push_back(c.run(reference));
    return e;
}

}  // namespace

Outcome runChecks(const Exercise& ex, const Impl& impl, std::uint32_t seed, const std::string& outDir) {
    std::vector<Case> cases = ex.cases(seed);
    std::vector<Observed> got;
    Outcome out;
    for (const Case& c : cases) {
        Observed o;
        try {
            o.b = c.run(impl);
        } catch (const NotStarted&) {
            out.status = Status::Todo;
            out.total = static_cast<int>(cases.size());
            return out;
        } catch (const GlslCompileError& e) {
            out.status = Status::CompileError;
            out.message = e.what();
            return out;
        } catch (const std::exception& e) {
            o.kind = Observed::Kind::Threw;
            o.error = e.what();
        }
        if (o.b.todo) {
            out.status = Status::Todo;
            out.total = static_cast<int>(cases.size());
            return out;
        }
        got.push_back(std::move(o));
    }
    std::vector<Behaviour> expected = expectedInProcess(cases, ex.reference);
    return judge(
        ex, cases, got, expected, [&](std::size_t m, std::size_t i) { return cases[i].run(ex.mistakes[m].impl); },
        outDir);
}

// ---------------------------------------------------------------- the contained child

namespace {

// The frames the child sends: a type byte, a 32-bit length, the payload. The parent checks every
// size and every index: anything else (a student's write into the pipe) is invalid output.
enum Frame : unsigned char {
    kCaseStart = 'c',  // u32 impl, u32 case
    kBehaviour = 'b',  // u32 impl, u32 case, u8 todo, i32 width, i32 height, u32 n, n floats, u32 len, text
    kThrew = 'x',      // u32 impl, u32 case, text
    kNotStarted = 't', // u32 impl, u32 case
    kOutOfMemory = 'm',// u32 impl, u32 case
    kGlslError = 'g',  // text
    kLoadError = 'l',  // text
    kEnd = 'e',        // u32 number of cases
};
constexpr std::uint32_t kMaxFrame = 64u << 20;

bool writeAll(int fd, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

struct FrameWriter {
    int fd;
    std::string payload;
    void u32(std::uint32_t v) { payload.append(reinterpret_cast<const char*>(&v), 4); }
    void i32(std::int32_t v) { payload.append(reinterpret_cast<const char*>(&v), 4); }
    void text(const std::string& s) {
        std::string t = s.substr(0, 1 << 20);
        u32(static_cast<std::uint32_t>(t.size()));
        payload += t;
    }
    void send(unsigned char type) {
        std::string frame(1, static_cast<char>(type));
        std::uint32_t n = static_cast<std::uint32_t>(payload.size());
        frame.append(reinterpret_cast<const char*>(&n), 4);
        frame += payload;
        payload.clear();
        writeAll(fd, frame.data(), frame.size());
    }
};

struct FrameReader {
    const std::string& p;
    std::size_t at = 0;
    bool ok = true;
    bool need(std::size_t n) { return ok = ok && at + n <= p.size(); }
    std::uint32_t u32() {
        std::uint32_t v = 0;
        if (need(4)) std::memcpy(&v, p.data() + at, 4), at += 4;
        return v;
    }
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    std::string text() {
        std::uint32_t n = u32();
        if (!need(n)) return {};
        std::string s = p.substr(at, n);
        at += n;
        return s;
    }
};

// In the child: every case of every implementation, observed and sent; nothing judged.
[[noreturn]] void childMain(const Exercise& ex, const std::function<std::vector<Impl>()>& load, std::uint32_t seed,
                            int fd) {
    FrameWriter w{fd, {}};
    try {
        std::vector<Case> cases = ex.cases(seed);
        std::vector<Impl> impls;
        try {
            impls = load();
        } catch (const LoadError& e) {
            w.text(e.what());
            w.send(kLoadError);
            throw;
        }
        for (std::uint32_t k = 0; k < impls.size(); ++k)
            for (std::uint32_t i = 0; i < cases.size(); ++i) {
                w.u32(k), w.u32(i), w.send(kCaseStart);
                try {
                    Behaviour b = cases[i].run(impls[k]);
                    w.u32(k), w.u32(i);
                    w.payload += static_cast<char>(b.todo ? 1 : 0);
                    w.i32(b.width), w.i32(b.height);
                    w.u32(static_cast<std::uint32_t>(b.values.size()));
                    w.payload.append(reinterpret_cast<const char*>(b.values.data()), b.values.size() * sizeof(float));
                    w.text(b.text);
                    w.send(kBehaviour);
                    if (b.todo) throw NotStarted();
                } catch (const NotStarted&) {
                    w.u32(k), w.u32(i), w.send(kNotStarted);
                    throw;
                } catch (const GlslCompileError& e) {
                    w.text(e.what());
                    w.send(kGlslError);
                    throw;
                } catch (const std::bad_alloc&) {
                    w.u32(k), w.u32(i), w.send(kOutOfMemory);
                    throw;
                } catch (const std::exception& e) {
                    w.u32(k), w.u32(i), w.text(e.what()), w.send(kThrew);
                }
            }
        w.u32(static_cast<std::uint32_t>(cases.size()));
        w.send(kEnd);
    } catch (...) {
    }
    std::fflush(nullptr);
    ::_exit(0);
}

// The processes that are this process's children now (a subreaper's orphans among them).
std::set<pid_t> childrenNow() {
    std::set<pid_t> pids;
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        std::ifstream in(task.path() / "children");
        pid_t p;
        while (in >> p) pids.insert(p);
    }
    return pids;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif

// How many processes are in process group `pgid` now (/proc/PID/stat's fifth field). The parent
// counts the child's group every 50 ms: the process-count limit then holds for root as well,
// whom RLIMIT_NPROC never stops, and its hit is known to the checker, not only to the code.
long groupProcesses(pid_t pgid) {
    long n = 0;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
        const std::string name = e.path().filename().string();
        if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::ifstream in(e.path() / "stat");
        std::string stat;
        std::getline(in, stat);
        const std::size_t close = stat.rfind(')');
        if (close == std::string::npos) continue;
        std::istringstream fields(stat.substr(close + 1));
        std::string state;
        long ppid = 0, pgrp = 0;
        if (fields >> state >> ppid >> pgrp && pgrp == pgid && state != "Z") ++n;
    }
    return n;
}

// How many processes the user runs now (RLIMIT_NPROC counts them all).
long userProcesses() {
    long n = 0;
    std::error_code ec;
    const uid_t uid = ::getuid();
    for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
        const std::string name = e.path().filename().string();
        if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
        struct stat st;
        if (::stat(e.path().c_str(), &st) == 0 && st.st_uid == uid) ++n;
    }
    return n;
}

void setLimit(int resource, rlim_t soft, rlim_t hard) {
    struct rlimit cur;
    if (::getrlimit(resource, &cur) != 0) return;
    if (cur.rlim_max != RLIM_INFINITY) hard = std::min(hard, cur.rlim_max), soft = std::min(soft, hard);
    struct rlimit r{soft, hard};
    ::setrlimit(resource, &r);
}

// What the contained child sent and how it ended.
struct ChildRun {
    std::vector<std::vector<Observed>> observed;  // [impl][case], in order
    bool ended = false, todo = false, outOfMemory = false, invalid = false, timedOut = false, tooManyProcesses = false;
    std::string glslError, loadError, invalidWhy;
    int lastCase = -1;     // the case running when it stopped
    int wstatus = 0;
    bool reaped = false;
    std::string output;    // the first outputKept bytes of stdout + stderr
    std::size_t outputBytes = 0;
    double cpuSec = 0;
};

void parseFrames(std::string& data, std::size_t impls, std::size_t nCases, ChildRun& r) {
    std::size_t at = 0;
    while (!r.invalid && data.size() - at >= 5) {
        const unsigned char type = static_cast<unsigned char>(data[at]);
        std::uint32_t len;
        std::memcpy(&len, data.data() + at + 1, 4);
        if (len > kMaxFrame) {
            r.invalid = true, r.invalidWhy = "frame too large";
            break;
        }
        if (data.size() - at - 5 < len) break;  // not complete yet
        const std::string payload = data.substr(at + 5, len);
        at += 5 + len;
        FrameReader f{payload};
        auto bad = [&](const char* why) { r.invalid = true, r.invalidWhy = why; };
        if (r.ended) {
            bad("data after the end");
            break;
        }
        // Each case of each implementation in order: the next frame is for (k, observed[k].size()).
        auto next = [&](std::uint32_t k, std::uint32_t i) {
            return k < impls && i < nCases && i == r.observed[k].size() &&
                   (k == 0 || r.observed[k - 1].size() == nCases);
        };
        switch (type) {
            case kCaseStart: {
                std::uint32_t k = f.u32(), i = f.u32();
                if (!f.ok || f.at != payload.size() || !next(k, i)) bad("case out of order");
                else r.lastCase = static_cast<int>(i);
                break;
            }
            case kBehaviour: {
                std::uint32_t k = f.u32(), i = f.u32();
                Observed o;
                if (f.need(1)) o.b.todo = payload[f.at++] != 0;
                o.b.width = f.i32(), o.b.height = f.i32();
                std::uint32_t n = f.u32();
                if (f.ok && n <= (payload.size() - f.at) / sizeof(float) && f.need(std::size_t(n) * sizeof(float))) {
                    o.b.values.resize(n);
                    std::memcpy(o.b.values.data(), payload.data() + f.at, std::size_t(n) * sizeof(float));
                    f.at += std::size_t(n) * sizeof(float);
                } else {
                    f.ok = false;
                }
                o.b.text = f.text();
                bool sizesAgree = o.b.width == 0
                                      ? o.b.height == 0
                                      : o.b.width > 0 && o.b.height > 0 && o.b.width <= 4096 && o.b.height <= 4096 &&
                                            std::size_t(o.b.width) * o.b.height * 3 == o.b.values.size();
                if (!f.ok || f.at != payload.size() || !next(k, i) || static_cast<int>(i) != r.lastCase || !sizesAgree)
                    bad("bad behaviour");
                else if (o.b.todo) r.todo = true;
                else r.observed[k].push_back(std::move(o));
                break;
            }
            case kThrew: {
                std::uint32_t k = f.u32(), i = f.u32();
                Observed o;
                o.kind = Observed::Kind::Threw;
                o.error = f.text();
                if (!f.ok || f.at != payload.size() || !next(k, i) || static_cast<int>(i) != r.lastCase)
                    bad("bad exception");
                else r.observed[k].push_back(std::move(o));
                break;
            }
            case kNotStarted:
            case kOutOfMemory: {
                std::uint32_t k = f.u32(), i = f.u32();
                if (!f.ok || f.at != payload.size() || k >= impls || static_cast<int>(i) != r.lastCase) bad("bad stop");
                else if (type == kNotStarted) r.todo = true;
                else r.outOfMemory = true;
                break;
            }
            case kGlslError:
            case kLoadError: {
                std::string t = f.text();
                if (!f.ok || f.at != payload.size()) bad("bad error");
                else (type == kGlslError ? r.glslError : r.loadError) = t;
                break;
            }
            case kEnd: {
                std::uint32_t n = f.u32();
                bool complete = n == nCases;
                for (const auto& o : r.observed) complete = complete && o.size() == nCases;
                if (!f.ok || f.at != payload.size() || !complete) bad("early end");
                else r.ended = true;
                break;
            }
            default: bad("unknown frame");
        }
    }
    data.erase(0, at);
}

// Runs childMain in a contained child and collects what it sent.
ChildRun runChild(const Exercise& ex, const std::function<std::vector<Impl>()>& load, std::size_t impls,
                  std::size_t nCases, std::uint32_t seed, const Limits& limits) {
    ChildRun r;
    r.observed.assign(impls, {});
    int res[2], outp[2];
    if (::pipe2(res, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    if (::pipe2(outp, O_CLOEXEC) != 0) {
        ::close(res[0]), ::close(res[1]);
        throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    }
    // Orphans (a grandchild whose parent died, even out of the process group) come back to us.
    ::prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0);
    const std::set<pid_t> before = childrenNow();
    const long nproc = ::getuid() == 0 ? -1 : userProcesses();
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        ::setpgid(0, 0);
        ::signal(SIGPIPE, SIG_DFL);
        int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) ::dup2(devnull, 0);
        ::dup2(outp[1], 1);
        ::dup2(outp[1], 2);
        ::dup2(res[1], 3);
        // Nothing else of the parent's stays open in the child (files, sockets, the GL driver's).
#ifdef SYS_close_range
        if (::syscall(SYS_close_range, 4u, ~0u, 0u) != 0)
#endif
            for (int fd = 4; fd < 4096; ++fd) ::close(fd);
        const rlim_t cpu = static_cast<rlim_t>(limits.wallSec) + 1;
        setLimit(RLIMIT_CPU, cpu, cpu + 1);
        // Not under AddressSanitizer (./run sanitize): its shadow memory reserves terabytes of address
        // space, so any RLIMIT_AS makes every mmap fail (the student's .so "failed to map segment").
        if (!kAddressSanitizer) setLimit(RLIMIT_AS, limits.memoryBytes, limits.memoryBytes);
        setLimit(RLIMIT_FSIZE, limits.fileBytes, limits.fileBytes);
        setLimit(RLIMIT_CORE, 0, 0);
        if (nproc >= 0)
            setLimit(RLIMIT_NPROC, static_cast<rlim_t>(nproc + limits.processes),
                     static_cast<rlim_t>(nproc + limits.processes));
        childMain(ex, load, seed, 3);
    }
    ::setpgid(pid, pid);  // also here: no window where the child is still in our group
    ::close(res[1]);
    ::close(outp[1]);

    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + std::chrono::seconds(limits.wallSec);
    std::optional<Clock::time_point> drainUntil;
    Clock::time_point nextCount = Clock::now();
    std::string data;
    bool resOpen = true, outOpen = true;
    char buf[65536];
    // Only while the child is not reaped is its pid surely its group's id (never someone else's).
    auto killAll = [&] {
        if (!r.reaped) ::killpg(pid, SIGKILL), ::kill(pid, SIGKILL);
        // Descendants that left the group (setsid) were reparented to us: they go too.
        for (pid_t p : childrenNow())
            if (!before.count(p) && p != pid) {
                ::kill(p, SIGKILL);
                ::waitpid(p, nullptr, 0);
            }
    };
    while (resOpen || outOpen || !r.reaped) {
        const auto now = Clock::now();
        if (!r.reaped && now >= deadline) {
            r.timedOut = true;
            killAll();
        }
        if (!r.reaped && !r.timedOut && !r.tooManyProcesses && now >= nextCount) {
            nextCount =
                now + std::chrono::milliseconds(50);  // not at every read: a flood of output comes in 64 KB reads
            if (groupProcesses(pid) > limits.processes) {
                r.tooManyProcesses = true;  // a fork bomb, or a pool of workers: the whole group goes
                killAll();
            }
        }
        if (drainUntil && now >= *drainUntil) break;  // the pipes held open by something we cannot reach
        if (!r.reaped) {
            siginfo_t info{};
            if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT | (r.timedOut ? 0 : WNOHANG)) == 0 &&
                info.si_pid == pid) {
                // exited, not reaped yet: a grandchild still holding the pipes (a sleeper) dies with its group
                killAll();
                struct rusage ru;
                while (::wait4(pid, &r.wstatus, 0, &ru) < 0 && errno == EINTR) {}
                r.reaped = true;
                r.cpuSec = ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
                killAll();  // and the orphans that left the group
                drainUntil = Clock::now() + std::chrono::milliseconds(500);
            }
        }
        struct pollfd fds[2];
        int n = 0;
        if (resOpen) fds[n++] = {res[0], POLLIN, 0};
        if (outOpen) fds[n++] = {outp[0], POLLIN, 0};
        if (n == 0) continue;
        int ready = ::poll(fds, n, 50);
        if (ready < 0 && errno != EINTR) break;
        for (int i = 0; i < n && ready > 0; ++i) {
            if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            ssize_t got = ::read(fds[i].fd, buf, sizeof buf);
            if (got < 0 && errno == EINTR) continue;
            bool isRes = fds[i].fd == res[0];
            if (got <= 0) {
                (isRes ? resOpen : outOpen) = false;
                continue;
            }
            if (isRes) {
                data.append(buf, static_cast<std::size_t>(got));
                parseFrames(data, impls, nCases, r);
                if (data.size() > kMaxFrame + 5 || r.invalid) {
                    if (!r.invalid) r.invalid = true, r.invalidWhy = "too much data";
                    killAll();
                }
            } else {
                r.outputBytes += static_cast<std::size_t>(got);
                if (r.output.size() < limits.outputKept)
                    r.output.append(buf, std::min(static_cast<std::size_t>(got), limits.outputKept - r.output.size()));
            }
        }
    }
    ::close(res[0]);
    ::close(outp[0]);
    if (!r.reaped) {
        killAll();
        ::waitpid(pid, &r.wstatus, 0);
        r.reaped = true;
    }
    if (!data.empty() && !r.invalid) r.invalid = true, r.invalidWhy = "a partial frame";
    return r;
}

// The first lines of the student's output, as the report shows them: control bytes escaped,
// long lines cut.
std::string firstLines(const ChildRun& r, std::size_t maxLines = 5) {
    if (r.outputBytes == 0) return {};
    std::string out, line;
    std::size_t lines = 0;
    auto flush = [&] {
        if (line.size() > 160) line = line.substr(0, 160) + "…";
        out += (out.empty() ? "" : "\n") + line;
        line.clear();
        ++lines;
    };
    for (char c : r.output) {
        if (lines >= maxLines) break;
        if (c == '\n') flush();
        else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) line += '?';
        else line += c;
    }
    if (lines < maxLines && !line.empty()) flush();
    std::size_t totalLines = static_cast<std::size_t>(std::count(r.output.begin(), r.output.end(), '\n'));
    if (r.outputBytes > r.output.size() || totalLines > lines)
        out += "\n" + i18n::format(_("… ({1} bytes in all)"), {std::to_string(r.outputBytes)});
    return out;
}

std::string labelOf(const std::vector<Case>& cases, int i) {
    if (i >= 0 && i < static_cast<int>(cases.size())) return cases[i].label;
    return _("loading your file");  // before the first case: a static initializer, the dlopen
}

std::string megabytes(unsigned long long bytes) { return std::to_string(bytes >> 20); }

// A child that stopped without its end frame: what stopped it, in one line.
Outcome stopped(const std::vector<Case>& cases, const ChildRun& r, const Limits& limits) {
    Outcome o;
    o.total = static_cast<int>(cases.size());
    const std::string where = labelOf(cases, r.lastCase);
    o.caseLabel = r.lastCase >= 0 ? where : std::string();
    const int sig = WIFSIGNALED(r.wstatus) ? WTERMSIG(r.wstatus) : 0;
    if (r.timedOut) {
        o.status = Status::TimedOut;
        o.limit = "time";
        o.message = i18n::format(_("took too long in {1} (more than {2} s)"), {where, std::to_string(limits.wallSec)});
    } else if (sig == SIGXCPU || (sig == SIGKILL && r.cpuSec >= limits.wallSec)) {
        o.status = Status::TimedOut;
        o.limit = "cpu";
        o.message = i18n::format(_("used more than {2} s of processor time in {1}"),
                                 {where, std::to_string(limits.wallSec + 1)});
    } else if (r.tooManyProcesses) {
        o.status = Status::Crashed;
        o.limit = "processes";
        o.message =
            i18n::format(_("started more than {2} processes in {1}"), {where, std::to_string(limits.processes)});
    } else if (sig == SIGXFSZ) {
        o.status = Status::Crashed;
        o.limit = "file-size";
        o.message =
            i18n::format(_("wrote a file larger than the limit ({2} MB) in {1}"), {where, megabytes(limits.fileBytes)});
    } else if (r.outOfMemory) {
        o.status = Status::Crashed;
        o.limit = "memory";
        o.message = i18n::format(_("asked for more memory than the limit ({2} MB) in {1}"),
                                 {where, megabytes(limits.memoryBytes)});
    } else if (r.invalid) {
        o.status = Status::Crashed;
        // r.invalidWhy (which frame was wrong) is for a developer; the student reads one line.
        o.message = i18n::format(_("crashed in {1}: what it sent the checker is not valid (did it write to a file "
                                   "descriptor it does not own?)"),
                                 {where});
    } else {
        o.status = Status::Crashed;
        std::string why =
            sig ? strsignal(sig) : i18n::format(_("exit status {1}"), {std::to_string(WEXITSTATUS(r.wstatus))});
        if (r.lastCase < 0)
            o.message = i18n::format(
                _("crashed while loading your file, before the first case ({1}): a global variable's initialisation?"),
                {why});
        else o.message = i18n::format(_("crashed in {1} ({2})"), {where, why});
    }
    return o;
}

}  // namespace

Impl loadStudent(const Exercise& ex, const std::string& libPath, const std::string& sourcePath) {
    if (ex.kind == Kind::Glsl) {
        std::ifstream in(sourcePath);
        if (!in) throw LoadError(i18n::format(_("cannot read {1}"), {sourcePath}));
        std::stringstream ss;
        ss << in.rdbuf();
        return Impl{nullptr, ss.str()};
    }
    void* lib = ::dlopen(libPath.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) throw LoadError(i18n::format(_("cannot load {1}: {2}"), {libPath, ::dlerror()}));
    std::string entry = std::string("ms_exercise_") + ex.symbol;
    auto get = reinterpret_cast<void* (*)()>(::dlsym(lib, entry.c_str()));
    if (!get)
        throw LoadError(
            i18n::format(_("{1} has no line MS_EXERCISE({2}) at its end (put it back)"), {sourcePath, ex.symbol}));
    return Impl{get(), {}};
}

Outcome runIsolated(const Exercise& ex, const std::function<Impl()>& load, std::uint32_t seed, const Limits& limits,
                    const std::string& outDir) {
    const std::vector<Case> cases = ex.cases(seed);
    ChildRun s = runChild(ex, [&] { return std::vector<Impl>{load()}; }, 1, cases.size(), seed, limits);
    Outcome o;
    o.total = static_cast<int>(cases.size());
    if (!s.loadError.empty()) {
        o.status = Status::Missing;
        o.message = s.loadError;
    } else if (!s.glslError.empty()) {
        o.status = Status::CompileError;
        o.message = s.glslError;
    } else if (s.todo && !s.invalid) {
        o.status = Status::Todo;
    } else if (!s.ended || s.invalid || s.timedOut) {
        o = stopped(cases, s, limits);
        // The cases before the stop still count.
        if (ex.kind == Kind::Cpp && !s.observed[0].empty()) {
            for (std::size_t i = 0; i < s.observed[0].size(); ++i) {
                const Observed& g = s.observed[0][i];
                bool pass = g.kind == Observed::Kind::Ran && sameBehaviour(cases[i].run(ex.reference), g.b, ex.tol);
                o.cases.push_back({cases[i].label, pass});
                o.passed += pass;
                o.failed += !pass;
            }
        }
    } else {
        // The expected behaviours, where the student's code never ran: here for C++; for GLSL in a
        // child of its own (a GL context must not live in this process, which forks the next checks).
        std::vector<Behaviour> expected;
        std::vector<std::vector<Observed>> trusted;
        if (ex.kind == Kind::Cpp) {
            expected = expectedInProcess(cases, ex.reference);
        } else {
            Limits l = limits;
            l.wallSec = std::max(limits.wallSec, 30);
            ChildRun t = runChild(ex, [&] {
                std::vector<Impl> v{ex.reference};
                for (const Mistake& m : ex.mistakes) v.push_back(m.impl);
                return v;
            }, 1 + ex.mistakes.size(), cases.size(), seed, l);
            if (!t.ended || t.invalid) {
                o.status = Status::Crashed;
                o.message =
                    i18n::format(_("the reference could not be rendered ({1}): is there an EGL driver (llvmpipe)?"),
                                 {stopped(cases, t, l).message});
                o.output = firstLines(s);
                return o;
            }
            for (const Observed& e : t.observed[0]) expected.push_back(e.b);
            trusted = std::move(t.observed);
        }
        auto mistakeOn = [&](std::size_t m, std::size_t i) {
            if (ex.kind == Kind::Glsl) return trusted[1 + m][i].b;
            return cases[i].run(ex.mistakes[m].impl);
        };
        o = judge(ex, cases, s.observed[0], expected, mistakeOn, outDir);
    }
    o.output = firstLines(s);
    return o;
}

Outcome runIsolated(const Exercise& ex, const std::function<Impl()>& load, std::uint32_t seed, int timeLimitSec,
                    const std::string& outDir) {
    Limits limits;
    limits.wallSec = timeLimitSec;
    return runIsolated(ex, load, seed, limits, outDir);
}

// ---------------------------------------------------------------- programs, the cache

int runProgram(const std::vector<std::string>& argv, const std::string& logPath, int timeoutSec, std::string* why) {
    if (argv.empty()) return -1;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attr;
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, logPath.empty() ? "/dev/null" : logPath.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawnattr_setpgroup(&attr, 0);  // its own group: killed whole at the limit
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    pid_t pid = -1;
    int rc = ::posix_spawn(&pid, args[0], &actions, &attr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) {
        if (why) *why = i18n::format(_("cannot start {1}: {2}"), {argv[0], std::strerror(rc)});
        return -1;
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSec);
    int status = 0;
    for (;;) {
        siginfo_t info{};
        int w = ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT | (timeoutSec > 0 ? WNOHANG : 0));
        if (w == 0 && info.si_pid == pid) break;
        if (w < 0 && errno != EINTR) return -1;
        if (timeoutSec > 0 && std::chrono::steady_clock::now() >= deadline) {
            ::killpg(pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
            if (why) *why = i18n::format(_("{1} took more than {2} s"), {argv[0], std::to_string(timeoutSec)});
            return -1;
        }
        if (timeoutSec > 0) ::usleep(20000);
    }
    ::killpg(pid, SIGKILL);  // exited, not reaped yet: anything it left behind in its group goes
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (why) *why = strsignal(WTERMSIG(status));
    return -1;
}

std::string hashHex(const std::string& bytes) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string defaultCacheDir(const std::string& workFolder) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path abs = fs::absolute(workFolder, ec);
    fs::path canon = fs::weakly_canonical(abs, ec);
    if (ec) canon = abs;
    return (fs::path(MATHSYNTH_EXERCISE_LIB_DIR) / ("work-" + hashHex(canon.string()))).string();
}

}  // namespace ms::exercise
