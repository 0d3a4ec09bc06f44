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

#include "exercise/exercise.hpp"

namespace ms::gl {
class ShaderLibrary;
}

namespace ms::exercise {

// Difference: the framework draws the scene twice (reference, then mine) and shows |mine − reference| × 4.
enum class View { Reference, Mine, Difference };

class Session {
public:
    // Throws UsageError for an unknown exercise, or one whose demo is not `demoId`.
    Session(const std::string& name, const std::string& demoId, gl::ShaderLibrary& shaders);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Every half second or so: re-check after a save, load a rebuilt shared object.
    // True when the picture may have changed.
    bool poll();
    void drawPanel();
    View view() const { return view_; }
    // Puts the reference (or the student's code) in place for one pass of a Difference frame;
    // the view itself does not change. The caller rebuilds the shaders (reloadChanged) after.
    void usePass(View pass);
    // One line for stdout (offscreen runs, the window's first frame).
    std::string statusLine() const;

private:
    void startCheck();
    void readResult();
    void loadLibrary();
    void apply();  // the current view into the slots / the shader override
    void applyView(View v);

    const Exercise& ex_;
    gl::ShaderLibrary& shaders_;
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
