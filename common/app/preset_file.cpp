#include "app/preset_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "core/errors.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"

namespace fs = std::filesystem;
using ms::i18n::format;

namespace ms {

namespace {
std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

// A teacher's file holds tens of steps: these caps only stop a wrong or hostile file early.
constexpr std::uint64_t kMaxPresetsFileBytes = 16000000;
constexpr std::size_t kMaxPresetsInFile = 10000;
constexpr const char* kTitleKey = "title";
constexpr const char* kCaptionKey = "caption";

// What is wrong with the characters of a preset name ("" when nothing): the part of
// presetNameProblem that needs no list of the names already taken.
std::string nameShapeProblem(const std::string& name) {
    if (trim(name).empty()) return _("a preset needs a name");
    if (trim(name) != name) return _("a preset name may not start or end with a space");
    if (name.find_first_of("[]\n\r#=") != std::string::npos)
        return _("a preset name may not contain [ ] # = or a line break");
    return "";
}

bool taken(const std::string& name, const std::vector<Preset>& presets) {
    for (const auto& p : presets)
        if (p.name == name) return true;
    return false;
}
}  // namespace

std::string defaultPresetsPath(const std::string& demoId) {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    fs::path base;
    if (xdg && *xdg && fs::path(xdg).is_absolute()) base = xdg;  // the XDG spec: a relative value is ignored
    else if (const char* home = std::getenv("HOME"); home && *home) base = fs::path(home) / ".config";
    else return "";
    return (base / "mathsynth" / (demoId + ".presets")).string();
}

std::string presetNameProblem(const std::string& name, const std::vector<Preset>& presets) {
    if (std::string shape = nameShapeProblem(name); !shape.empty()) return shape;
    if (taken(name, presets)) return format(_("a preset named '{1}' already exists"), {excerpt(name)});
    return "";
}

std::string nextPresetName(const std::vector<Preset>& presets) {
    for (int i = 1;; ++i) {
        // The name stored is the one the user saw in the popup: "perso 1" in French.
        const std::string name = format(_("mine {1}"), {std::to_string(i)});
        if (!taken(name, presets)) return name;
    }
}

std::vector<Preset> readPresetsFile(const std::string& path, Params& params) {
    std::string text;
    try {
        text = readRegularFile(path, _("presets file"), kMaxPresetsFileBytes);
    } catch (const RuntimeError& e) {
        throw UsageError(e.what());  // a file the command line named
    }
    // A UTF-8 byte-order mark (Windows editors write one) is not part of the first line.
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    std::unordered_set<std::string> names;  // every preset name so far: a lookup, not a scan (linear time)
    for (const auto& p : params.presets()) names.insert(p.name);
    std::vector<Preset> found;
    std::unordered_set<std::string> keys;  // the current preset's parameters
    int lineNo = 0;
    auto fail = [&](const std::string& what) {
        params.resetAll();
        throw UsageError(format("{1}:{2}: {3}", {path, std::to_string(lineNo), what}));
    };
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        const std::string t = trim(text.substr(at, end - at));
        at = end + 1;
        ++lineNo;
        if (t.empty() || t[0] == '#') continue;
        if (t[0] == '[') {
            if (t.back() != ']') fail(format(_("'{1}' is not a preset header: allowed [NAME]"), {excerpt(t)}));
            const std::string name = trim(t.substr(1, t.size() - 2));
            std::string problem = nameShapeProblem(name);
            if (problem.empty() && names.count(name))
                problem = format(_("a preset named '{1}' already exists"), {excerpt(name)});
            if (!problem.empty()) fail(problem + _(" (allowed: a new name in [NAME])"));
            if (found.size() == kMaxPresetsInFile)
                fail(format(_("more than {1} presets: allowed at most {1} in one file"),
                            {std::to_string(kMaxPresetsInFile)}));
            found.push_back({name, name, {}, ""});
            names.insert(name);
            keys.clear();
            params.resetAll();
            continue;
        }
        const auto eq = t.find('=');
        if (eq == std::string::npos || eq == 0)
            fail(format(_("'{1}' is neither [NAME] nor NAME=VALUE: allowed a [NAME] header, NAME=VALUE lines (as --set "
                          "takes them) and # comments"),
                        {excerpt(t)}));
        if (found.empty())
            fail(format(_("'{1}' comes before any [NAME] header: allowed NAME=VALUE lines inside a preset"),
                        {excerpt(t)}));
        const std::string name = trim(t.substr(0, eq)), value = trim(t.substr(eq + 1));
        if (!keys.insert(name).second)
            fail(format(_("parameter '{1}' given twice in preset '{2}': allowed once per preset"),
                        {excerpt(name), excerpt(found.back().name)}));
        // A preset's words, not a parameter: shown translated (po/ extracts the demos' own files).
        if (name == kTitleKey || name == kCaptionKey) {
            if (value.empty())
                fail(format(_("'{1}' is empty in preset '{2}': allowed a line of text"),
                            {name, excerpt(found.back().name)}));
            (name == kTitleKey ? found.back().title : found.back().caption) = value;
            continue;
        }
        try {
            params.set(name, value);  // the --set grammar: names, numbers, vectors, choices
        } catch (const UsageError& e) {
            fail(e.what());
        }
        found.back().values.emplace_back(name, value);
    }
    params.resetAll();
    return found;
}

std::vector<Preset> readDemoPresets(const std::string& path, Params& params) {
    try {
        return readPresetsFile(path, params);
    } catch (const std::runtime_error& e) {
        // The demo's own presets are part of the program: without them it is not installed whole.
        throw RuntimeError(format(_("the demo's presets cannot be read: {1} (they are installed with the shaders; "
                                    "allowed MATHSYNTH_DEMO_DIR naming the folder that holds NN_topic/presets.ini)"),
                                  {e.what()}));
    }
}

std::vector<std::pair<std::string, std::string>> currentValues(const Params& params) {
    std::vector<std::pair<std::string, std::string>> values;
    for (const auto& p : params.all())
        if (!p->following() && p->valueString() != p->defaultString()) values.emplace_back(p->name(), p->valueString());
    return values;
}

std::vector<Preset> presetNamesIn(const std::string& text) {
    std::vector<Preset> names;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const std::string t = trim(line);
        if (t.size() >= 2 && t.front() == '[' && t.back() == ']')
            names.push_back({trim(t.substr(1, t.size() - 2)), "", {}, ""});
    }
    return names;
}

}  // namespace ms
