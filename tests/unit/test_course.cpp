// The course table (common/math/course.hpp): each entry starts at its reference, takes a plugged
// function by its exercise symbol, falls back to the reference when that function throws, and
// goes back to the reference on unplug. The expected values are written out from the slides
// (rows of the matrices), not taken from the table.
#include <gtest/gtest.h>

#include <stdexcept>

#include <glm/glm.hpp>

#include "math/course.hpp"

namespace {

namespace mm = ms::math;

glm::mat4 wrongTranslation(const glm::vec3& t) { return glm::transpose(mm::translation(t)); }  // t in the last row
glm::mat4 throwingTranslation(const glm::vec3&) { throw std::runtime_error("TODO() left in a helper"); }
glm::mat4 transposedRotationK(float a) { return glm::transpose(mm::rotationK(a)); }

struct Unplug {
    ~Unplug() { mm::unplugCourse(); }
};

TEST(Course, EntriesStartAtTheReference) {
    Unplug u;
    // Slide "Les translations": t in the last column (GLM: m[3]).
    const glm::mat4 m = mm::course().translation({1.0f, 2.0f, 3.0f});
    EXPECT_EQ(m[3], glm::vec4(1.0f, 2.0f, 3.0f, 1.0f));
    EXPECT_FALSE(mm::course().translation.plugged());
}

TEST(Course, PlugBySymbolReplacesTheFunctionEverywhereTheTableIsUsed) {
    Unplug u;
    ASSERT_TRUE(mm::plugCourse("translation", reinterpret_cast<const void*>(&wrongTranslation)));
    EXPECT_TRUE(mm::course().translation.plugged());
    const glm::mat4 m = mm::course().translation({1.0f, 2.0f, 3.0f});
    EXPECT_EQ(m[3], glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));  // the mistake: t in the last row
    // compose's reference builds each step through the table: the mistake shows there too.
    const glm::mat4 c = mm::course().compose({mm::translationStep({1.0f, 2.0f, 3.0f})});
    EXPECT_EQ(c[3], glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    mm::unplugCourse();
    EXPECT_EQ(mm::course().compose({mm::translationStep({1.0f, 2.0f, 3.0f})})[3], glm::vec4(1.0f, 2.0f, 3.0f, 1.0f));
}

TEST(Course, AThrowingFunctionGivesTheReference) {
    Unplug u;
    ASSERT_TRUE(mm::plugCourse("translation", reinterpret_cast<const void*>(&throwingTranslation)));
    EXPECT_EQ(mm::course().translation({4.0f, 5.0f, 6.0f})[3], glm::vec4(4.0f, 5.0f, 6.0f, 1.0f));
}

TEST(Course, RotationsInTheStepsComeFromTheTable) {
    Unplug u;
    ASSERT_TRUE(mm::plugCourse("rotationK", reinterpret_cast<const void*>(&transposedRotationK)));
    // R_k(90°) sends i to j; the transposed one sends i to −j.
    const glm::vec4 i = mm::stepMatrixInCourse(mm::rotationStep(mm::Axis::K, 90.0f)) * glm::vec4(1, 0, 0, 0);
    EXPECT_NEAR(i.y, -1.0f, 1e-6f);
}

TEST(Course, UnknownSymbolsAreRefused) {
    Unplug u;
    EXPECT_FALSE(mm::plugCourse("noSuchFunction", reinterpret_cast<const void*>(&wrongTranslation)));
    EXPECT_FALSE(mm::hasCourseEntry("noSuchFunction"));
    EXPECT_TRUE(mm::hasCourseEntry("gouraudColor"));  // a shader line
    EXPECT_EQ(mm::coursePreset("noSuchFunction"), "");
}

}  // namespace
