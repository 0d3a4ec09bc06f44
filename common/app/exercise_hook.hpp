// What the framework asks of an exercise session (`--exercise NAME`). The session lives above
// the framework (common/exercise implements this interface); the app knows only this, and gets
// the session from the opener that MATHSYNTH_DEMO hands to runDemo.
#pragma once

#include <memory>
#include <string>

namespace ms {

namespace gl {
class ShaderLibrary;
}

class ExerciseHook {
public:
    // Difference: the framework draws the scene twice (reference, then mine) and shows |mine − reference| × 4.
    enum class View { Reference, Mine, Difference };
    virtual ~ExerciseHook() = default;
    virtual View view() const = 0;
    // Puts the reference (or the student's code) in place for one pass of a Difference frame;
    // the view itself does not change. The caller rebuilds the shaders (reloadChanged) after.
    virtual void usePass(View pass) = 0;
    // Every half second or so in a window: true when the picture may have changed.
    virtual bool poll() = 0;
    virtual void drawPanel() = 0;
    // One line for stdout (offscreen runs, the window's first frame).
    virtual std::string statusLine() const = 0;
    // The preset where the exercise's function shapes the picture ("" for none).
    virtual std::string preset() const = 0;
};

struct ExerciseRequest {
    std::string name;    // --exercise NAME
    std::string impl;    // --exercise-impl: "" (the student's), "reference", "mistake:ID"
    std::string demoId;  // the demo asking
    gl::ShaderLibrary* shaders = nullptr;
};

// Opens the session for a request; throws UsageError for a bad name or implementation.
using ExerciseOpener = std::unique_ptr<ExerciseHook> (*)(const ExerciseRequest&);

}  // namespace ms
