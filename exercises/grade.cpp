// ./run grade DIR... : the teacher's class table. Each student's folder is
// checked by exercise_check, one exercise at a time, inside Debian's bubblewrap: the whole system
// read-only, a fresh read-only /dev and /proc, a private /tmp and /run, no network, its own
// PID, IPC and UTS namespaces, no capability (even when run as root), the student's folder
// read-only, and one writable folder made for that check alone (the checker's build and its
// JSON), removed afterwards. A sandbox that does not end in time is killed whole; a student that
// crashes, loops or does not compile gets those words in the row, and the run goes on.
//
// The verdict is read by this process from the checker's JSON, after the sandbox has ended (no
// process of it is left to rewrite the file), and a mistake id is kept only when the registry
// knows it for that exercise. Each exercise gets a fresh writable folder, so code run for one
// exercise cannot plant a build or a result for another.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <csignal>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "core/number.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/language.hpp"
#include "grade.hpp"

namespace fs = std::filesystem;
using namespace ms;
using namespace ms::grade;
using ms::exercise::Exercise;
using i18n::format;

namespace {

volatile std::sig_atomic_t gStop = 0;  // Ctrl+C: the sandboxes are killed, the temporary folders removed
void onSignal(int) { gStop = 1; }

constexpr int kCompileAllowanceSec = 30;  // beyond the checks' own limit: compiling one exercise

struct Options {
    std::vector<fs::path> dirs;
    std::optional<std::uint32_t> seed;
    fs::path csv, html;
    int jobs = 2;
    int timeLimit = 10;
    std::optional<i18n::Language> lang;
    std::vector<std::string> only;
    bool noSandbox = false;
};

const char* kUsage = N_(
    "usage: ./run grade DIR... [options]\n"
    "Checks every student's exercises, each student in a sandbox, and prints the class table.\n"
    "  DIR                  a student's folder (it holds chapter folders such as 01_homogeneous),\n"
    "                       or a folder of student folders\n"
    "  --seed N             your seed for the random inputs (default: one drawn at random, printed)\n"
    "  --csv PATH           also write the table as CSV (one row per student)\n"
    "  --html PATH          also write a page: the coloured table, success rates, frequent mistakes\n"
    "  --jobs N             students checked at the same time (default 2)\n"
    "  --time-limit S       seconds each exercise's checks may run (default 10; GLSL three times that);\n"
    "                       a sandbox is killed 30 s after that (its compilation included)\n"
    "  --exercises A,B,...  only these exercises (default: all, in the course's order)\n"
    "  --lang fr|en         the language (default: from the environment)\n"
    "  --no-sandbox         UNSAFE: run the students' code unconfined, with your rights\n"
    "Exit status: 0 when every student was graded, 1 when an output could not be written, 2 for bad usage.");

// Installed, the program has its installed name and the student's folder is ~/mathsynth-exercises
// (cmake/Install.cmake, core/config.hpp): the text says so, from the one translated usage.
std::string usage() { return config::withInstalledNames(_(kUsage)); }


int parseInt(const std::string& flag, const std::string& v, int lo, int hi) {
    return static_cast<int>(num::integerFlag(flag, v, lo, hi));
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(format(_("{1} needs a value (see --help)"), {a}));
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::cout << usage() << "\n";
            std::exit(0);
        } else if (a == "--seed") {
            o.seed = static_cast<std::uint32_t>(parseInt(a, value(), 1, 2147483647));
            if (*o.seed == exercise::kDefaultSeed)
                throw UsageError(format(_("--seed {1} is the seed every student sees by default: choose another"),
                                        {std::to_string(*o.seed)}));
        } else if (a == "--csv") o.csv = value();
        else if (a == "--html") o.html = value();
        else if (a == "--jobs") o.jobs = parseInt(a, value(), 1, 64);
        else if (a == "--time-limit") o.timeLimit = parseInt(a, value(), 1, 600);
        else if (a == "--no-sandbox") o.noSandbox = true;
        else if (a == "--exercises") {
            std::stringstream list(value());
            for (std::string id; std::getline(list, id, ',');) {
                if (!exercise::find(id)) {
                    std::string all;
                    for (const Exercise* ex : exercise::all()) all += std::string(all.empty() ? "" : ", ") + ex->id;
                    throw UsageError(format(_("no exercise named \"{1}\" (allowed: {2})"), {id, all}));
                }
                o.only.push_back(id);
            }
        } else if (a == "--lang") {
            std::string v = value();
            o.lang = i18n::parse(v);
            if (!o.lang) throw UsageError(format(_("--lang wants fr or en, not \"{1}\""), {v}));
        } else if (!a.empty() && a[0] == '-') throw UsageError(format(_("unknown option {1} (see --help)"), {a}));
        else o.dirs.push_back(a);
    }
    if (o.dirs.empty())
        throw UsageError(_("name at least one student's folder, or a folder of student folders (see --help)"));
    for (const fs::path* out : {&o.csv, &o.html})
        if (!out->empty() && (!fs::is_directory(fs::absolute(*out).parent_path()) || fs::is_directory(*out)))
            throw UsageError(
                format(_("cannot write {1}: its folder does not exist or it is a folder"), {out->string()}));
    return o;
}

// ---------------------------------------------------------------- the students

bool isStudent(const fs::path& dir) {
    std::error_code ec;
    for (const Exercise* ex : exercise::all())
        if (fs::is_directory(dir / ex->chapter, ec)) return true;
    return false;
}

std::vector<Student> findStudents(const std::vector<fs::path>& dirs) {
    std::vector<Student> students;
    std::set<fs::path> seen;
    auto add = [&](const fs::path& dir) {
        fs::path abs = fs::canonical(dir);
        if (seen.insert(abs).second) students.push_back({dir.filename().string(), abs, {}});
    };
    for (const fs::path& given : dirs) {
        fs::path dir = given.filename().empty() ? given.parent_path() : given;  // "class/" names "class"
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) throw UsageError(format(_("{1} is not a folder"), {given.string()}));
        if (isStudent(dir)) {
            add(dir);
            continue;
        }
        std::vector<fs::path> inside;
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_directory() && entry.path().filename().string()[0] != '.' && isStudent(entry.path()))
                inside.push_back(entry.path());
        if (inside.empty())
            throw UsageError(format(
                _("{1} holds no student's folder (a student's folder holds chapter folders such as 01_homogeneous)"),
                {given.string()}));
        std::sort(inside.begin(), inside.end());
        for (const fs::path& p : inside) add(p);
    }
    // Two folders of one name (a/alice, b/alice): the table shows the paths instead.
    std::map<std::string, int> count;
    for (const Student& s : students) ++count[s.name];
    for (Student& s : students)
        if (count[s.name] > 1) s.name = s.dir.string();
    std::sort(students.begin(), students.end(), [](const Student& a, const Student& b) { return a.name < b.name; });
    return students;
}

// ---------------------------------------------------------------- the sandbox

std::string findOnPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path && *path ? path : "/usr/local/bin:/usr/bin:/bin");
    for (std::string d; std::getline(dirs, d, ':');)
        if (!d.empty() && ::access((fs::path(d) / program).c_str(), X_OK) == 0) return (fs::path(d) / program).string();
    return {};
}

struct Launcher {
    bool sandboxed = true;
    std::string bwrap;
    std::vector<fs::path> rebind;  // trees the checker needs that /tmp's or /run's private mount would hide
    std::string cacheFlag;         // the checker's build folder flag: --cache (per-folder cache) or --lib-dir
};

bool hiddenByPrivateMounts(const fs::path& p) {
    const std::string s = p.string();
    return s.rfind("/tmp/", 0) == 0 || s.rfind("/run/", 0) == 0 || s.rfind("/var/run/", 0) == 0;
}

// The command that runs `command` for `student`, `work` being the only writable folder.
std::vector<std::string> wrap(const Launcher& l, const fs::path& student, const fs::path& work,
                              const std::vector<std::string>& command) {
    if (!l.sandboxed) return command;
    std::vector<std::string> a = {
        l.bwrap, "--die-with-parent", "--new-session", "--unshare-net", "--unshare-pid", "--unshare-ipc",
        "--unshare-uts", "--unshare-cgroup-try",
        // Root keeps every capability in bwrap unless told: with them a student could remount / rw.
        "--cap-drop", "ALL", "--ro-bind", "/", "/",
        // A fresh /dev, read-only but for a small /dev/shm: no file in memory beyond 64 MiB.
        "--dev", "/dev", "--size", std::to_string(64u << 20), "--tmpfs", "/dev/shm", "--remount-ro", "/dev", "--proc",
        "/proc",
        // /proc/sys and /proc/sysrq-trigger are writable by uid 0 without any capability.
        "--remount-ro", "/proc", "--size", std::to_string(512u << 20), "--tmpfs", "/tmp",
        // Unix sockets (D-Bus, a container daemon) accept connections on a read-only mount.
        "--size", std::to_string(1u << 20), "--tmpfs", "/run"};
    for (const fs::path& p : l.rebind) a.insert(a.end(), {"--ro-bind-try", p.string(), p.string()});
    a.insert(a.end(), {"--ro-bind",
                       student.string(),
                       student.string(),
                       "--bind",
                       work.string(),
                       work.string(),
                       "--chdir",
                       work.string(),
                       "--clearenv",
                       "--setenv",
                       "PATH",
                       "/usr/local/bin:/usr/bin:/bin",
                       "--setenv",
                       "HOME",
                       work.string(),
                       "--setenv",
                       "TMPDIR",
                       "/tmp",
                       "--setenv",
                       "LANG",
                       "C.UTF-8",
                       "--setenv",
                       "MESA_SHADER_CACHE_DISABLE",
                       "true"});
    // The roots the checker may be pointed to, and a sanitizer build's options (./run sanitize).
    for (const char* name :
         {"MATHSYNTH_LOCALE_DIR", "MATHSYNTH_SHADER_DIR", "ASAN_OPTIONS", "LSAN_OPTIONS", "UBSAN_OPTIONS"})
        if (const char* v = std::getenv(name)) a.insert(a.end(), {"--setenv", name, v});
    a.push_back("--");
    a.insert(a.end(), command.begin(), command.end());
    return a;
}

constexpr std::size_t kKept = 16384;

struct Ran {
    bool timedOut = false, started = true;
    int status = 0;        // waitpid's
    std::string stderrHead;  // the first kKept bytes (stdout too with keepStdout)
};

// Starts argv in its own process group (stdin and stdout on /dev/null), kills the whole group at
// the limit, and returns how it ended. Never through a shell.
Ran runLimited(const std::vector<std::string>& argv, int limitSec, bool keepStdout = false) {
    Ran r;
    int errPipe[2];
    if (::pipe2(errPipe, O_CLOEXEC) != 0) throw RuntimeError(std::string("pipe: ") + std::strerror(errno));
    std::vector<char*> args;
    for (const std::string& s : argv) args.push_back(const_cast<char*>(s.c_str()));
    args.push_back(nullptr);
    pid_t pid = ::fork();
    if (pid < 0) throw RuntimeError(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {  // only async-signal-safe calls from here to exec
        ::setpgid(0, 0);
        int devNull = ::open("/dev/null", O_RDWR);
        ::dup2(devNull, 0);
        ::dup2(keepStdout ? errPipe[1] : devNull, 1);
        ::dup2(errPipe[1], 2);
        struct rlimit core = {0, 0}, cpu = {rlim_t(limitSec), rlim_t(limitSec)},
                      fsize = {rlim_t(256) << 20, rlim_t(256) << 20};
        ::setrlimit(RLIMIT_CORE, &core);    // no core file of a student's crash
        ::setrlimit(RLIMIT_CPU, &cpu);      // each process, beside the wall-clock limit below
        ::setrlimit(RLIMIT_FSIZE, &fsize);  // no file bigger than 256 MiB in the writable folder
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    ::close(errPipe[1]);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(limitSec);
    bool open = true, exited = false;
    while (!exited) {
        if (open) {
            struct pollfd p = {errPipe[0], POLLIN, 0};
            if (::poll(&p, 1, 100) > 0) {
                char buf[4096];
                ssize_t n = ::read(errPipe[0], buf, sizeof buf);
                if (n > 0 && r.stderrHead.size() < kKept)
                    r.stderrHead.append(buf, std::min<std::size_t>(n, kKept - r.stderrHead.size()));
                if (n == 0) open = false;
            }
        } else std::this_thread::sleep_for(std::chrono::milliseconds(50));
        pid_t w = ::waitpid(pid, &r.status, WNOHANG);
        if (w == pid) exited = true;
        else if (!exited && (gStop || std::chrono::steady_clock::now() > deadline)) {
            r.timedOut = !gStop;
            ::kill(-pid, SIGKILL);  // the whole group; bwrap's --die-with-parent takes the sandbox down with it
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {}
            exited = true;
        }
    }
    ::close(errPipe[0]);
    if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 127 && r.stderrHead.empty()) r.started = false;
    return r;
}

std::string firstLine(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    return line.size() > 300 ? line.substr(0, 300) + "…" : line;
}

// The sandbox is refused here in one line when it cannot be made: never a silent run without it.
Launcher makeLauncher(bool noSandbox) {
    Launcher l;
    l.sandboxed = !noSandbox;
    // The checker's own --help says which build-folder flag it takes (--cache once it keys its cache by folder).
    Ran help = runLimited({MATHSYNTH_EXERCISE_CHECK_BIN, "--lang", "en", "--help"}, 30, true);
    if (!help.started || help.stderrHead.find("--stubs") == std::string::npos)
        throw RuntimeError(format(_("cannot run the checker {1}"), {MATHSYNTH_EXERCISE_CHECK_BIN}));
    l.cacheFlag = help.stderrHead.find("--cache ") != std::string::npos ? "--cache" : "--lib-dir";
    if (noSandbox) return l;
    l.bwrap = findOnPath("bwrap");
    if (l.bwrap.empty())
        throw RuntimeError(
            _("cannot sandbox the students: bwrap is not installed (Debian package bubblewrap; ./run installs it); "
              "--no-sandbox runs their code unconfined (unsafe)"));
    fs::path build = fs::path(MATHSYNTH_EXERCISE_CHECK_BIN).parent_path().parent_path();
    for (const char* p : {config::stubsDir(), config::ownLocaleDir(), config::exerciseMathLib(), MATHSYNTH_LOCALE_DIR,
                          MATHSYNTH_SHADER_DIR})
        if (hiddenByPrivateMounts(p)) l.rebind.push_back(p);
    for (const std::string& p : config::exerciseIncludeDirs())
        if (hiddenByPrivateMounts(p)) l.rebind.push_back(p);
    if (hiddenByPrivateMounts(build)) l.rebind.push_back(build);
    for (const char* name : {"MATHSYNTH_LOCALE_DIR", "MATHSYNTH_SHADER_DIR"})
        if (const char* v = std::getenv(name); v && *v && hiddenByPrivateMounts(v)) l.rebind.push_back(v);
    // A trial run: bwrap fails here when this system forbids namespaces.
    // A fresh folder of its own (mkdtemp): the removal below can only take what this run made.
    std::string probeTemplate = (fs::temp_directory_path() / "mathsynth-grade-probe-XXXXXX").string();
    if (!::mkdtemp(probeTemplate.data()))
        throw RuntimeError(format(_("cannot write {1}: {2}"), {probeTemplate, std::strerror(errno)}));
    const fs::path probe = probeTemplate;
    Ran r = runLimited(wrap(l, probe, probe, {"/bin/true"}), 30);
    fs::remove_all(probe);
    if (r.timedOut || !WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0)
        throw RuntimeError(
            format(_("cannot sandbox the students: {1} (bwrap needs user namespaces: as root it works; otherwise "
                     "sysctl kernel.unprivileged_userns_clone=1); --no-sandbox runs their code unconfined (unsafe)"),
                   {r.stderrHead.empty() ? _("bwrap failed") : firstLine(r.stderrHead)}));
    return l;
}

// ---------------------------------------------------------------- the checker's JSON

// Just enough JSON for the checker's output: objects of strings and numbers, arrays of them.
struct JsonReader {
    const std::string& s;
    std::size_t i = 0;
    void ws() { while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i; }
    bool eat(char c) { ws(); if (i < s.size() && s[i] == c) { ++i; return true; } return false; }
    void expect(char c) {
        if (!eat(c)) throw std::runtime_error("JSON: '" + std::string(1, c) + "' expected at " + std::to_string(i));
    }
    std::string string() {
        expect('"');
        std::string out;
        while (i < s.size() && s[i] != '"') {
            char c = s[i++];
            if (c == '\\' && i < s.size()) {
                char e = s[i++];
                out += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'u' ? (i += 4, '?') : e;
            } else out += c;
        }
        expect('"');
        return out;
    }
    // Skips any value; fills `fields` with an object's string and number members.
    void value(std::map<std::string, std::string>* fields = nullptr,
               std::vector<std::map<std::string, std::string>>* items = nullptr) {
        ws();
        if (i >= s.size()) throw std::runtime_error("JSON: truncated");
        if (s[i] == '"') { string(); return; }
        if (eat('{')) {
            if (eat('}')) return;
            do {
                std::string key = string();
                expect(':');
                ws();
                if (fields && i < s.size() && s[i] == '"') (*fields)[key] = string();
                else if (key == "exercises" && items && eat('[')) {
                    if (!eat(']')) {
                        do { items->emplace_back(); value(&items->back()); } while (eat(','));
                        expect(']');
                    }
                } else {
                    std::size_t from = i;
                    value();
                    if (fields) (*fields)[key] = s.substr(from, i - from);
                }
            } while (eat(','));
            expect('}');
            return;
        }
        if (eat('[')) {
            if (eat(']')) return;
            do value(); while (eat(','));
            expect(']');
            return;
        }
        std::size_t from = i;
        while (i < s.size() &&
               (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '-' || s[i] == '+' || s[i] == '.'))
            ++i;
        if (i == from) throw std::runtime_error("JSON: unexpected '" + std::string(1, s[i]) + "'");
    }
};

Cell verdictFrom(const Exercise& ex, const fs::path& json) {
    std::error_code ec;
    if (!fs::is_regular_file(json, ec) || fs::file_size(json, ec) > (4u << 20)) return {Verdict::Error, "", ""};
    std::ifstream in(json);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    JsonReader reader{text};
    std::vector<std::map<std::string, std::string>> items;
    try {
        reader.value(nullptr, &items);
    } catch (const std::exception& e) {
        return {Verdict::Error, "", format(_("the checker's results are unreadable ({1})"), {e.what()})};
    }
    for (auto& item : items) {
        if (item["name"] != ex.id) continue;
        const std::string& status = item["status"];
        Cell c;
        c.message = firstLine(item["message"]);
        if (status == "done") c.verdict = Verdict::Done;
        else if (status == "todo") c.verdict = Verdict::Todo;
        else if (status == "compile-error") c.verdict = Verdict::CompileError;
        else if (status == "crashed") c.verdict = Verdict::Crashed;
        else if (status == "timeout") c.verdict = Verdict::Timeout;
        else if (status == "missing") c.verdict = Verdict::Missing;
        else if (status == "failing") {
            c.verdict = Verdict::Failing;
            for (const exercise::Mistake& m : ex.mistakes)
                if (item["mistake"] == m.id) c.mistake = m.id;  // only a mistake this exercise knows
        } else
            return {Verdict::Error, "", format(_("the checker gave an unknown status \"{1}\""), {firstLine(status)})};
        return c;
    }
    return {Verdict::Error, "", format(_("the checker's results do not mention {1}"), {ex.id})};
}

// ---------------------------------------------------------------- one student, one exercise

Cell gradeOne(const Launcher& l, const Options& o, std::uint32_t seed, const fs::path& root, const Student& s,
              const Exercise& ex) {
    std::error_code ec;
    if (!fs::is_regular_file(s.dir / ex.file(), ec))
        return {Verdict::Missing, "", format(_("no file {1}"), {ex.file()})};
    char tpl[PATH_MAX];
    std::snprintf(tpl, sizeof tpl, "%s/%s-XXXXXX", root.c_str(), ex.id);
    if (!::mkdtemp(tpl))
        throw RuntimeError(format(_("cannot create a folder in {1}: {2}"), {root.string(), std::strerror(errno)}));
    const fs::path work = tpl;
    fs::create_directories(work / "build");  // the checker's build folder (--lib-dir today, --cache once it has one)
    const bool glsl = ex.kind == exercise::Kind::Glsl;
    const int limit = (glsl ? 3 : 1) * o.timeLimit + kCompileAllowanceSec;
    std::vector<std::string> checker = {MATHSYNTH_EXERCISE_CHECK_BIN,
                                        "--lang",
                                        i18n::code(i18n::current()),
                                        "--stubs",
                                        s.dir.string(),
                                        l.cacheFlag,
                                        (work / "build").string(),
                                        "--json",
                                        (work / "result.json").string(),
                                        "--seed",
                                        std::to_string(seed),
                                        "--time-limit",
                                        std::to_string(o.timeLimit),
                                        ex.id};
    Ran r = runLimited(wrap(l, s.dir, work, checker), limit);
    Cell c;
    if (r.timedOut)
        c = {Verdict::Timeout, "",
             format(_("the sandbox did not end within {1} s (compiling and checking): killed"),
                    {std::to_string(limit)})};
    else if (!r.started) c = {Verdict::Error, "", _("the sandbox could not start")};
    else {
        c = verdictFrom(ex, work / "result.json");
        if (c.verdict == Verdict::Error && c.message.empty()) {
            // bwrap exits with 128 + N when the checker died of signal N.
            const int code = WIFEXITED(r.status) ? WEXITSTATUS(r.status) : 0;
            const int sig = WIFSIGNALED(r.status) ? WTERMSIG(r.status) : l.sandboxed && code > 128 ? code - 128 : 0;
            // The signal's name, not strsignal(): its French text is not UTF-8 under LC_CTYPE=C.
            const char* abbrev = sig > 0 ? ::sigabbrev_np(sig) : nullptr;
            std::string why = sig > 0 ? format(_("killed by signal {1}"),
                                               {abbrev ? std::string("SIG") + abbrev : std::to_string(sig)})
                                      : format(_("exit status {1}"), {std::to_string(code)});
            c.message = format(_("the checker gave no result ({1})"), {why});
            if (!r.stderrHead.empty()) c.message += ": " + firstLine(r.stderrHead);
        }
    }
    fs::remove_all(work, ec);
    // "/home/t/class/alice/02_transforms/translation.cpp:19:37: error: ..." reads better from the student's folder.
    for (std::size_t at; (at = c.message.find(s.dir.string() + "/")) != std::string::npos;)
        c.message.erase(at, s.dir.string().size() + 1);
    return c;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path root;
    try {
        const char* localeEnv = std::getenv("MATHSYNTH_LOCALE_DIR");
        i18n::init(i18n::fromEnvironment(), localeEnv && *localeEnv ? localeEnv : MATHSYNTH_LOCALE_DIR);
        for (int i = 1; i + 1 < argc; ++i)
            if (std::string(argv[i]) == "--lang")
                if (auto lang = i18n::parse(argv[i + 1])) i18n::select(*lang);
        Options o = parse(argc, argv);
        if (o.lang) i18n::select(*o.lang);

        ClassResult result;
        for (const Exercise* ex : exercise::all())
            if (o.only.empty() || std::find(o.only.begin(), o.only.end(), ex->id) != o.only.end())
                result.exercises.push_back(ex);
        result.students = findStudents(o.dirs);
        // An output that cannot be written fails now, not after the whole class has been graded.
        for (const fs::path* out : {&o.csv, &o.html})
            if (!out->empty()) {
                std::string probe = fs::absolute(*out).string() + ".XXXXXX";
                int fd = ::mkstemp(probe.data());
                if (fd < 0)
                    throw RuntimeError(format(_("cannot write {1}: {2}"), {out->string(), std::strerror(errno)}));
                ::close(fd);
                ::unlink(probe.c_str());
            }
        Launcher launcher = makeLauncher(o.noSandbox);
        if (o.noSandbox)
            std::cerr << "grade: " << _("UNSAFE: --no-sandbox: the students' code runs unconfined, with your rights")
                      << "\n";

        if (o.seed) result.seed = *o.seed;
        else {
            std::random_device device;
            std::uniform_int_distribution<std::uint32_t> draw(1, 2147483647);
            do result.seed = draw(device); while (result.seed == exercise::kDefaultSeed);
            std::cout << format(_("Seed {1}, drawn at random: --seed {1} grades the same way again."),
                                {std::to_string(result.seed)})
                      << "\n";
        }

        struct sigaction sa {};
        sa.sa_handler = onSignal;
        ::sigaction(SIGINT, &sa, nullptr);
        ::sigaction(SIGTERM, &sa, nullptr);
        char tpl[PATH_MAX];
        std::snprintf(tpl, sizeof tpl, "%s/mathsynth-grade-XXXXXX", fs::temp_directory_path().c_str());
        if (!::mkdtemp(tpl))
            throw RuntimeError(format(_("cannot create a folder in {1}: {2}"),
                                      {fs::temp_directory_path().string(), std::strerror(errno)}));
        root = tpl;

        // `jobs` students at a time; each student's exercises one after the other.
        std::atomic<std::size_t> next{0};
        std::mutex printing;
        std::exception_ptr failure;
        auto worker = [&] {
            for (std::size_t i; !gStop && (i = next++) < result.students.size();) {
                Student& s = result.students[i];
                auto start = std::chrono::steady_clock::now();
                try {
                    for (const Exercise* ex : result.exercises)
                        s.cells.push_back(gradeOne(launcher, o, result.seed, root, s, *ex));
                } catch (...) {
                    std::lock_guard<std::mutex> lock(printing);
                    failure = std::current_exception();
                    gStop = 1;
                    return;
                }
                auto sec =
                    std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() - start).count();
                std::lock_guard<std::mutex> lock(printing);
                std::cerr << "grade: " << format(_("{1} checked ({2} s)"), {s.name, std::to_string(sec)}) << std::endl;
            }
        };
        std::vector<std::thread> workers;
        for (int j = 0; j < std::min<int>(o.jobs, static_cast<int>(result.students.size())); ++j)
            workers.emplace_back(worker);
        for (std::thread& t : workers) t.join();
        fs::remove_all(root);
        root.clear();
        if (failure) std::rethrow_exception(failure);
        if (gStop) {
            std::cerr << "grade: " << _("interrupted: nothing written") << "\n";
            return 130;
        }

        std::cout << tableText(result);
        if (!o.csv.empty()) writeAtomic(o.csv, csvText(result));
        if (!o.html.empty()) writeAtomic(o.html, htmlText(result));
        for (const fs::path* out : {&o.csv, &o.html})
            if (!out->empty()) std::cout << format(_("wrote {1}"), {out->string()}) << "\n";
        return 0;
    } catch (const UsageError& e) {
        std::cerr << "grade: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::error_code ec;
        if (!root.empty()) fs::remove_all(root, ec);
        std::cerr << "grade: " << e.what() << "\n";
        return 1;
    }
}
