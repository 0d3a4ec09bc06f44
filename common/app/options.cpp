#include "app/options.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/errors.hpp"
#include "core/number.hpp"
#include "app/params.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"
#include "core/theme.hpp"

namespace ms {

using i18n::format;

namespace {

[[noreturn]] void badValue(const std::string& flag, const std::string& v, const char* allowed) {
    throw UsageError(format(_("bad value '{1}' for {2}: allowed {3}"), {excerpt(v), flag, allowed}));
}

// Every number goes through the one grammar (core/number.hpp); the message quotes the whole value.
double number(const std::string& flag, const std::string& v, double lo, double hi, const char* allowed) {
    double d = 0.0;
    num::throwIfRefused(num::readReal(v, lo, hi, d), v, flag, allowed);
    return d;
}

int integer(const std::string& flag, const std::string& v, int lo, int hi, const char* allowed) {
    long long n = 0;
    num::throwIfRefused(num::readInteger(v, lo, hi, n), v, flag, allowed);
    return int(n);  // lo <= n <= hi: fits
}

// "WxH" or "X,Y": two integers; any refusal quotes the whole value, not the half that failed.
glm::ivec2 pair(const std::string& flag, const std::string& v, char sep, int lo, int hi, const char* allowed) {
    const auto at = v.find(sep);
    if (at == std::string::npos)
        throw UsageError(num::badValueMessage(
            v, flag, format(_("expected two integers separated by '{1}'"), {std::string(1, sep)}), allowed));
    long long a = 0, b = 0;
    num::Refusal r = num::readInteger(v.substr(0, at), lo, hi, a);
    if (r == num::Refusal::None) r = num::readInteger(v.substr(at + 1), lo, hi, b);
    num::throwIfRefused(r, v, flag, allowed);
    return {int(a), int(b)};
}

// Every flag once: its name, the name of its value (nullptr: a switch), its line in --help,
// and what it does to Options. The parser, the "did you mean" list and the usage text all
// read this table, so a flag cannot be parsed without being documented, or the reverse.
struct Flag {
    const char* name;
    const char* value;  // N_("NAME"): shown after the flag in --help, translated
    const char* help;   // N_(...): a second line after '\n'
    void (*apply)(Options& o, const std::string& flag, const std::string& value);
};

const Flag kFlagTable[] = {
    {"--help", nullptr, N_("this text"), [](Options& o, const std::string&, const std::string&) { o.help = true; }},
    {"--list-params", nullptr, N_("every parameter: name, type, default, range, unit"),
     [](Options& o, const std::string&, const std::string&) { o.listParams = true; }},
    {"--list-presets", nullptr, N_("the lecture's presets, in order"),
     [](Options& o, const std::string&, const std::string&) { o.listPresets = true; }},
    {"--preset", N_("NAME"), N_("start from a preset"),
     [](Options& o, const std::string&, const std::string& v) { o.preset = v; }},
    {"--set", N_("NAME=VALUE"), N_("set a parameter (repeatable; vectors and colours as 1,0.5,0)"),
     [](Options& o, const std::string&, const std::string& v) { o.sets.push_back(v); }},
    {"--lang", "fr|en", N_("language (default: from LANGUAGE, LC_ALL, LC_MESSAGES, LANG)"),
     [](Options& o, const std::string&, const std::string& v) {
         o.lang = v;
         if (!i18n::parse(o.lang))
             throw UsageError(format(_("unknown language '{1}' for --lang: allowed fr|en"), {excerpt(o.lang)}));
     }},
    {"--theme", "dark|light|contrast", N_("colours: dark (default), light for a bright room, contrast (high contrast)"),
     [](Options& o, const std::string&, const std::string& v) {
         o.theme = v;
         if (!theme::parse(v))
             throw UsageError(format(_("unknown theme '{1}' for --theme: allowed {2}"), {excerpt(v), theme::kAllowed}));
     }},
    {"--offscreen", nullptr, N_("render without a window (egl, falling back to osmesa) and write a PNG"),
     [](Options& o, const std::string&, const std::string&) { o.offscreen = true; }},
    {"--backend", "B", N_("window|egl|osmesa (default: window)"),
     [](Options& o, const std::string&, const std::string& v) {
         o.backend = v;
         if (v != "window" && v != "egl" && v != "osmesa")
             throw UsageError(format(_("unknown backend '{1}': allowed window|egl|osmesa"), {v}));
     }},
    {"--size", N_("WxH"), N_("framebuffer size (default 1280x720)"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.size = pair(f, v, 'x', 16, 8192, _("WxH with 16 <= W, H <= 8192, e.g. 1280x720"));
         o.sizeGiven = true;
     }},
    {"--frames", "N", N_("frames to draw (offscreen default 1; window: until closed)"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.frames = integer(f, v, 1, 1000000, _("an integer from 1 to 1000000"));
     }},
    {"--quit-after", N_("SECONDS"), N_("window: close after that long and print how many frames it drew"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.quitAfter = number(f, v, 0.1, 86400.0, _("seconds from 0.1 to 86400"));
     }},
    {"--time", N_("SECONDS"), N_("start the animation clock there; fixed 1/60 s steps, deterministic"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.time = number(f, v, 0.0, 86400.0, _("seconds from 0 to 86400"));
     }},
    {"--screenshot", N_("PATH.png"),
     N_("write the last frame there (a plain offscreen run, with no --report,\n"
        "--probe, --record or --bench, writes ./ID.png)"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.screenshot = v;
         if (v.size() < 5 || v.substr(v.size() - 4) != ".png") badValue(f, v, _("a path ending in .png"));
     }},
    {"--record", N_("PATH"),
     N_("write every frame as a clip: PATH.mp4 or PATH.gif (through ffmpeg,\n"
        "when installed) or PNG frames into a new or empty folder (PATH/ with\n"
        "the slash, or an existing folder); fixed 1/60 s steps; offscreen\n"
        "default 180 frames (3 s), window until F9 or closed"),
     [](Options& o, const std::string&, const std::string& v) {
         o.record = v;
         if (v.empty())
             throw UsageError(_("empty value for --record: allowed a .mp4 or .gif file, or a folder ending in /"));
     }},
    {"--from", N_("SHOT.png"),
     N_("start in the state a screenshot of this demo records (parameters,\n"
        "preset, language, time, size)"),
     [](Options& o, const std::string&, const std::string& v) {
         o.from = v;
         if (v.empty()) throw UsageError(_("empty value for --from: allowed a PNG screenshot written by the demo"));
     }},
    {"--presets", N_("FILE"),
     N_("the teacher's presets file, loaded after the built-in presets\n"
        "(default: $XDG_CONFIG_HOME/mathsynth/ID.presets, else ~/.config/...)"),
     [](Options& o, const std::string&, const std::string& v) {
         o.presetsFile = v;
         if (v.empty())
             throw UsageError(
                 _("empty value for --presets: allowed a presets file (leave the flag out for the default)"));
     }},
    {"--exercise", N_("NAME"), N_("your exercise NAME (my-exercises/) in the reference's place (./run exercise NAME)"),
     [](Options& o, const std::string&, const std::string& v) {
         o.exercise = v;
         if (v.empty())
             throw UsageError(_("empty value for --exercise: allowed an exercise's name (./run check --list)"));
     }},
    {"--exercise-impl", N_("WHICH"),
     N_("with --exercise: draw with \"reference\" or a known mistake \"mistake:ID\"\n"
        "(./run check --list names them) instead of your code, to see what it changes"),
     [](Options& o, const std::string&, const std::string& v) {
         o.exerciseImpl = v;
         if (v.empty()) throw UsageError(_("empty value for --exercise-impl: allowed reference or mistake:ID"));
     }},
    {"--no-transitions", nullptr, N_("preset steps jump at once (window; offscreen and --time always do)"),
     [](Options& o, const std::string&, const std::string&) { o.noTransitions = true; }},
    {"--report", N_("PATH.json"), N_("after the last frame, write every value the panel shows there as JSON"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.report = v;
         if (v.size() < 6 || v.substr(v.size() - 5) != ".json") badValue(f, v, _("a path ending in .json"));
     }},
    {"--fullscreen", nullptr, N_("window: start full screen (F11 toggles it)"),
     [](Options& o, const std::string&, const std::string&) { o.fullscreen = true; }},
    {"--monitor", "N", N_("window: the monitor to use, 1 the primary (the projector is often 2)"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.monitor = integer(f, v, 1, 64, _("a monitor number from 1 (the primary) up"));
     }},
    {"--window-pos", "X,Y", N_("window: where to open it (a chapter switch passes it on)"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.windowPos = pair(f, v, ',', -65536, 65536, _("X,Y screen coordinates, e.g. 100,50"));
     }},
    {"--lecture", nullptr, N_("show the current step's title and caption large over the scene (L)"),
     [](Options& o, const std::string&, const std::string&) { o.lecture = true; }},
    {"--panel-hidden", nullptr, N_("window: start with the panel hidden (F1 shows it)"),
     [](Options& o, const std::string&, const std::string&) { o.panelHidden = true; }},
    {"--no-ui", nullptr, N_("hide the panel"),
     [](Options& o, const std::string&, const std::string&) { o.noUi = true; }},
    {"--ui-scale", "S",
     N_("UI scale from 0.5 to 4 (default: the monitor's content scale; full screen and --lecture: capitals 2 percent "
        "of the screen's height)"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.uiScale = float(number(f, v, 0.5, 4.0, _("a number from 0.5 to 4")));
     }},
    {"--probe", "X,Y", N_("print the demo's readout for that pixel after the last frame"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.probe = pair(f, v, ',', 0, 8191, _("X,Y pixel coordinates, e.g. 640,360"));
     }},
    {"--bench", "N", N_("time N offscreen frames after a warm-up and print a table"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.bench = integer(f, v, 1, 100000, _("a frame count from 1 to 100000"));
     }},
    {"--orbit-drag", N_("PX"),
     N_("orbit the camera every frame as a drag of PX pixels to the right would (for ./run bench --window)"),
     [](Options& o, const std::string& f, const std::string& v) {
         o.orbitDrag = float(number(f, v, -100.0, 100.0, _("pixels a frame from -100 to 100")));
     }},
    {"--shader-dir", N_("DIR"), N_("shader root (default: MATHSYNTH_SHADER_DIR, else the source tree)"),
     [](Options& o, const std::string&, const std::string& v) {
         o.shaderDir = v;
         if (v.empty())
             throw UsageError(
                 _("empty value for --shader-dir: allowed an existing folder (leave the flag out for the default)"));
     }},
    {"--verbose", nullptr, N_("print the backend, GL renderer, files used and a failing shader's whole log"),
     [](Options& o, const std::string&, const std::string&) { o.verbose = true; }},
    {"--gl-debug", nullptr,
     N_("debug context and KHR_debug output: any GL error fails the run (exit 1)\n"
        "(also MATHSYNTH_GL_DEBUG=1; with --verbose every driver message is printed)"),
     [](Options& o, const std::string&, const std::string&) { o.glDebug = true; }},
};

const Flag* findFlag(const std::string& name) {
    for (const Flag& f : kFlagTable)
        if (name == f.name || (name == "-h" && std::string(f.name) == "--help")) return &f;
    return nullptr;
}

// Characters, not bytes: the French value names may carry accents.
size_t displayWidth(const std::string& s) {
    size_t n = 0;
    for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return n;
}

}  // namespace

Options parseOptions(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        std::string value;
        bool hasInline = false;
        if (arg.rfind("--", 0) == 0) {
            const auto eq = arg.find('=');
            if (eq != std::string::npos && arg != "--set") {
                value = arg.substr(eq + 1);
                arg = arg.substr(0, eq);
                hasInline = true;
            }
        }
        const Flag* flag = findFlag(arg);
        if (!flag) {
            std::vector<std::string> names;
            for (const Flag& f : kFlagTable) names.emplace_back(f.name);
            const std::string near = closestOf(arg, names);
            const bool dash = arg.rfind("-", 0) == 0;
            if (near.empty())
                throw UsageError(
                    format(dash ? _("unknown flag '{1}'; see --help") : _("unknown argument '{1}'; see --help"),
                           {excerpt(arg)}));
            throw UsageError(format(dash ? _("unknown flag '{1}' (did you mean '{2}'?); see --help")
                                         : _("unknown argument '{1}' (did you mean '{2}'?); see --help"),
                                    {excerpt(arg), near}));
        }
        if (flag->value && !hasInline) {
            if (i + 1 >= argc) throw UsageError(format(_("{1} needs a value; see --help"), {arg}));
            value = argv[++i];
        }
        flag->apply(o, flag->name, value);
    }
    if (const char* env = std::getenv("MATHSYNTH_GL_DEBUG"); env && std::string(env) == "1") o.glDebug = true;
    if (!o.from.empty() && !o.preset.empty())
        throw UsageError(
            _("--from and --preset contradict each other: the screenshot names its own preset; allowed one of them"));
    if (!o.record.empty() && o.bench > 0)
        throw UsageError(_("--record and --bench contradict each other: allowed one of them"));
    if (o.backend == "window" && o.offscreen)
        throw UsageError(
            _("--offscreen and --backend window contradict each other: allowed --backend egl|osmesa with --offscreen"));
    const bool offscreen = o.offscreen || o.backend == "egl" || o.backend == "osmesa";
    if (offscreen && (o.fullscreen || o.monitor > 0 || o.windowPos))
        throw UsageError(
            _("--fullscreen, --monitor and --window-pos are for a window: allowed without --offscreen and with "
              "--backend window"));
    return o;
}

std::string languageArgument(int argc, char** argv) {
    std::string lang;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--lang" && i + 1 < argc) lang = argv[++i];
        else if (a.rfind("--lang=", 0) == 0) lang = a.substr(7);
        else if (a == "--set" && i + 1 < argc) ++i;  // a value, whatever it spells
    }
    return lang;
}

std::string usageText(const char* id, const char* title, const char* chapter, const char* summary) {
    std::string s =
        format(_("{1} — {2} (course chapter {3})"), {id, i18n::tr(title), chapter}) + "\n" + i18n::tr(summary) + "\n\n";
    s += format(_("usage: {1} [options]"), {id}) + "\n\n";
    auto left = [](const Flag& f) {
        return std::string(f.name) + (f.value ? std::string(" ") + i18n::tr(f.value) : "");
    };
    size_t width = 0;
    for (const Flag& f : kFlagTable) width = std::max(width, displayWidth(left(f)));
    for (const Flag& f : kFlagTable) {
        const std::string l = left(f);
        std::string help = i18n::tr(f.help);
        const std::string indent(2 + width + 2, ' ');
        for (size_t at = help.find('\n'); at != std::string::npos; at = help.find('\n', at + 1 + indent.size()))
            help.insert(at + 1, indent);
        s += "  " + l + std::string(width - displayWidth(l) + 2, ' ') + help + "\n";
    }
    s += "\n";
    s += _(R"(Text size (window): Ctrl+= / Ctrl+- larger / smaller panel and captions, Ctrl+0 back to the
automatic size (full screen and --lecture: capitals 2 percent of the screen's height).
)");
    s += _(R"(Keys (window): PageDown/PageUp next/previous preset, Home reset, F1 hide panel,
F2 French/English, F3 theme (dark, light, contrast), F11 full screen, B or . black screen,
L lecture captions,
Ctrl+PageDown/Ctrl+PageUp next/previous chapter, F12 screenshot, F9 start/stop recording,
Ctrl+S save the state as a preset, Esc quit. Mouse: drag to orbit, right-drag to pan,
wheel to zoom.
Exit status: 0 success, 2 bad usage, 1 runtime failure.
)");
    // Said apart from the keys above, so that their translation stays as it is.
    s += _(R"(Chapters: in this program, Ctrl+PageDown/Ctrl+PageUp (or the panel's chapter menu) opens
the host, build/bin/mathsynth --chapter ID, in its place: from then on the six chapters share
one window, switched in place with no black gap, each coming back as it was left.
)");
    return s;
}

}  // namespace ms
