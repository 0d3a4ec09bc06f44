// The checks' runner: in this process (runChecks) or in a child with a time limit (runIsolated).
#include "exercise/exercise.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

#include "core/language.hpp"
#include "exercise/glsl_image.hpp"
#include "exercise/todo.hpp"
#include "image/image.hpp"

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

std::string number(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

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
                img.at(x, expected.height - 1 - y)[c] = static_cast<std::uint8_t>(std::lround(std::clamp(d * 4.0f, 0.0f, 1.0f) * 255.0f));
            }
    image::writePng(path, img);
}

}  // namespace

Outcome runChecks(const Exercise& ex, const Impl& impl, std::uint32_t seed,
                  const std::function<void(const std::string&)>& announce, const std::string& outDir) {
    Outcome out;
    std::vector<Case> cases = ex.cases(seed);
    out.total = static_cast<int>(cases.size());
    std::vector<Behaviour> got(cases.size()), expected(cases.size());
    int failing = -1;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        if (announce) announce(cases[i].label);
        try {
            got[i] = cases[i].run(impl);
        } catch (const NotStarted&) {
            out.status = Status::Todo;
            return out;
        } catch (const GlslCompileError& e) {
            out.status = Status::CompileError;
            out.message = e.what();
            return out;
        } catch (const std::exception& e) {
            out.status = Status::Failing;
            out.caseLabel = cases[i].label;
            out.input = cases[i].input;
            out.message = i18n::format(_("threw an exception: {1}"), {e.what()});
            return out;
        }
        if (got[i].todo) {
            out.status = Status::Todo;
            return out;
        }
        expected[i] = cases[i].run(ex.reference);
        if (!sameBehaviour(expected[i], got[i], ex.tol, &worst)) {
            failing = static_cast<int>(i);
            break;
        }
        ++out.passed;
    }
    if (failing < 0) {
        out.status = Status::Done;
        return out;
    }
    const Case& c = cases[failing];
    out.status = Status::Failing;
    out.caseLabel = c.label;
    out.input = c.input;
    out.expected = expected[failing].text;
    out.got = got[failing].text;
    std::size_t wi = std::min(worst, expected[failing].values.size() - 1);
    if (expected[failing].width > 0 && got[failing].values.size() == expected[failing].values.size()) {
        out.where = i18n::format(_("worst {1}: expected {2}, got {3}"),
                                 {whereOf(expected[failing], wi), number(expected[failing].values[wi]), number(got[failing].values[wi])});
        if (!outDir.empty()) {
            std::filesystem::create_directories(outDir);
            out.diffImage = outDir + "/" + ex.id + "-diff.png";
            writeDiff(expected[failing], got[failing], out.diffImage);
        }
    }
    // Which known mistake, if any: the student's behaviour equals the mistake's on every case run.
    for (const Mistake& m : ex.mistakes) {
        bool matches = true;
        for (int i = 0; i <= failing && matches; ++i) {
            Behaviour mb = cases[i].run(m.impl);
            matches = sameBehaviour(mb, got[i], ex.tol);
        }
        if (matches) {
            out.mistakeId = m.id;
            break;
        }
    }
    return out;
}

// ---------------------------------------------------------------- the child process

namespace {

// One field per line, newlines escaped.
std::string escape(const std::string& s) {
    std::string r;
    for (char c : s) r += c == '\n' ? '\x1f' : c;
    return r;
}
std::string unescape(const std::string& s) {
    std::string r;
    for (char c : s) r += c == '\x1f' ? '\n' : c;
    return r;
}

void writeAll(int fd, const std::string& s) {
    const char* p = s.data();
    std::size_t left = s.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        p += n;
        left -= static_cast<std::size_t>(n);
    }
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
        throw LoadError(i18n::format(_("{1} has no line MS_EXERCISE({2}) at its end (put it back)"), {sourcePath, ex.symbol}));
    return Impl{get(), {}};
}

Outcome runIsolated(const Exercise& ex, const std::function<Impl()>& load, std::uint32_t seed, int timeLimitSec,
                    const std::string& outDir) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::fflush(nullptr);
    pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        ::close(fds[0]);
        std::signal(SIGALRM, SIG_DFL);
        ::alarm(static_cast<unsigned>(timeLimitSec));
        Outcome o;
        try {
            Impl impl = load();
            o = runChecks(ex, impl, seed, [&](const std::string& label) { writeAll(fds[1], "case\t" + escape(label) + "\n"); },
                          outDir);
        } catch (const LoadError& e) {
            o.status = Status::Missing;
            o.message = e.what();
        } catch (const std::exception& e) {
            o.status = Status::Failing;
            o.message = e.what();
        }
        std::string msg = "status\t" + std::string(statusId(o.status)) + "\n" + "passed\t" + std::to_string(o.passed) + "\n" +
                          "total\t" + std::to_string(o.total) + "\n" + "label\t" + escape(o.caseLabel) + "\n" + "input\t" +
                          escape(o.input) + "\n" + "expected\t" + escape(o.expected) + "\n" + "got\t" + escape(o.got) + "\n" +
                          "where\t" + escape(o.where) + "\n" + "mistake\t" + escape(o.mistakeId) + "\n" + "message\t" +
                          escape(o.message) + "\n" + "diff\t" + escape(o.diffImage) + "\n" + "end\t\n";
        writeAll(fds[1], msg);
        ::close(fds[1]);
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string data;
    char buf[4096];
    for (;;) {
        ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        data.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int wstatus = 0;
    while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {}

    Outcome o;
    std::string lastCase, status;
    std::size_t pos = 0;
    while (pos < data.size()) {
        std::size_t nl = data.find('\n', pos);
        if (nl == std::string::npos) break;
        std::string line = data.substr(pos, nl - pos);
        pos = nl + 1;
        std::size_t tab = line.find('\t');
        if (tab == std::string::npos) continue;
        std::string key = line.substr(0, tab), value = unescape(line.substr(tab + 1));
        if (key == "case") lastCase = value, ++o.total;
        else if (key == "status") status = value;
        else if (key == "passed") o.passed = std::stoi(value);
        else if (key == "total") o.total = std::stoi(value);
        else if (key == "label") o.caseLabel = value;
        else if (key == "input") o.input = value;
        else if (key == "expected") o.expected = value;
        else if (key == "got") o.got = value;
        else if (key == "where") o.where = value;
        else if (key == "mistake") o.mistakeId = value;
        else if (key == "message") o.message = value;
        else if (key == "diff") o.diffImage = value;
    }
    if (!status.empty() && WIFEXITED(wstatus)) {
        for (Status s : {Status::Done, Status::Failing, Status::Todo, Status::CompileError, Status::Crashed,
                         Status::TimedOut, Status::Missing})
            if (status == statusId(s)) o.status = s;
        return o;
    }
    // The child died before it could report: name the case it was in.
    o.caseLabel = lastCase;
    o.passed = std::max(0, o.total - 1);
    if (WIFSIGNALED(wstatus) && WTERMSIG(wstatus) == SIGALRM) {
        o.status = Status::TimedOut;
        o.message = i18n::format(_("took too long in {1} (more than {2} s)"), {lastCase, std::to_string(timeLimitSec)});
    } else {
        o.status = Status::Crashed;
        std::string why = WIFSIGNALED(wstatus) ? strsignal(WTERMSIG(wstatus))
                                               : i18n::format(_("exit status {1}"), {std::to_string(WEXITSTATUS(wstatus))});
        o.message = i18n::format(_("crashed in {1} ({2})"), {lastCase, why});
    }
    return o;
}

}  // namespace ms::exercise
