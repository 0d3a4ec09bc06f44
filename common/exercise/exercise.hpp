// Student exercises (exercises/): what an exercise is, how its checks run, what they report.
//
// An exercise is one function the student writes, with the signature of a reference in
// common/math (C++) or shaders/common (GLSL). Its check is a list of cases (random inputs from a
// printed seed, plus the edge cases); each case turns an implementation into a Behaviour: what
// the result *does* (a matrix applied to points, a rotation applied to vectors, a shader's
// pixels), so that a right answer written another way passes. The expected behaviour is the
// reference's. Known mistakes are small variants of the reference, written once each: when the
// student's behaviour matches one on every case, the checker names it and gives its hint.
//
// The registry is exercises/checks/list.cpp: one line per exercise.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ms::exercise {

// What a case observed: the compared numbers, and how to show them to a student.
struct Behaviour {
    std::vector<float> values;
    std::string text;  // e.g. the matrix's rows, or "(0.5, 0.25, 1)"
    // Image cases (GLSL): values are width × height × 3 floats, row 0 at the bottom.
    int width = 0, height = 0;
    bool todo = false;  // the implementation reported "à faire / to do"
};

// An implementation: a C++ function pointer (type-erased), or GLSL source text.
struct Impl {
    const void* fn = nullptr;
    std::string glsl;
};

struct Case {
    std::string label;  // "seedPerspective(f = 2)": also names where a crash happened
    std::string input;  // the inputs, in words
    std::function<Behaviour(const Impl&)> run;
};

struct Mistake {
    const char* id;    // short, stable: "transposed"
    const char* name;  // N_("the matrix is transposed (t in the last row)")
    const char* hint;  // N_("...")
    Impl impl;
};

enum class Kind { Cpp, Glsl };

struct Exercise {
    const char* id;         // "perspective": the file name and the command-line name
    const char* chapter;    // "03_projections"
    Kind kind = Kind::Cpp;
    const char* symbol;     // C++: the function's name (MS_EXERCISE's); GLSL: the main function
    const char* title;      // N_("The perspective matrix of the slide")
    const char* teaches;    // N_(one line for docs/exercises.md)
    const char* demo;       // the demo that shows it: "projections"
    std::array<const char*, 3> hints;  // the idea; where the demo shows it; nearly the answer
    Impl reference;
    std::vector<Mistake> mistakes;
    // The cases for a seed (random ones drawn from it, edge cases always).
    std::function<std::vector<Case>(std::uint32_t seed)> cases;
    float tol = 1e-4f;  // |expected − got| <= tol·max(1, |expected|)
    std::string file() const;  // "03_projections/perspective.cpp"
};

// exercises/checks/list.cpp: every exercise in chapter order.
const std::vector<const Exercise*>& all();
const Exercise* find(const std::string& id);

enum class Status { Done, Failing, Todo, CompileError, Crashed, TimedOut, Missing };
const char* statusId(Status s);  // "done", "failing", "todo", "compile-error", "crashed", "timeout", "missing"

struct Outcome {
    Status status = Status::Todo;
    int passed = 0, total = 0;  // cases
    std::string caseLabel, input, expected, got, where;  // the first failing case (or the crash's)
    std::string mistakeId;       // a known mistake matched, or empty
    std::string message;         // compile error, exception text, crash signal
    std::string diffImage;       // GLSL: the difference image written for the failing case
};

// Runs the checks of `ex` on `impl` in this process (no protection: see runIsolated).
// `announce` is told each case's label before it runs (the isolated runner sends it to the parent).
// `outDir`, when not empty, receives the difference image of a failing image case.
Outcome runChecks(const Exercise& ex, const Impl& impl, std::uint32_t seed,
                  const std::function<void(const std::string&)>& announce = {}, const std::string& outDir = {});

// The same in a child process with a time limit: a crash gives Crashed, an endless loop TimedOut,
// both naming the case ("crashed in seedPerspective(f = 2)").
// `load` runs in the child too (loading student code can crash as well); it may throw
// LoadError, which gives Status::Missing with its message.
Outcome runIsolated(const Exercise& ex, const std::function<Impl()>& load, std::uint32_t seed, int timeLimitSec,
                    const std::string& outDir = {});

struct LoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The student's implementation of `ex`: C++ from the shared object `libPath` (its
// ms_exercise_SYMBOL entry point), GLSL from the text of `sourcePath`. Throws LoadError.
Impl loadStudent(const Exercise& ex, const std::string& libPath, const std::string& sourcePath);

// Compares two behaviours case-wise: true when every value is within tol (NaN never is); *worst
// receives the index of the largest difference.
bool sameBehaviour(const Behaviour& a, const Behaviour& b, float tol, std::size_t* worst = nullptr);

// The fixed seed the checker prints (and --seed changes).
constexpr std::uint32_t kDefaultSeed = 20240914u;

}  // namespace ms::exercise
