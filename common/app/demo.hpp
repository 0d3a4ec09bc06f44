// The Demo base class: a demo overrides a few hooks, the framework owns the
// rest (context, viewport, input, camera, main loop, UI panel, screenshots,
// error reporting). One MATHSYNTH_DEMO line at the end of a demo gives its entry (its
// metadata and a factory); add_demo gives the standalone program a main() that runs that
// entry, and the chooser (build/bin/mathsynth --chapter ID) hosts all six entries in one window.
//
//   class Homogeneous : public ms::Demo {
//       void declareParams(ms::Params& p) override;  // parameters and presets
//       void init() override;                        // programs and meshes: a recipe
//       void paramsChanged() override;               // optional: derive state, once per change
//       void update(float dt) override;              // optional animation
//       bool animating() const override;             // ...and whether it plays now
//       void render(const ms::Frame& f) override;    // draw the scene
//       void describe(ms::panel::Record& r) const override;  // the live mathematics, as data
//       ProbeReadout measureProbe(const ProbeSample& s, const Frame& f) override;  // a pixel's readout (useProbe)
//   };
//   MATHSYNTH_DEMO(Homogeneous, "homogeneous", "Homogeneous coordinates", "1.1", "01_homogeneous",
//                  "Points as classes k·A, normalisation by w, points at infinity")
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "app/camera.hpp"
#include "app/exercise_hook.hpp"
#include "app/pane.hpp"
#include "app/params.hpp"
#include "app/probe.hpp"
#include "app/record.hpp"
#include "core/json.hpp"

namespace ms {

namespace gl {
class Gizmos;
class Program;
}

struct DemoInfo {
    const char* id;          // command name, golden folder key: "homogeneous"
    const char* title;       // "Homogeneous coordinates"
    const char* chapter;     // course chapter: "1.1"
    const char* shaderDir;   // folder under shaders/: "01_homogeneous"
    const char* summary;     // one line for --help and `./run`
};

// What a frame needs to draw the scene area.
struct Frame {
    glm::ivec4 viewport{0};  // x, y, width, height in framebuffer pixels (GL origin: bottom-left)
    glm::ivec2 framebuffer{0};
    float aspect = 1.0f;
    glm::mat4 view{1.0f}, proj{1.0f};  // the orbit camera for this viewport
    OrbitCamera camera;                // the camera this frame is drawn with

    // The scene area as a cols × rows grid; pane(i) is the i-th, row by row from the top left.
    Pane pane(int cols, int rows, int index, Fit fit = Fit::Height) const {
        return makePane(viewport, framebuffer, camera, cols, rows, index, fit);
    }
    Pane whole() const { return pane(1, 1, 0); }
};

// One more row of the --bench table, printed by the app after its own (e.g. a draw's GPU time).
struct BenchRow {
    std::string measure;  // "phong: timer query"
    double value = 0.0;
    std::string unit;     // "ms"
};

class App;
namespace web {
class Session;
}

// What a demo's protected helpers reach: the run that hosts it, App natively (app/app.hpp),
// web::Session in the browser (web/session.hpp).
class DemoHost {
public:
    virtual gl::Program& loadProgram(const std::string& vert, const std::string& frag, const std::string& defines) = 0;
    virtual gl::Gizmos& gizmos() = 0;
    virtual const Frame& frame() const = 0;
    virtual void goToPresetNamed(const std::string& name) = 0;
    virtual bool windowed() const = 0;

protected:
    ~DemoHost() = default;
};

class Demo;
// A panel control's action (app/record.hpp), whoever hosts the demo: its preset, as PageDown
// would go there, or its values written as one change (Params::setAll). Throws UsageError
// (nothing changed) for a bad name or value.
void applyAction(DemoHost& host, Params& params, const panel::Action& action);
// The framework's part of a demo's parameters, after the demo's own (declareParams): the probe's
// (useProbe), the orbit camera's, then the demo's presets file (DEMO_DIR/NN_topic/presets.ini,
// checked value by value as --set would be). Every host declares a demo through it.
void declareDemo(Demo& demo, Params& params, const DemoInfo& info);

// Demo::paramsChanged() once when a parameter was written, the camera moved (a drag writes it
// without a parameter), the scene area moved or was resized (a pane's aspect), or the course's
// functions were swapped (an exercise), since the last call with the same `seen`.
struct DerivedSeen {
    unsigned long writes = ~0UL;
    glm::ivec4 viewport{0};
    std::array<float, 9> camera{};
    unsigned long course = ~0UL;
};
void deriveDemoState(Demo& demo, const Params& params, const glm::ivec4& viewport, DerivedSeen& seen);

class Demo {
public:
    virtual ~Demo() = default;

    virtual void declareParams(Params& params) = 0;
    virtual void init() = 0;
    virtual void update(float /*dt*/) {}
    // Called before a frame (and before --report) when a parameter was written since the last
    // call: by a widget, --set, a preset or its animated step, a reset, --from; and when the
    // scene area changed size, so frame() (a pane's aspect) may be read here. State derived
    // from the parameters is computed here, once per change, not again in every hook.
    virtual void paramsChanged() {}
    // True while update() changes the picture by itself (an animation playing): the
    // window then redraws every frame; otherwise it waits for input.
    virtual bool animating() const { return false; }
    virtual void render(const Frame& frame) = 0;
    // The live mathematics as a record (app/record.hpp): headings, lines with their numbers,
    // vectors, matrices, plots, and the values --report adds. It formats the state that
    // paramsChanged() derived and computes nothing; the framework draws it in the panel and
    // writes it to --report (values.KEY, and every item under "panel").
    virtual void describe(panel::Record& /*record*/) const {}
    // A click in the scene (framebuffer pixel, top-left origin). Window only.
    virtual void onClick(glm::ivec2 /*pixel*/, const Frame& /*frame*/) {}
    // The framework's pixel probe (app/probe.hpp), for a demo that called useProbe: the pane
    // it lives on (a click elsewhere moves nothing; --probe elsewhere is refused)...
    virtual Pane probePane(const Frame& frame) const { return frame.whole(); }
    // ...and, after render() every frame it is measured, the pixel read back turned into the
    // readout that the panel (probeReadout()), --probe and --report show. It may draw over the
    // scene (marks at the probed point): the framework flushes the gizmos after it.
    virtual ProbeReadout measureProbe(const ProbeSample& /*sample*/, const Frame& /*frame*/) { return {}; }
    // ...unless the view of the moment has nothing to probe: then one line saying where the
    // probe works (it names what is allowed), and the pixel is neither read back nor followed;
    // --probe is refused with that line. Asked after paramsChanged(), from the parameters.
    virtual std::string probeUnavailable() const { return ""; }
    // `--bench N`: rows the demo adds to the table (empty: none).
    virtual std::vector<BenchRow> benchRows() const { return {}; }

protected:
    // Loads a program from the demo's shader folder ("lighting.vert"), or from the
    // shader root when the path has a folder ("common/gizmo.vert"); `defines` make a
    // variant (gl::ShaderLibrary::load), cheap to ask for again every frame.
    gl::Program& loadProgram(const std::string& vert, const std::string& frag, const std::string& defines = "");
    gl::Gizmos& gizmos();
    // Scene viewport of the current frame.
    const Frame& frame() const;
    // Goes to a preset as PageDown would (title, panel and metadata follow).
    // Throws UsageError for an unknown name.
    void goToPreset(const std::string& name);
    bool windowed() const;
    // Asks for the framework's probe (call it in declareParams): probe_x, probe_y and, with
    // spec.withSwitch, probe are declared after the demo's own parameters.
    void useProbe(ProbeSpec spec = {}) {
        probeState_.wanted = true;
        probeState_.spec = spec;
    }
    // The last frame's readout (measureProbe's), or nullptr while the probe is not measured.
    const ProbeReadout* probeReadout() const { return probeState_.readout ? &*probeState_.readout : nullptr; }

    OrbitCamera camera;  // the framework binds it to camera_* parameters

private:
    friend class App;
    friend class web::Session;
    friend void declareDemo(Demo& demo, Params& params, const DemoInfo& info);
    friend void deriveDemoState(Demo& demo, const Params& params, const glm::ivec4& viewport, DerivedSeen& seen);
    DemoHost* host_ = nullptr;
    ProbeState probeState_;  // the framework binds it to probe_* parameters
};

// `openExercise` opens `--exercise NAME`'s session (common/exercise, above the framework), or is
// nullptr for a program without exercises.
int runDemo(std::unique_ptr<Demo> demo, const DemoInfo& info, int argc, char** argv, ExerciseOpener openExercise);

}  // namespace ms

// main() is where the exercise session (common/exercise/session.cpp) plugs into the framework:
// the framework itself never names it.
namespace ms::exercise {
std::unique_ptr<ms::ExerciseHook> openSession(const ms::ExerciseRequest& request);
}

namespace ms {
// What MATHSYNTH_DEMO gives: the demo's metadata and a way to make one. The standalone
// program (cmake/AddDemo.cmake writes its main) runs one; the host runs them all in turn.
struct DemoEntry {
    DemoInfo info;
    std::unique_ptr<Demo> (*make)();
};

// The host (build/bin/mathsynth --chapter ID): every chapter of `entries` in one window and one
// GL context, the chapter switch replacing the demo in place. argv: --chapter ID (the chapter it
// opens on), offscreen --tour ID,ID@PRESET,... [--tour-dir DIR] (switch through those chapters,
// each switch timed), and a standalone demo's flags, read as the demo reads them.
int runHosted(const std::vector<DemoEntry>& entries, int argc, char** argv, ExerciseOpener openExercise);
}  // namespace ms

// The entry is named after the class (mathsynthDemo_Homogeneous), found by cmake/AddDemo.cmake.
#define MATHSYNTH_DEMO(Class, id, title, chapter, shaderDir, summary)                     \
    ms::DemoEntry mathsynthDemo_##Class() {                                               \
        return {{id, title, chapter, shaderDir, summary},                                 \
                []() -> std::unique_ptr<ms::Demo> { return std::make_unique<Class>(); }}; \
    }
