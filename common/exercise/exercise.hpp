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
    // N_(what this case tests and how to get it right): shown first when this case is the first
    // to fail and no known mistake matches (else the exercise's level-1 hint is the first).
    const char* hint = nullptr;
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

// One case's verdict, for --json's "cases".
struct CaseVerdict {
    std::string label;
    bool passed = false;
};

struct Outcome {
    Status status = Status::Todo;
    int passed = 0, total = 0;  // cases that pass, cases
    int failed = 0;             // cases that ran and did not pass
    std::vector<CaseVerdict> cases;  // every case that ran, in order
    std::string caseLabel, input, expected, got, where;  // the first failing case (or the crash's)
    std::string caseHint;        // that case's own hint (Case::hint, translated), or empty
    std::string mistakeId;       // a known mistake matched on every case, or empty
    std::string message;         // compile error, exception text, crash signal, limit, NaN
    std::string nonFinite;       // "NaN", "+inf" or "-inf" when the student returned one where the reference is finite
    std::string limit;           // the limit hit: "time", "cpu", "memory", "file-size", "processes", "output", or empty
    std::string output;          // the first lines the student's code printed (stdout and stderr), capped
    std::string diffImage;       // GLSL: the difference image written for the failing case
};

// The limits a student's check runs under (the parent enforces the wall clock; the others are rlimits).
struct Limits {
    int wallSec = 10;                                   // then the whole process group gets SIGKILL
    unsigned long long memoryBytes = 4ull << 30;        // RLIMIT_AS (the GLSL cases need llvmpipe)
    unsigned long long fileBytes = 16ull << 20;         // RLIMIT_FSIZE
    int processes =
        64;  // in the child's group (counted by the parent), and RLIMIT_NPROC above the user's count (not for root)
    std::size_t outputKept = 64 * 1024;                 // of stdout + stderr; the rest is read and dropped
};

// Runs the checks of `ex` on `impl` in this process (no protection: see runIsolated). For the
// references and the known mistakes only: the student's code always goes through runIsolated.
// `outDir`, when not empty, receives the difference image of a failing image case.
Outcome runChecks(const Exercise& ex, const Impl& impl, std::uint32_t seed, const std::string& outDir = {});

// The student's code in a child process (its own process group, rlimits, stdout/stderr captured
// and capped) that only RUNS the cases and sends back what it observed, framed; this process
// computes the expected behaviours (the reference: in-process for C++, in a separate child that
// never loads the student's code for GLSL), compares, counts and names the mistake. A crash, a
// time-out (the whole group killed with SIGKILL) or a limit hit names the case it happened in;
// output the frames do not account for is "invalid output", never a pass.
// `load` runs in the child (loading student code can crash as well); it may throw LoadError,
// which gives Status::Missing with its message.
Outcome runIsolated(const Exercise& ex, const std::function<Impl()>& load, std::uint32_t seed, const Limits& limits,
                    const std::string& outDir = {});
Outcome runIsolated(const Exercise& ex, const std::function<Impl()>& load, std::uint32_t seed, int timeLimitSec,
                    const std::string& outDir = {});

// A program started with an argument vector (never a shell), stdin from /dev/null, stdout and
// stderr into `logPath` (or /dev/null when empty), killed with its process group after
// `timeoutSec` (0: no limit). Returns its exit status, or -1 when it could not start or was
// killed (`*why` then says so).
int runProgram(const std::vector<std::string>& argv, const std::string& logPath, int timeoutSec,
               std::string* why = nullptr);

// The build cache of a work folder: build/exercises/work-<hash of its absolute canonical path>.
std::string defaultCacheDir(const std::string& workFolder);
// 64-bit FNV-1a, as 16 hex digits: the cache's keys.
std::string hashHex(const std::string& bytes);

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
