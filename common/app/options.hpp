// The command-line contract shared by every demo.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ms {

struct Options {
    bool help = false, listParams = false, listPresets = false;
    std::string preset;
    std::vector<std::string> sets;        // NAME=VALUE, in order
    bool offscreen = false;
    std::string backend;                  // "", window, egl, osmesa
    glm::ivec2 size{1280, 720};
    int frames = -1;                      // -1: offscreen 1, window until closed
    std::optional<double> time;           // fixed clock start
    std::optional<double> quitAfter;      // window: close after this many seconds
    std::string screenshot;
    std::string report;                   // --report PATH.json, written after the last frame
    bool noUi = false;
    float uiScale = 0.0f;                 // 0: follow the monitor
    bool verbose = false;
    bool glDebug = false;                 // --gl-debug or MATHSYNTH_GL_DEBUG=1
    int bench = 0;                        // frames to time
    float orbitDrag = 0.0f;               // --orbit-drag PX: a steady drag of PX pixels a frame (./run bench)
    std::string shaderDir;
    std::optional<glm::ivec2> probe;
    std::string lang;                     // "", fr, en (runDemo reads it first: languageArgument)
    std::string theme;                    // "", dark, light, contrast ("": dark, or a --from shot's)
    // The lecture hall (window only): full screen on a chosen monitor, the window where
    // the previous chapter left it (a chapter switch passes it on), captions shown large.
    bool fullscreen = false;
    int monitor = 0;                      // 1-based, 0: the primary monitor
    std::optional<glm::ivec2> windowPos;  // screen coordinates of the window's top-left corner
    bool lecture = false;
    bool panelHidden = false;             // --panel-hidden: F1's state, passed on by a chapter switch
    bool sizeGiven = false;               // --size was given (--from otherwise takes the PNG's)
    bool noTransitions = false;           // preset steps jump instead of animating
    std::string record;                   // --record PATH: .mp4, .gif or a PNG folder
    std::string presetsFile;              // --presets FILE ("" : the default per-demo file)
    std::string from;                     // --from shot.png: start in the state it records
    std::string exercise;                 // --exercise NAME: the student's function in the reference's place
    std::string exerciseImpl;             // --exercise-impl reference|mistake:ID: that one instead of the student's
};

// Throws UsageError with one line naming the bad argument and what is allowed.
Options parseOptions(int argc, char** argv);
// --lang's value as given (its last occurrence), "" when absent: read before the other
// flags so that their errors come in the chosen language.
std::string languageArgument(int argc, char** argv);
std::string usageText(const char* id, const char* title, const char* chapter, const char* summary);

}  // namespace ms
