#include "app/options.hpp"

#include <cstdlib>


#include "app/errors.hpp"
#include "app/number.hpp"
#include "app/params.hpp"

namespace ms {

namespace {

const std::vector<std::string> kFlags = {"--help", "--list-params", "--list-presets", "--preset", "--set",
                                         "--offscreen", "--backend", "--size", "--frames", "--time",
                                         "--screenshot", "--no-ui", "--ui-scale", "--verbose", "--bench",
                                         "--shader-dir", "--probe", "--gl-debug"};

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
        throw UsageError(num::badValueMessage(v, flag, std::string("expected two integers separated by '") + sep + "'", allowed));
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
            if (i + 1 >= argc) throw UsageError(arg + " needs a value; see --help");
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") o.help = true;
        else if (arg == "--list-params") o.listParams = true;
        else if (arg == "--list-presets") o.listPresets = true;
        else if (arg == "--preset") o.preset = next();
        else if (arg == "--set") o.sets.push_back(next());
        else if (arg == "--offscreen") o.offscreen = true;
        else if (arg == "--backend") {
            o.backend = next();
            if (o.backend != "window" && o.backend != "egl" && o.backend != "osmesa")
                throw UsageError("unknown backend '" + o.backend + "': allowed window|egl|osmesa");
        } else if (arg == "--size") o.size = pair(arg, next(), 'x', 16, 8192, "WxH with 16 <= W, H <= 8192, e.g. 1280x720");
        else if (arg == "--frames") o.frames = integer(arg, next(), 1, 1000000, "an integer from 1 to 1000000");
        else if (arg == "--time") o.time = number(arg, next(), 0.0, 86400.0, "seconds from 0 to 86400");
        else if (arg == "--screenshot") {
            o.screenshot = next();
            if (o.screenshot.size() < 5 || o.screenshot.substr(o.screenshot.size() - 4) != ".png")
                throw UsageError("bad value '" + o.screenshot + "' for --screenshot: allowed a path ending in .png");
        } else if (arg == "--no-ui") o.noUi = true;
        else if (arg == "--ui-scale") o.uiScale = float(number(arg, next(), 0.5, 4.0, "a number from 0.5 to 4"));
        else if (arg == "--verbose") o.verbose = true;
        else if (arg == "--gl-debug") o.glDebug = true;
        else if (arg == "--bench") o.bench = integer(arg, next(), 1, 100000, "a frame count from 1 to 100000");
        else if (arg == "--shader-dir") {
            o.shaderDir = next();
            if (o.shaderDir.empty())
                throw UsageError("empty value for --shader-dir: allowed an existing folder (leave the flag out for the default)");
        }
        else if (arg == "--probe") o.probe = pair(arg, next(), ',', 0, 8191, "X,Y pixel coordinates, e.g. 640,360");
        else {
            const std::string near = closestOf(arg, kFlags);
            throw UsageError("unknown " + std::string(arg.rfind("-", 0) == 0 ? "flag" : "argument") + " '" + arg + "'" +
                             (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; see --help");
        }
    }
    if (const char* env = std::getenv("MATHSYNTH_GL_DEBUG"); env && std::string(env) == "1") o.glDebug = true;
    if (o.backend == "window" && o.offscreen)
        throw UsageError("--offscreen and --backend window contradict each other: allowed --backend egl|osmesa with --offscreen");
    return o;
}

std::string usageText(const char* id, const char* title, const char* chapter, const char* summary) {
    std::string s;
    s += std::string(id) + " — " + title + " (course chapter " + chapter + ")\n" + summary + "\n\n";
    s += "usage: " + std::string(id) + R"( [options]

  --help                 this text
  --list-params          every parameter: name, type, default, range, unit
  --list-presets         the lecture's presets, in order
  --preset NAME          start from a preset
  --set NAME=VALUE       set a parameter (repeatable; vectors and colours as 1,0.5,0)
  --offscreen            render without a window (egl, falling back to osmesa) and write a PNG
  --backend B            window|egl|osmesa (default: window)
  --size WxH             framebuffer size (default 1280x720)
  --frames N             frames to draw (offscreen default 1; window: until closed)
  --time SECONDS         start the animation clock there; fixed 1/60 s steps, deterministic
  --screenshot PATH.png  write the last frame there (offscreen default: ID.png)
  --no-ui                hide the panel
  --ui-scale S           UI scale from 0.5 to 4 (default: the monitor's content scale)
  --probe X,Y            print the demo's readout for that pixel after the last frame
  --bench N              time N offscreen frames after a warm-up and print a table
  --shader-dir DIR       shader root (default: MATHSYNTH_SHADER_DIR, else the source tree)
  --verbose              print the backend, GL renderer and files used
  --gl-debug             debug context and KHR_debug output: any GL error fails the run (exit 1)
                         (also MATHSYNTH_GL_DEBUG=1; with --verbose every driver message is printed)

Keys (window): PageDown/PageUp next/previous preset, Home reset, F1 hide panel,
F12 screenshot, Esc quit. Mouse: drag to orbit, right-drag to pan, wheel to zoom.
Exit status: 0 success, 2 bad usage, 1 runtime failure.
)";
    return s;
}

}  // namespace ms
