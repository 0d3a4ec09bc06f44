// ./run check [NAME...] [--watch] [--json PATH]: builds the student's exercises, runs their
// checks (each in a child process with a time limit), prints the progress table in chapter order
// and, for the first exercise that fails, the failing case, the mistake it matches and a hint.
//
// The student works in a copy of the stubs (my-exercises/ at the top of the tree, made on the
// first run, never overwritten; MATHSYNTH_EXERCISES or --work chooses another folder), so that
// the tracked stubs stay pristine for the self-checks of ./run tests.
#include <libintl.h>
#include <poll.h>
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
#include "core/number.hpp"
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
    fs::path cache;  // the work folder's build cache (--cache; default: defaultCacheDir(work))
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
    "  --cache DIR          where your compiled exercises go (default: build/exercises/work-HASH, one per work "
    "folder)\n"
    "  --time-limit S       seconds each exercise's checks may run (default 10; GLSL three times that)\n"
    "  --reference          put the course's references in your functions' places (self-check)\n"
    "  --mistake NAME:ID    put a known mistake in the place of exercise NAME (self-check)\n"
    "  --list               list the exercises and their known mistakes\n"
    "  --demo-of NAME       print the demo that shows exercise NAME\n"
    "Exit status: 0 when every exercise you started passes, 1 otherwise, 2 for bad usage.");

// Installed, the program has its installed name and the student's folder is ~/mathsynth-exercises
// (cmake/Install.cmake, core/config.hpp): the text says so, from the one translated usage.
std::string usage() { return config::withInstalledNames(_(kUsage)); }


int parseInt(const std::string& flag, const std::string& v, int lo, int hi) {
    return static_cast<int>(num::integerFlag(flag, v, lo, hi));
}

std::string allNames() {
    std::string names;
    for (const Exercise* ex : all()) names += std::string(names.empty() ? "" : ", ") + ex->id;
    return names;
}

Options parse(int argc, char** argv) {
    Options o;
    const char* env = std::getenv("MATHSYNTH_EXERCISES");
    o.work = env && *env ? fs::path(env) : fs::path(config::defaultWorkFolder());
    bool list = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(format(_("{1} needs a value (see --help)"), {a}));
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::cout << usage() << "\n";
            std::exit(0);
        } else if (a == "--watch") o.watch = true;
        else if (a == "--json") o.json = value();
        else if (a == "--seed") o.seed = static_cast<std::uint32_t>(parseInt(a, value(), 1, 2147483647));
        else if (a == "--hint") o.hintLevel = parseInt(a, value(), 1, 3);
        else if (a == "--time-limit") o.timeLimit = parseInt(a, value(), 1, 600);
        else if (a == "--work") o.work = value();
        else if (a == "--stubs") o.work = value(), o.noCopy = true;
        else if (a == "--cache" || a == "--lib-dir") o.cache = value();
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
    if (o.cache.empty()) o.cache = defaultCacheDir(o.work.string());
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
            std::cout << "    "
                      << format(_("teaches: {1}; shown by: ./run exercise {2} ({3} demo)"),
                                {_(ex->teaches), ex->id, ex->demo})
                      << "\n";
            for (const Mistake& m : ex->mistakes)
                std::cout << "    " << ex->id << ":" << m.id << "  " << _(m.name) << "\n";
        }
        std::exit(0);
    }
    return o;
}

// The stubs copied into the student's folder, never over a file that is there.
void ensureWorkFolder(const Options& o) {
    if (o.noCopy) return;
    const fs::path stubs = config::stubsDir();
    int copied = 0;
    for (const Exercise* ex : all()) {
        fs::path to = o.work / ex->file();
        if (fs::exists(to)) continue;
        fs::create_directories(to.parent_path());
        fs::copy_file(stubs / ex->file(), to);
        ++copied;
    }
    if (copied > 0)
        std::cout << format(_("Copied {1} exercise stubs into {2}: edit them there (the originals in exercises/ stay "
                              "untouched)."),
                            {std::to_string(copied), o.work.string()})
                  << "\n\n";
}

// The bytes of a file ("" when it cannot be read: the key then changes when it appears).
std::string contentOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// What every build of this run shares in its key: the compiler (its path and its --version),
// the project headers an exercise includes, and the math library it links.
const std::string& sharedKeyPart() {
    static const std::string part = [] {
        std::string k = std::string("compiler\n") + MATHSYNTH_EXERCISE_CXX + "\n";
        fs::path log = fs::temp_directory_path() / ("mathsynth-cxx-version-" + std::to_string(::getpid()));
        runProgram({MATHSYNTH_EXERCISE_CXX, "--version"}, log.string(), 30);
        k += contentOf(log);
        std::error_code ec;
        fs::remove(log, ec);
        // exercise.hpp, exercise/todo.hpp and math/*.hpp, in whichever -I folder holds them.
        std::vector<fs::path> headers;
        for (const std::string& dir : config::exerciseIncludeDirs()) {
            for (const char* h : {"exercise.hpp", "exercise/todo.hpp"})
                if (fs::is_regular_file(fs::path(dir) / h, ec)) headers.push_back(fs::path(dir) / h);
            std::vector<fs::path> math;
            for (const auto& e : fs::directory_iterator(fs::path(dir) / "math", ec))
                if (e.path().extension() == ".hpp") math.push_back(e.path());
            std::sort(math.begin(), math.end());
            headers.insert(headers.end(), math.begin(), math.end());
        }
        for (const fs::path& h : headers) k += "header " + h.string() + "\n" + hashHex(contentOf(h)) + "\n";
        k += "library\n" + hashHex(contentOf(config::exerciseMathLib())) + "\n";
        return k;
    }();
    return part;
}

std::vector<std::string> splitFlags(const std::string& flags) {
    std::vector<std::string> v;
    std::istringstream in(flags);
    std::string f;
    while (in >> f) v.push_back(f);
    return v;
}

// Compiles a C++ exercise into its own shared object in the work folder's cache, named by its
// key: a hash of the source's content, the headers beside it, the shared part (compiler, its
// version, the project headers, the math library) and the flags. A file whose key is there is not
// rebuilt; anything else (another folder's build, an older one) never stands in for it.
// Returns the compiler's first error ("file:line:col: error: ..."), or "" with *lib set.
std::string build(const Options& o, const Exercise& ex, fs::path* lib) {
    const fs::path src = o.work / ex.file();
    std::vector<std::string> flags = {"-std=c++20", "-fPIC", "-shared", "-O1", "-g", "-w"};
    for (const std::string& f : splitFlags(MATHSYNTH_EXERCISE_FLAGS)) flags.push_back(f);
    for (const std::string& dir : config::exerciseIncludeDirs()) flags.push_back("-I" + dir);
    std::string key = sharedKeyPart() + "flags";
    for (const std::string& f : flags) key += " " + f;
    key += "\nsource " + src.string() + "\n" + hashHex(contentOf(src)) + "\n";
    std::error_code ec;
    std::vector<fs::path> beside;
    for (const auto& e : fs::directory_iterator(src.parent_path(), ec))
        if (e.path().extension() == ".hpp" || e.path().extension() == ".h") beside.push_back(e.path());
    std::sort(beside.begin(), beside.end());
    for (const fs::path& h : beside) key += "beside " + h.filename().string() + "\n" + hashHex(contentOf(h)) + "\n";
    *lib = o.cache / (std::string(ex.id) + "-" + hashHex(key) + ".so");
    if (fs::is_regular_file(*lib, ec)) return "";

    fs::create_directories(o.cache);
    // Per process: `./run check --watch` and a demo's own re-check may build the same exercise at once.
    const std::string pid = std::to_string(::getpid());
    fs::path log = o.cache / (std::string(ex.id) + "." + pid + ".log");
    fs::path tmp = lib->string() + "." + pid + ".tmp";
    std::vector<std::string> argv = {MATHSYNTH_EXERCISE_CXX};
    argv.insert(argv.end(), flags.begin(), flags.end());
    for (const char* a : {"-o"}) argv.push_back(a);
    argv.push_back(tmp.string());
    argv.push_back(src.string());
    argv.push_back(config::exerciseMathLib());
    argv.push_back("-Wl,--exclude-libs,ALL");
    std::string why;
    int rc = runProgram(argv, log.string(), 300, &why);
    if (rc == 0) {
        fs::rename(tmp, *lib);  // atomic: a demo loading the file never sees half of it
        fs::remove(log, ec);
        // The same exercise's older builds go (a demo holds its own copy of the one it loaded).
        const std::string prefix = std::string(ex.id) + "-";
        for (const auto& e : fs::directory_iterator(o.cache, ec)) {
            const std::string name = e.path().filename().string();
            if (e.path() != *lib && name.rfind(prefix, 0) == 0 && e.path().extension() == ".so" &&
                name.size() == prefix.size() + 16 + 3)
                fs::remove(e.path(), ec);
        }
        return "";
    }
    fs::remove(tmp, ec);
    std::ifstream in(log);
    std::string line, first;
    while (std::getline(in, line))
        if (line.find("error") != std::string::npos) {
            first = line;
            break;
        }
    if (first.empty()) first = why.empty() ? format(_("the compiler failed (see {1})"), {log.string()}) : why;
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
    return file.string() + ":" + message.substr(2, paren - 2) + ":" + message.substr(paren + 1, close - paren - 1) +
           ":" + message.substr(close + 2);
}

// The number of characters a UTF-8 text shows (for the columns).
std::size_t shown(const std::string& s) {
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
}

// "  label:   value" with every label of a block padded to the widest (in both languages), and
// the value's following lines under its first.
struct Block {
    std::vector<std::pair<std::string, std::string>> rows;
    void add(const std::string& label, const std::string& value) {
        rows.push_back({format(_("{1}:"), {label}), value});
    }
    void print(std::ostream& out) const {
        std::size_t w = 0;
        for (const auto& r : rows) w = std::max(w, shown(r.first));
        for (const auto& r : rows) {
            const std::string pad(w + 1 - shown(r.first), ' '), indent(w + 3, ' ');
            std::string v;
            for (char c : r.second) v += c == '\n' ? "\n" + indent : std::string(1, c);
            out << "  " << r.first << pad << v << "\n";
        }
    }
};

std::string writeJson(const std::vector<const Exercise*>& chosen, const std::vector<Outcome>& results,
                      const std::vector<fs::path>& libs, std::uint32_t seed) {
    std::ostringstream js;
    js << "{\n  \"seed\": " << seed << ",\n  \"exercises\": [\n";
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        const Outcome& r = results[i];
        js << "    {\"name\": \"" << chosen[i]->id << "\", \"chapter\": \"" << chosen[i]->chapter
           << "\", \"status\": \"" << statusId(r.status) << "\", \"passed\": " << r.passed << ", \"total\": " << r.total
           << ", \"failed\": " << r.failed << ", \"case\": \"" << jsonEscape(r.caseLabel) << "\", \"mistake\": \""
           << jsonEscape(r.mistakeId) << "\", \"message\": \"" << jsonEscape(r.message) << "\", \"input\": \""
           << jsonEscape(r.input) << "\", \"expected\": \"" << jsonEscape(r.expected) << "\", \"got\": \""
           << jsonEscape(r.got) << "\", \"where\": \"" << jsonEscape(r.where) << "\", \"nonfinite\": \""
           << jsonEscape(r.nonFinite) << "\", \"limit\": \"" << jsonEscape(r.limit) << "\", \"output\": \""
           << jsonEscape(r.output) << "\", \"lib\": \"" << jsonEscape(libs[i].string()) << "\", \"cases\": [";
        for (std::size_t c = 0; c < r.cases.size(); ++c)
            js << (c ? ", " : "") << "{\"case\": \"" << jsonEscape(r.cases[c].label)
               << "\", \"passed\": " << (r.cases[c].passed ? "true" : "false") << "}";
        js << "]}" << (i + 1 < chosen.size() ? "," : "") << "\n";
    }
    js << "  ]\n}\n";
    return js.str();
}

int checkOnce(const Options& o) {
    ensureWorkFolder(o);
    std::vector<const Exercise*> chosen;
    for (const Exercise* ex : all())
        if (o.names.empty() || std::find(o.names.begin(), o.names.end(), ex->id) != o.names.end()) chosen.push_back(ex);

    std::vector<Outcome> results;
    std::vector<fs::path> libs;
    fs::path outDir = o.cache / "diff";
    for (const Exercise* ex : chosen) {
        Outcome r;
        fs::path lib;
        std::string mistakeId =
            o.mistake.rfind(std::string(ex->id) + ":", 0) == 0 ? o.mistake.substr(o.mistake.find(':') + 1) : "";
        std::function<Impl()> load;
        if (o.reference) load = [ex] { return ex->reference; };
        else if (!mistakeId.empty()) load = [ex, mistakeId] { return mistakeOf(*ex, mistakeId)->impl; };
        else {
            if (ex->kind == Kind::Cpp) {
                std::string error = build(o, *ex, &lib);
                if (!error.empty()) {
                    r.status = Status::CompileError;
                    r.message = error;
                    results.push_back(r);
                    libs.push_back({});
                    continue;
                }
            }
            fs::path src = o.work / ex->file();
            load = [ex, lib, src] { return loadStudent(*ex, lib.string(), src.string()); };
        }
        Limits limits;
        limits.wallSec = ex->kind == Kind::Glsl ? 3 * o.timeLimit : o.timeLimit;
        results.push_back(runIsolated(*ex, load, o.seed, limits, outDir.string()));
        libs.push_back(lib);
    }

    // The table, in chapter order.
    int done = 0, todo = 0, wrong = 0;
    const Exercise* firstWrong = nullptr;
    const Outcome* firstWrongResult = nullptr;
    std::cout << format(_("Exercises (seed {1}):"), {std::to_string(o.seed)}) << "\n";
    std::size_t wordWidth = 0;
    for (const Outcome& r : results) wordWidth = std::max(wordWidth, shown(statusWord(r)));
    for (std::size_t i = 0; i < chosen.size(); ++i) {
        const Outcome& r = results[i];
        const bool counted = r.status == Status::Done || r.status == Status::Failing;
        std::string count = counted ? " (" + std::to_string(r.passed) + "/" + std::to_string(r.total) + ")" : "";
        char line[512];
        std::snprintf(line, sizeof line, "  %-15s %-19s ", chosen[i]->chapter, chosen[i]->id);
        const std::string word = statusWord(r);
        std::cout << line << word << (count.empty() ? "" : std::string(wordWidth - shown(word), ' ') + count) << "\n";
        if (r.status == Status::Done) ++done;
        else if (r.status == Status::Todo) ++todo;
        else {
            ++wrong;
            if (!firstWrong) firstWrong = chosen[i], firstWrongResult = &results[i];
        }
    }
    // French: 0 and 1 are singular ("1 réussi"), 2 and more plural ("2 réussis").
    std::cout << format(ngettext("{1} done, {2} to fix, {3} to do.", "{1} done, {2} to fix, {3} to do.",
                                 static_cast<unsigned long>(done)),
                        {std::to_string(done), std::to_string(wrong), std::to_string(todo)})
              << "\n";

    if (firstWrong) {
        const Exercise& ex = *firstWrong;
        const Outcome& r = *firstWrongResult;
        std::cout << "\n" << format(_("{1} ({2}): {3}"), {ex.id, (o.work / ex.file()).string(), _(ex.title)}) << "\n";
        bool hinted = false;
        switch (r.status) {
            case Status::CompileError:
                std::cout << "  " << format(_("does not compile: {1}"), {glslWhere(ex, o.work / ex.file(), r.message)})
                          << "\n"
                          << "  " << _("The other exercises are checked as usual.") << "\n";
                break;
            case Status::Crashed:
            case Status::TimedOut:
            case Status::Missing:
                std::cout << "  " << r.message << "\n";
                break;
            default: {
                Block b;
                b.add(_("case"), r.caseLabel);
                b.add(_("input"), r.input);
                if (!r.expected.empty() || !r.got.empty()) {
                    b.add(_("expected"), r.expected);
                    b.add(_("yours"), r.got);
                }
                b.print(std::cout);
                if (!r.message.empty()) std::cout << "  " << r.message << "\n";
                if (!r.where.empty()) std::cout << "  " << r.where << "\n";
                if (!r.diffImage.empty())
                    std::cout << "  " << format(_("difference image: {1}"), {r.diffImage}) << "\n";
                std::cout << "  "
                          << format(ngettext("{1} case of {2} fails.", "{1} cases of {2} fail.",
                                             static_cast<unsigned long>(r.failed)),
                                    {std::to_string(r.failed), std::to_string(r.total)})
                          << "\n";
                // The first hint is the one for this answer: its known mistake, else the failing case's.
                if (const Mistake* m = mistakeOf(ex, r.mistakeId)) {
                    std::cout << "  " << format(_("Known mistake: {1}."), {_(m->name)}) << "\n";
                    std::cout << "  " << format(_("Hint: {1}"), {_(m->hint)}) << "\n";
                    hinted = true;
                } else if (!r.nonFinite.empty()) {
                    std::cout
                        << "  "
                        << format(_("Hint: {1}"),
                                  {_("a NaN or an infinity comes from a division by zero, or from sqrt, acos or asin "
                                     "of a value out of their range: look at this case's inputs (an edge case?)")})
                        << "\n";
                    hinted = true;
                } else if (!r.caseHint.empty()) {
                    std::cout << "  " << format(_("Hint: {1}"), {r.caseHint}) << "\n";
                    hinted = true;
                }
                break;
            }
        }
        if (!r.output.empty()) {
            std::cout << "  " << _("your code printed:") << "\n";
            std::istringstream lines(r.output);
            std::string l;
            while (std::getline(lines, l)) std::cout << "    | " << l << "\n";
        }
        for (int level = 1; level <= o.hintLevel; ++level)
            if (!(hinted && level == 1 && o.hintLevel == 1))
                std::cout << "  " << format(_("Hint {1}/3: {2}"), {std::to_string(level), _(ex.hints[level - 1])})
                          << "\n";
        if (o.hintLevel < 3)
            std::cout << "  " << format(_("More help: ./run check {1} --hint {2}.  See it live: ./run exercise {1}"),
                                        {ex.id, std::to_string(o.hintLevel + 1)})
                      << "\n";
    }

    if (!o.json.empty())
        writeFileAtomic(o.json, writeJson(chosen, results, libs, o.seed));  // a demo reading it never sees half a file
    return wrong == 0 ? 0 : 1;
}

// The student's folder watched with inotify, armed BEFORE a check: a save during the check is an
// event waiting when it ends, so it is checked again at once. Polls the mtimes where there is no inotify.
class Watcher {
public:
    explicit Watcher(const fs::path& work) : work_(work) {
        fd_ = inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
        bool any = false;
        std::error_code ec;
        if (fd_ >= 0) {
            any = inotify_add_watch(fd_, work.c_str(), kMask) >= 0;
            for (auto it = fs::recursive_directory_iterator(work, ec); !ec && it != fs::recursive_directory_iterator();
                 it.increment(ec))
                if (it->is_directory()) any = inotify_add_watch(fd_, it->path().c_str(), kMask) >= 0 || any;
        }
        if (!any && fd_ >= 0) ::close(fd_), fd_ = -1;
        if (fd_ < 0) stamp_ = stamp();
    }
    ~Watcher() {
        if (fd_ >= 0) ::close(fd_);
    }
    Watcher(const Watcher&) = delete;
    Watcher& operator=(const Watcher&) = delete;

    // Returns when a source file was saved since the watcher was made (at once if it already was).
    void wait() {
        if (fd_ < 0) {
            while (stamp() == stamp_) std::this_thread::sleep_for(std::chrono::milliseconds(500));
            return;
        }
        while (!drain()) {
            struct pollfd p{fd_, POLLIN, 0};
            ::poll(&p, 1, -1);
        }
        // Editors write in several steps: let them finish, then forget those events.
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        drain();
    }

private:
    static constexpr std::uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE;
    // Reads the pending events; true when one names a source file (or a new folder).
    bool drain() {
        bool relevant = false;
        alignas(struct inotify_event) char buf[8192];
        for (;;) {
            ssize_t n = ::read(fd_, buf, sizeof buf);
            if (n <= 0) break;
            for (ssize_t at = 0; at < n;) {
                auto* e = reinterpret_cast<struct inotify_event*>(buf + at);
                std::string name = e->len ? e->name : "";
                std::string ext = fs::path(name).extension().string();
                if ((e->mask & IN_ISDIR) || ext == ".cpp" || ext == ".glsl" || ext == ".hpp" || ext == ".h")
                    relevant = true;
                at += static_cast<ssize_t>(sizeof(struct inotify_event) + e->len);
            }
        }
        return relevant;
    }
    fs::file_time_type stamp() const {
        fs::file_time_type latest{};
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(work_, ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec))
            if (it->is_regular_file()) latest = std::max(latest, it->last_write_time());
        return latest;
    }
    fs::path work_;
    int fd_ = -1;
    fs::file_time_type stamp_{};
};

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
            ensureWorkFolder(o);
            Watcher watcher(o.work);  // armed before the check: a save during it is not missed
            try {
                checkOnce(o);
            } catch (const RuntimeError& e) {  // e.g. an output file not writable: say it, keep watching
                std::cout << "check: " << e.what() << "\n";
            } catch (const std::filesystem::filesystem_error& e) {
                std::cout << "check: " << e.what() << "\n";
            }
            std::cout << "\n"
                      << _("Watching your exercises: save a file to check again (Ctrl+C to stop).") << std::endl;
            watcher.wait();
        }
    } catch (const UsageError& e) {
        std::cerr << "check: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "check: " << e.what() << "\n";
        return 1;
    }
}
