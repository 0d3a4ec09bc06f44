// ./run check [NAME...] [--watch] [--json PATH]: builds the student's exercises, runs their
// checks (each in a child process with a time limit), prints the progress table in chapter order
// and, for the first exercise that fails, the failing case, the mistake it matches and a hint.
//
// The student works in a copy of the stubs (my-exercises/ at the top of the tree, made on the
// first run, never overwritten; MATHSYNTH_EXERCISES or --work chooses another folder), so that
// the tracked stubs stay pristine for the self-checks of ./run tests.
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "app/number.hpp"
#include "exercise/exercise.hpp"
#include "core/language.hpp"
#include "core/config.hpp"

namespace fs = std::filesystem;
using namespace ms;
using namespace ms::exercise;
using i18n::format;

namespace {

struct Options {
    std::vector<std::string> names;
    bool watch = false;
    std::string json;
    std::optional<i18n::Language> lang;
    std::uint32_t seed = kDefaultSeed;
    fs::path work;
    fs::path libDir = MATHSYNTH_EXERCISE_LIB_DIR;
    bool reference = false;
    std::string mistake;  // ID:MISTAKE
    int timeLimit = 10;  // seconds; a GLSL exercise gets 3 times as long (a context, a compile per case)
    int hintLevel = 1;
    bool noCopy = false;
};

const char* kUsage = N_(
    "usage: ./run check [NAME...] [options]\n"
    "Builds your exercises (my-exercises/), runs their checks and prints where you are.\n"
    "  NAME                 only these exercises (default: all, in the course's order)\n"
    "  --watch              check again every time you save a file (Ctrl+C to stop)\n"
    "  --json PATH          also write the results as JSON to PATH (for a teacher's script)\n"
    "  --hint N             show the hints up to level N (1 the idea, 2 where the demo shows it, 3 nearly the answer)\n"
    "  --seed N             the seed of the random inputs (default 20240914)\n"
    "  --lang fr|en         the language (default: from the environment)\n"
    "  --work DIR           your exercises' folder (default: MATHSYNTH_EXERCISES, else my-exercises/)\n"
    "  --stubs DIR          check the files of DIR as they are (no copy): e.g. the pristine exercises/\n"
    "  --time-limit S       seconds each exercise's checks may run (default 10; GLSL three times that)\n"
    "  --reference          put the course's references in your functions' places (self-check)\n"
    "  --mistake NAME:ID    put a known mistake in the place of exercise NAME (self-check)\n"
    "  --list               list the exercises and their known mistakes\n"
    "  --demo-of NAME       print the demo that shows exercise NAME\n"
    "Exit status: 0 when every exercise you started passes, 1 otherwise, 2 for bad usage.");

int parseInt(const std::string& flag, const std::string& v, int lo, int hi) {
    auto n = num::parseInteger(v);
    if (!n || *n < lo || *n > hi)
        throw UsageError(format(_("{1} wants a whole number from {2} to {3}, not \"{4}\""), {flag, std::to_string(lo), std::to_string(hi), v}));
    return static_cast<int>(*n);
}

std::string allNames() {
    std::string names;
    for (const Exercise* ex : all()) names += std::string(names.empty() ? "" : ", ") + ex->id;
    return names;
}

Options parse(int argc, char** argv) {
    Options o;
    const char* env = std::getenv("MATHSYNTH_EXERCISES");
    o.work = env && *env ? fs::path(env) : fs::path(MATHSYNTH_SOURCE_DIR) / "my-exercises";
    bool list = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(format(_("{1} needs a value (see --help)"), {a}));
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::cout << _(kUsage) << "\n";
            std::exit(0);
        } else if (a == "--watch") o.watch = true;
        else if (a == "--json") o.json = value();
        else if (a == "--seed") o.seed = static_cast<std::uint32_t>(parseInt(a, value(), 1, 2147483647));
        else if (a == "--hint") o.hintLevel = parseInt(a, value(), 1, 3);
        else if (a == "--time-limit") o.timeLimit = parseInt(a, value(), 1, 600);
        else if (a == "--work") o.work = value();
        else if (a == "--stubs") o.work = value(), o.noCopy = true;
        else if (a == "--lib-dir") o.libDir = value();
        else if (a == "--reference") o.reference = true;
        else if (a == "--mistake") o.mistake = value();
        else if (a == "--list") list = true;
        else if (a == "--demo-of") {
            std::string name = value();
            const Exercise* ex = find(name);
            if (!ex) throw UsageError(format(_("no exercise named \"{1}\" (allowed: {2})"), {name, allNames()}));
            std::cout << ex->demo << "\n";
            std::exit(0);
        }
        else if (a == "--lang") {
            std::string v = value();
            o.lang = i18n::parse(v);
            if (!o.lang) throw UsageError(format(_("--lang wants fr or en, not \"{1}\""), {v}));
        } else if (!a.empty() && a[0] == '-') throw UsageError(format(_("unknown option {1} (see --help)"), {a}));
        else if (!find(a)) throw UsageError(format(_("no exercise named \"{1}\" (allowed: {2})"), {a, allNames()}));
        else o.names.push_back(a);
    }
    if (!o.mistake.empty()) {
        auto colon = o.mistake.find(':');
        const Exercise* ex = colon == std::string::npos ? nullptr : find(o.mistake.substr(0, colon));
        bool known = false;
        if (ex)
            for (const Mistake& m : ex->mistakes) known = known || o.mistake.substr(colon + 1) == m.id;
        if (!known) throw UsageError(format(_("--mistake wants NAME:ID from --list, not \"{1}\""), {o.mistake}));
    }
    if (list) {
        for (const Exercise* ex : all()) {
            std::cout << ex->chapter << "  " << ex->id << "  " << _(ex->title) << "\n";
            std::cout << "    " << format(_("teaches: {1}; shown by: ./run exercise {2} ({3} demo)"), {_(ex->teaches), ex->id, ex->demo}) << "\n";
            for (const Mistake& m : ex->mistakes) std::cout << "    " << ex->id << ":" << m.id << "  " << _(m.name) << "\n";
        }
        std::exit(0);
    }
    return o;
}

// The stubs copied into the student's folder, never over a file that is there.
void ensureWorkFolder(const Options& o) {
    if (o.noCopy) return;
    fs::path stubs = fs::path(MATHSYNTH_SOURCE_DIR) / "exercises";
    int copied = 0;
    for (const Exercise* ex : all()) {
        fs::path to = o.work / ex->file();
        if (fs::exists(to)) continue;
        fs::create_directories(to.parent_path());
        fs::copy_file(stubs / ex->file(), to);
        ++copied;
    }
    if (copied > 0)
        std::cout << format(_("Copied {1} exercise stubs into {2}: edit them there (the originals in exercises/ stay untouched)."),
                            {std::to_string(copied), o.work.string()})
                  << "\n\n";
}

// Compiles a C++ exercise into its own shared object when its source changed. Returns the
// compiler's first error ("file:line:col: error: ..."), or "" on success.
std::string build(const Options& o, const Exercise& ex, const fs::path& lib) {
    fs::path src = o.work / ex.file();
    fs::path header = fs::path(MATHSYNTH_SOURCE_DIR) / "exercises" / "exercise.hpp";
    std::error_code ec;
    if (fs::exists(lib) && fs::last_write_time(lib, ec) >= fs::last_write_time(src) &&
        fs::last_write_time(lib, ec) >= fs::last_write_time(header))
        return "";
    fs::create_directories(lib.parent_path());
    // Per process: `./run check --watch` and a demo's own re-check may build the same exercise at once.
    const std::string pid = std::to_string(::getpid());
    fs::path log = lib.string() + "." + pid + ".log";
    fs::path tmp = lib.string() + "." + pid + ".tmp";
    std::string cmd = std::string(MATHSYNTH_EXERCISE_CXX) + " -std=c++20 -fPIC -shared -O1 -g -w " + MATHSYNTH_EXERCISE_FLAGS +
                      " -I'" + MATHSYNTH_SOURCE_DIR + "/common' -I'" + MATHSYNTH_SOURCE_DIR + "/exercises' -o '" + tmp.string() + "' '" +
                      src.string() + "' '" + MATHSYNTH_EXERCISE_MATH_LIB + "' -Wl,--exclude-libs,ALL > '" + log.string() + "' 2>&1";
    int rc = std::system(cmd.c_str());
    if (rc == 0) {
        fs::rename(tmp, lib);  // atomic: a demo watching the file never sees half of it
        fs::remove(log, ec);
        return "";
    }
    fs::remove(tmp, ec);
    fs::remove(lib, ec);
    std::ifstream in(log);
    std::string line, first;
    while (std::getline(in, line))
        if (line.find("error") != std::string::npos) {
            first = line;
            break;
        }
    if (first.empty()) first = format(_("the compiler failed (see {1})"), {log.string()});
    else fs::remove(log, ec);
    return first;
}

std::string statusWord(const Outcome& r) {
    switch (r.status) {
        case Status::Done: return std::string("✓ ") + _("done");
        case Status::Failing: return std::string("✗ ") + _("failing");
        case Status::Todo: return std::string("· ") + _("to do");
        case Status::CompileError: return std::string("✗ ") + _("does not compile");
        case Status::Crashed: return std::string("✗ ") + _("crashed");
        case Status::TimedOut: return std::string("✗ ") + _("too long");
        case Status::Missing: return std::string("✗ ") + _("not found");
    }
    return "?";
}

std::string jsonEscape(const std::string& s) {
    std::string r;
    for (char c : s) {
        if (c == '"' || c == '\\') r += '\\', r += c;
        else if (c == '\n') r += "\\n";
        else if (static_cast<unsigned char>(c) < 0x20) r += ' ';
        else r += c;
    }
    return r;
}

const Mistake* mistakeOf(const Exercise& ex, const std::string& id) {
    for (const Mistake& m : ex.mistakes)
        if (id == m.id) return &m;
    return nullptr;
}

// Mesa names a GLSL error "0:23(1): error: ..."; the student's file and line read better.
std::string glslWhere(const Exercise& ex, const fs::path& file, const std::string& message) {
    if (ex.kind != Kind::Glsl || message.rfind("0:", 0) != 0) return message;
    std::size_t paren = message.find('('), close = message.find("):");
    if (paren == std::string::npos || close == std::string::npos || close < paren) return message;
    return file.string() + ":" + message.substr(2, paren - 2) + ":" + message.substr(paren + 1, close - paren - 1) + ":" +
           message.substr(close + 2);
}

int checkOnce(const Options& o) {
    ensureWorkFolder(o);
    std::vector<const Exercise*> chosen;
    for (const Exercise* ex : all())
        if (o.names.empty() || std::find(o.names.begin(), o.names.end(), ex->id) != o.names.end()) chosen.push_back(ex);

    std::vector<Outcome> results;
    fs::path outDir = o.libDir / "diff";
    for (const Exercise* ex : chosen) {
        Outcome r;
        fs::path lib = o.libDir / (std::string(ex->id) + ".so");
        std::string mistakeId = o.mistake.rfind(std::string(ex->id) + ":", 0) == 0 ? o.mistake.substr(o.mistake.find(':') + 1) : "";
        std::function<Impl()> load;
        if (o.reference) load = [ex] { return ex->reference; };
        else if (!mistakeId.empty()) load = [ex, mistakeId] { return mistakeOf(*ex, mistakeId)->impl; };
        else {
            if (ex->kind == Kind::Cpp) {
                std::string error = build(o, *ex, lib);
                if (!error.empty()) {
                    r.status = Status::CompileError;
                    r.message = error;
                    results.push_back(r);
                    continue;
                }
            }
            fs::path src = o.work / ex->file();
            load = [ex, lib, src] { return loadStudent(*ex, lib.string(), src.string()); };
        }
        results.push_back(runIsolated(*ex, load, o.seed, ex->kind == Kind::Glsl ? 3 * o.timeLimit : o.timeLimit, outDir.string()));
    }

    // The table, in chapter order.
    int done = 0, todo = 0, wrong = 0;
    const Exercise* firstWrong = nullptr;
    const Outcome* firstWrongResult = nullptr;
    std::cout << format(_("Exercises (seed {1}):"), {std::to_string(o.seed)}) << "\n";
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        const Outcome& r = results[i];
        std::string count = r.status == Status::CompileError || r.status == Status::Missing || r.status == Status::Crashed ||
                                    r.status == Status::TimedOut
                                ? ""
                                : " (" + std::to_string(r.passed) + "/" + std::to_string(r.total) + ")";
        if (r.status == Status::Todo) count = "";
        char line[512];
        std::snprintf(line, sizeof line, "  %-15s %-19s %s%s", chosen[i]->chapter, chosen[i]->id, statusWord(r).c_str(), count.c_str());
        std::cout << line << "\n";
        if (r.status == Status::Done) ++done;
        else if (r.status == Status::Todo) ++todo;
        else {
            ++wrong;
            if (!firstWrong) firstWrong = chosen[i], firstWrongResult = &results[i];
        }
    }
    std::cout << format(_("{1} done, {2} to fix, {3} to do."), {std::to_string(done), std::to_string(wrong), std::to_string(todo)}) << "\n";

    if (firstWrong) {
        const Exercise& ex = *firstWrong;
        const Outcome& r = *firstWrongResult;
        std::cout << "\n" << format(_("{1} ({2}): {3}"), {ex.id, (o.work / ex.file()).string(), _(ex.title)}) << "\n";
        switch (r.status) {
            case Status::CompileError:
                std::cout << "  " << format(_("does not compile: {1}"), {glslWhere(ex, o.work / ex.file(), r.message)}) << "\n"
                          << "  " << _("The other exercises are checked as usual.") << "\n";
                break;
            case Status::Crashed:
            case Status::TimedOut:
                std::cout << "  " << r.message << "\n";
                break;
            case Status::Missing:
                std::cout << "  " << r.message << "\n";
                break;
            default:
                std::cout << "  " << format(_("case:     {1}"), {r.caseLabel}) << "\n";
                std::cout << "  " << format(_("input:    {1}"), {r.input}) << "\n";
                if (!r.message.empty()) std::cout << "  " << r.message << "\n";
                else {
                    auto indent = [](const std::string& s) {
                        std::string t;
                        for (char c : s) t += c == '\n' ? std::string("\n            ") : std::string(1, c);
                        return t;
                    };
                    std::cout << "  " << format(_("expected: {1}"), {indent(r.expected)}) << "\n";
                    std::cout << "  " << format(_("yours:    {1}"), {indent(r.got)}) << "\n";
                    if (!r.where.empty()) std::cout << "  " << r.where << "\n";
                    if (!r.diffImage.empty()) std::cout << "  " << format(_("difference image: {1}"), {r.diffImage}) << "\n";
                }
                if (const Mistake* m = mistakeOf(ex, r.mistakeId)) {
                    std::cout << "  " << format(_("Known mistake: {1}."), {_(m->name)}) << "\n";
                    std::cout << "  " << format(_("Hint: {1}"), {_(m->hint)}) << "\n";
                }
                break;
        }
        for (int level = 1; level <= o.hintLevel; ++level)
            std::cout << "  " << format(_("Hint {1}/3: {2}"), {std::to_string(level), _(ex.hints[level - 1])}) << "\n";
        if (o.hintLevel < 3)
            std::cout << "  " << format(_("More help: ./run check {1} --hint {2}.  See it live: ./run exercise {1}"),
                                        {ex.id, std::to_string(o.hintLevel + 1)})
                      << "\n";
    }

    if (!o.json.empty()) {
        std::ostringstream js;  // written whole, atomically, at the end (a full disk: an error with its cause)
        js << "{\n  \"seed\": " << o.seed << ",\n  \"exercises\": [\n";
        for (std::size_t i = 0; i < chosen.size(); ++i) {
            const Outcome& r = results[i];
            js << "    {\"name\": \"" << chosen[i]->id << "\", \"chapter\": \"" << chosen[i]->chapter << "\", \"status\": \""
               << statusId(r.status) << "\", \"passed\": " << r.passed << ", \"total\": " << r.total << ", \"case\": \""
               << jsonEscape(r.caseLabel) << "\", \"mistake\": \"" << jsonEscape(r.mistakeId) << "\", \"message\": \""
               << jsonEscape(r.message) << "\", \"input\": \"" << jsonEscape(r.input) << "\", \"expected\": \"" << jsonEscape(r.expected)
               << "\", \"got\": \"" << jsonEscape(r.got) << "\", \"where\": \"" << jsonEscape(r.where) << "\"}" << (i + 1 < chosen.size() ? "," : "") << "\n";
        }
        js << "  ]\n}\n";
        writeFileAtomic(o.json, js.str());
    }
    return wrong == 0 ? 0 : 1;
}

// Blocks until a file of the student's folder is saved: inotify, else a poll of the mtimes.
void waitForChange(const Options& o) {
    int fd = inotify_init1(IN_CLOEXEC);
    bool watching = fd >= 0;
    if (watching) {
        bool any = false;
        for (const auto& entry : fs::recursive_directory_iterator(o.work))
            if (entry.is_directory())
                any = inotify_add_watch(fd, entry.path().c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE) >= 0 || any;
        watching = any;
    }
    if (watching) {
        char buf[4096];
        while (::read(fd, buf, sizeof buf) <= 0) {}
        ::close(fd);
        std::this_thread::sleep_for(std::chrono::milliseconds(150));  // editors write in several steps
        return;
    }
    if (fd >= 0) ::close(fd);
    auto stamp = [&] {
        fs::file_time_type latest{};
        for (const auto& entry : fs::recursive_directory_iterator(o.work))
            if (entry.is_regular_file()) latest = std::max(latest, entry.last_write_time());
        return latest;
    };
    auto before = stamp();
    while (stamp() == before) std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const char* localeEnv = std::getenv("MATHSYNTH_LOCALE_DIR");
        i18n::init(i18n::fromEnvironment(), localeEnv && *localeEnv ? localeEnv : MATHSYNTH_LOCALE_DIR);
        // --lang first, so that the other flags' errors and --list come in that language.
        for (int i = 1; i + 1 < argc; ++i)
            if (std::string(argv[i]) == "--lang")
                if (auto lang = i18n::parse(argv[i + 1])) i18n::select(*lang);
        Options o = parse(argc, argv);
        if (o.lang) i18n::select(*o.lang);
        if (!o.watch) return checkOnce(o);
        for (;;) {
            std::cout << "\033[2J\033[H";  // a fresh screen for each run, as watch(1) does
            try {
                checkOnce(o);
            } catch (const RuntimeError& e) {  // e.g. an output file not writable: say it, keep watching
                std::cout << "check: " << e.what() << "\n";
            } catch (const std::filesystem::filesystem_error& e) {
                std::cout << "check: " << e.what() << "\n";
            }
            std::cout << "\n" << _("Watching your exercises: save a file to check again (Ctrl+C to stop).") << std::endl;
            waitForChange(o);
        }
    } catch (const UsageError& e) {
        std::cerr << "check: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "check: " << e.what() << "\n";
        return 1;
    }
}
