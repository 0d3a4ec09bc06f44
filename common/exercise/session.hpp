// `./run exercise NAME` in the demo: the student's function in the reference's place, the
// Reference | Mine switch, the exercise's status kept live, and its hints one level at a time.
//
// The status comes from the checker itself (exercise_check NAME --json), run in the background
// whenever the student's file changes; it also rebuilds the C++ shared object, which the demo
// then loads again (a copy under a new name, so that the dlopen is fresh). A GLSL exercise's
// file is read in place of its shared include, and reloads on save like every shader.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/exercise_hook.hpp"
#include "exercise/exercise.hpp"

namespace ms::gl {
class ShaderLibrary;
}

namespace ms::exercise {

using View = ExerciseHook::View;

// The session plugs the student's function (or, with --exercise-impl, the reference or a known
// mistake) into the course's table (common/math/course.hpp): every call site of the demo then
// computes with it. A GLSL exercise's file replaces its shared include.
class Session : public ExerciseHook {
public:
    // Throws UsageError for an unknown exercise, one whose demo is not `demoId`, or an unknown
    // implementation (`impl`: "", "reference", "mistake:ID").
    Session(const std::string& name, const std::string& impl, const std::string& demoId, gl::ShaderLibrary& shaders);
    ~Session() override;
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Every half second or so: re-check after a save, load a rebuilt shared object.
    // True when the picture may have changed.
    bool poll() override;
    void drawPanel() override;
    View view() const override { return view_; }
    void usePass(View pass) override;
    std::string statusLine() const override;
    std::string preset() const override;

private:
    void startCheck();
    void readResult();
    void loadLibrary();
    void apply();  // the current view into the course table / the shader override
    void applyView(View v);

    const Exercise& ex_;
    gl::ShaderLibrary& shaders_;
    // --exercise-impl: a known implementation drawn in place of the student's (no check runs).
    const Impl* fixed_ = nullptr;
    std::string fixedName_;  // "reference", "mistake:ID"
    std::filesystem::path fixedGlsl_;  // a GLSL one, written where the shaders can read it
    std::filesystem::path source_, lib_, json_;
    std::filesystem::file_time_type sourceStamp_{}, libStamp_{};
    View view_ = View::Mine;
    int hintsShown_ = 0;
    bool live_ = false;  // a demo call site goes through this exercise's function
    const void* studentFn_ = nullptr;
    int loads_ = 0;

    std::thread worker_;
    std::atomic<bool> running_{false}, finished_{false};
    bool haveResult_ = false;
    std::string status_ = "todo", caseLabel_, input_, expected_, got_, mistake_, message_, where_;
    int passed_ = 0, total_ = 0;
};

}  // namespace ms::exercise
