#include "app/options.hpp"

#include <cstdlib>


#include "app/errors.hpp"
#include "app/number.hpp"
#include "app/params.hpp"
#include "ui/language.hpp"

namespace ms {

using i18n::format;

namespace {

const std::vector<std::string> kFlags = {"--help", "--list-params", "--list-presets", "--preset", "--set",
                                         "--offscreen", "--backend", "--size", "--frames", "--time",
                                         "--screenshot", "--no-ui", "--ui-scale", "--verbose", "--bench",
                                         "--shader-dir", "--probe", "--lang", "--quit-after", "--gl-debug",
                                         "--fullscreen", "--monitor", "--window-pos", "--lecture", "--panel-hidden",
                                         "--no-transitions", "--record", "--presets", "--from"};

[[noreturn]] void badValue(const std::string& flag, const std::string& v, const char* allowed) {
    throw UsageError(format(_("bad value '{1}' for {2}: allowed {3}"), {v, flag, allowed}));
}

// Every number goes through the one grammar (app/number.hpp); the message quotes the whole value.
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
        throw UsageError(num::badValueMessage(v, flag, format(_("expected two integers separated by '{1}'"), {std::string(1, sep)}), allowed));
    long long a = 0, b = 0;
    num::Refusal r = num::readInteger(v.substr(0, at), lo, hi, a);
    if (r == num::Refusal::None) r = num::readInteger(v.substr(at + 1), lo, hi, b);
    num::throwIfRefused(r, v, flag, allowed);
    return {int(a), int(b)};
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
        auto next = [&]() -> std::string {
            if (hasInline) return value;
            if (i + 1 >= argc) throw UsageError(format(_("{1} needs a value; see --help"), {arg}));
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") o.help = true;
        else if (arg == "--list-params") o.listParams = true;
        else if (arg == "--list-presets") o.listPresets = true;
        else if (arg == "--preset") o.preset = next();
        else if (arg == "--set") o.sets.push_back(next());
        else if (arg == "--lang") {
            o.lang = next();
            if (!i18n::parse(o.lang)) throw UsageError(format(_("unknown language '{1}' for --lang: allowed fr|en"), {o.lang}));
        }
        else if (arg == "--offscreen") o.offscreen = true;
        else if (arg == "--backend") {
            o.backend = next();
            if (o.backend != "window" && o.backend != "egl" && o.backend != "osmesa")
                throw UsageError(format(_("unknown backend '{1}': allowed window|egl|osmesa"), {o.backend}));
        } else if (arg == "--size") {
            o.size = pair(arg, next(), 'x', 16, 8192, _("WxH with 16 <= W, H <= 8192, e.g. 1280x720"));
            o.sizeGiven = true;
        }
        else if (arg == "--frames") o.frames = integer(arg, next(), 1, 1000000, _("an integer from 1 to 1000000"));
        else if (arg == "--quit-after") o.quitAfter = number(arg, next(), 0.1, 86400.0, _("seconds from 0.1 to 86400"));
        else if (arg == "--time") o.time = number(arg, next(), 0.0, 86400.0, _("seconds from 0 to 86400"));
        else if (arg == "--screenshot") {
            o.screenshot = next();
            if (o.screenshot.size() < 5 || o.screenshot.substr(o.screenshot.size() - 4) != ".png")
                badValue("--screenshot", o.screenshot, _("a path ending in .png"));
        } else if (arg == "--no-ui") o.noUi = true;
        else if (arg == "--ui-scale") o.uiScale = float(number(arg, next(), 0.5, 4.0, _("a number from 0.5 to 4")));
        else if (arg == "--verbose") o.verbose = true;
        else if (arg == "--gl-debug") o.glDebug = true;
        else if (arg == "--bench") o.bench = integer(arg, next(), 1, 100000, _("a frame count from 1 to 100000"));
        else if (arg == "--shader-dir") {
            o.shaderDir = next();
            if (o.shaderDir.empty())
                throw UsageError(_("empty value for --shader-dir: allowed an existing folder (leave the flag out for the default)"));
        }
        else if (arg == "--fullscreen") o.fullscreen = true;
        else if (arg == "--monitor") o.monitor = integer(arg, next(), 1, 64, _("a monitor number from 1 (the primary) up"));
        else if (arg == "--window-pos") o.windowPos = pair(arg, next(), ',', -65536, 65536, _("X,Y screen coordinates, e.g. 100,50"));
        else if (arg == "--lecture") o.lecture = true;
        else if (arg == "--panel-hidden") o.panelHidden = true;
        else if (arg == "--no-transitions") o.noTransitions = true;
        else if (arg == "--record") {
            o.record = next();
            if (o.record.empty()) throw UsageError(_("empty value for --record: allowed a .mp4 or .gif file, or a folder ending in /"));
        } else if (arg == "--presets") {
            o.presetsFile = next();
            if (o.presetsFile.empty()) throw UsageError(_("empty value for --presets: allowed a presets file (leave the flag out for the default)"));
        } else if (arg == "--from") {
            o.from = next();
            if (o.from.empty()) throw UsageError(_("empty value for --from: allowed a PNG screenshot written by the demo"));
        }
        else if (arg == "--probe") o.probe = pair(arg, next(), ',', 0, 8191, _("X,Y pixel coordinates, e.g. 640,360"));
        else {
            const std::string near = closestOf(arg, kFlags);
            const bool flag = arg.rfind("-", 0) == 0;
            if (near.empty()) throw UsageError(format(flag ? _("unknown flag '{1}'; see --help") : _("unknown argument '{1}'; see --help"), {arg}));
            throw UsageError(format(flag ? _("unknown flag '{1}' (did you mean '{2}'?); see --help")
                                         : _("unknown argument '{1}' (did you mean '{2}'?); see --help"),
                                    {arg, near}));
        }
    }
    if (const char* env = std::getenv("MATHSYNTH_GL_DEBUG"); env && std::string(env) == "1") o.glDebug = true;
    if (!o.from.empty() && !o.preset.empty())
        throw UsageError(_("--from and --preset contradict each other: the screenshot names its own preset; allowed one of them"));
    if (!o.record.empty() && o.bench > 0) throw UsageError(_("--record and --bench contradict each other: allowed one of them"));
    if (o.backend == "window" && o.offscreen)
        throw UsageError(_("--offscreen and --backend window contradict each other: allowed --backend egl|osmesa with --offscreen"));
    const bool offscreen = o.offscreen || o.backend == "egl" || o.backend == "osmesa";
    if (offscreen && (o.fullscreen || o.monitor > 0 || o.windowPos))
        throw UsageError(_("--fullscreen, --monitor and --window-pos are for a window: allowed without --offscreen and with --backend window"));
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
    std::string s = format(_("{1} — {2} (course chapter {3})"), {id, i18n::tr(title), chapter}) + "\n" + i18n::tr(summary) + "\n\n";
    s += format(_("usage: {1} [options]"), {id}) + "\n\n";
    s += _(R"(  --help                 this text
  --list-params          every parameter: name, type, default, range, unit
  --list-presets         the lecture's presets, in order
  --preset NAME          start from a preset
  --set NAME=VALUE       set a parameter (repeatable; vectors and colours as 1,0.5,0)
  --lang fr|en           language (default: from LANGUAGE, LC_ALL, LC_MESSAGES, LANG)
  --offscreen            render without a window (egl, falling back to osmesa) and write a PNG
  --backend B            window|egl|osmesa (default: window)
  --size WxH             framebuffer size (default 1280x720)
  --frames N             frames to draw (offscreen default 1; window: until closed)
  --quit-after SECONDS   window: close after that long and print how many frames it drew
  --time SECONDS         start the animation clock there; fixed 1/60 s steps, deterministic
  --screenshot PATH.png  write the last frame there (offscreen default: ID.png)
  --record PATH          write every frame as a clip: PATH.mp4 or PATH.gif (through ffmpeg,
                         when installed) or PNG frames into a folder (PATH/); fixed 1/60 s
                         steps; offscreen default 180 frames (3 s), window until F9 or closed
  --from SHOT.png        start in the state a screenshot of this demo records (parameters,
                         preset, language, time, size)
  --presets FILE         the teacher's presets file, loaded after the built-in presets
                         (default: $XDG_CONFIG_HOME/mathsynth/ID.presets, else ~/.config/...)
  --no-transitions       preset steps jump at once (window; offscreen and --time always do)
  --no-ui                hide the panel
  --ui-scale S           UI scale from 0.5 to 4 (default: the monitor's content scale)
  --probe X,Y            print the demo's readout for that pixel after the last frame
  --bench N              time N offscreen frames after a warm-up and print a table
  --shader-dir DIR       shader root (default: MATHSYNTH_SHADER_DIR, else the source tree)
  --verbose              print the backend, GL renderer and files used
  --gl-debug             debug context and KHR_debug output: any GL error fails the run (exit 1)
                         (also MATHSYNTH_GL_DEBUG=1; with --verbose every driver message is printed)
  --fullscreen           window: start full screen (F11 toggles it)
  --monitor N            window: the monitor to use, 1 the primary (the projector is often 2)
  --window-pos X,Y       window: where to open it (a chapter switch passes it on)
  --lecture              show the current step's title and caption large over the scene (L)
  --panel-hidden         window: start with the panel hidden (F1 shows it)

Keys (window): PageDown/PageUp next/previous preset, Home reset, F1 hide panel,
F2 French/English, F11 full screen, B or . black screen, L lecture captions,
Ctrl+PageDown/Ctrl+PageUp next/previous chapter, F12 screenshot, F9 start/stop recording,
Ctrl+S save the state as a preset, Esc quit. Mouse: drag to orbit, right-drag to pan,
wheel to zoom.
Exit status: 0 success, 2 bad usage, 1 runtime failure.
)");
    return s;
}

}  // namespace ms
