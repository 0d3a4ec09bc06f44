// Every exercise is seen in its demo: the demo, run offscreen on the exercise's
// preset with one of the exercise's named mistakes plugged in (--exercise-impl mistake:ID),
// draws a scene that differs from the one drawn with the reference; and with the reference
// plugged in, the picture is exactly the plain run's. The scene alone is compared (--no-ui: no
// panel). The list of exercises is the checker's own (ms::exercise::all()), so an exercise added
// with its line in the course table is tested here without an edit.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "exercise/exercise.hpp"
#include "image/image.hpp"
#include "math/course.hpp"
#include "process.hpp"
#include "test_config.hpp"

namespace {

// A small picture, one frame: enough for every scene to show its geometry.
ms::image::Image shot(const std::string& demo, const std::vector<std::string>& args, const std::string& png) {
    std::vector<std::string> argv = {std::string(MATHSYNTH_BIN_DIR) + "/" + demo,
                                     "--backend", "egl",
                                     "--size", "320x200",
                                     "--no-ui",
                                     "--time", "0",
                                     "--screenshot", png};
    argv.insert(argv.end(), args.begin(), args.end());
    const ms::test::ProcessResult r = ms::test::runProcess(argv, {}, 60);
    EXPECT_EQ(r.exitCode, 0) << demo << " " << args.back() << ": " << r.err;
    if (r.exitCode != 0) return {};
    return ms::image::readPng(png);
}

long differingPixels(const ms::image::Image& a, const ms::image::Image& b) {
    if (a.width != b.width || a.height != b.height) return -1;
    long n = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2]) ++n;
    return n;
}

std::string preset(const ms::exercise::Exercise& ex) { return ms::math::coursePreset(ex.symbol); }

}  // namespace

TEST(ExerciseViews, EveryExerciseHasAPresetInTheCourseTable) {
    for (const ms::exercise::Exercise* ex : ms::exercise::all()) {
        EXPECT_TRUE(ms::math::hasCourseEntry(ex->symbol))
            << ex->id << ": no line in common/math/course.hpp for " << ex->symbol;
        EXPECT_FALSE(preset(*ex).empty()) << ex->id << ": its course line names no preset";
        EXPECT_FALSE(ex->mistakes.empty()) << ex->id;
    }
}

// One test per exercise (ctest runs them side by side): about three runs of a small picture each.
class ExerciseView : public testing::TestWithParam<std::string> {};

std::vector<std::string> exerciseIds() {
    std::vector<std::string> ids;
    for (const ms::exercise::Exercise* ex : ms::exercise::all()) ids.push_back(ex->id);
    return ids;
}

TEST_P(ExerciseView, AMistakeChangesTheSceneAndTheReferenceChangesNothing) {
    const std::string dir = ms::test::outputDir("render/exercise_views/" + GetParam());
    const ms::exercise::Exercise* ex = ms::exercise::find(GetParam());
    ASSERT_NE(ex, nullptr);
    const std::string id = ex->id, demo = ex->demo, p = preset(*ex);
    SCOPED_TRACE(id + " on " + demo + " --preset " + p);
    const ms::image::Image plain = shot(demo, {"--preset", p}, dir + "/" + id + "-plain.png");
    const ms::image::Image ref =
        shot(demo, {"--exercise", id, "--exercise-impl", "reference"}, dir + "/" + id + "-reference.png");
    ASSERT_GT(plain.width, 0);
    EXPECT_EQ(differingPixels(plain, ref), 0) << "the reference plugged in must draw the plain run's picture: " << dir;
    // The first named mistake that shows (each exercise must have one).
    std::string shown;
    long changed = 0;
    for (const ms::exercise::Mistake& m : ex->mistakes) {
        const ms::image::Image wrong = shot(demo, {"--exercise", id, "--exercise-impl", std::string("mistake:") + m.id},
                                            dir + "/" + id + "-" + m.id + ".png");
        changed = differingPixels(ref, wrong);
        if (changed > 0) {
            shown = m.id;
            break;
        }
    }
    EXPECT_FALSE(shown.empty()) << "no named mistake of " << id << " changes the scene of " << demo << " --preset " << p
                                << " (pictures in " << dir << ")";
    std::printf("%s on %s --preset %s: mistake %s changes %ld px of the scene\n", id.c_str(), demo.c_str(), p.c_str(),
                shown.c_str(), changed);
}

INSTANTIATE_TEST_SUITE_P(Every, ExerciseView, testing::ValuesIn(exerciseIds()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

// Bad input: one line naming what was wrong and what is allowed, exit 2, no picture.
TEST(ExerciseViews, ABadImplementationIsRefusedInOneLine) {
    const std::string bin = std::string(MATHSYNTH_BIN_DIR) + "/transforms";
    const ms::test::ProcessResult unknown = ms::test::runProcess(
        {bin, "--backend", "egl", "--size", "64x64", "--exercise", "compose", "--exercise-impl", "mistake:nope"});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("mistake:nope"), std::string::npos) << unknown.err;
    EXPECT_NE(unknown.err.find("mistake:reversed"), std::string::npos) << unknown.err;  // what is allowed
    EXPECT_EQ(std::count(unknown.err.begin(), unknown.err.end(), '\n'), 1) << unknown.err;
    const ms::test::ProcessResult alone =
        ms::test::runProcess({bin, "--backend", "egl", "--size", "64x64", "--exercise-impl", "reference"});
    EXPECT_EQ(alone.exitCode, 2);
    EXPECT_NE(alone.err.find("--exercise NAME"), std::string::npos) << alone.err;
}
