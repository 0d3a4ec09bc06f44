// Chapter 1.1: homogeneous coordinates against the slides' examples and GLM.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "math/homogeneous.hpp"
#include "math/rows.hpp"

using namespace ms::math;

TEST(Homogeneous, SlideExamples) {
    // (1, 2, 3)_3 ≡ (1, 2, 3, 1)_4
    EXPECT_EQ(toHomogeneous({1, 2, 3}), glm::vec4(1, 2, 3, 1));
    // (2, 4, 6, 2)_4 ≡ (1, 2, 3, 1)_4, with k = 2
    float k = 0;
    EXPECT_TRUE(homogeneousEqual({2, 4, 6, 2}, {1, 2, 3, 1}, 1e-6f, &k));
    EXPECT_FLOAT_EQ(k, 2.0f);
    // (2, 4, 6, 2)_4 ≡ (1, 2, 3)_3
    const Cartesian c = toCartesian({2, 4, 6, 2});
    EXPECT_FALSE(c.atInfinity);
    EXPECT_EQ(c.point, glm::vec3(1, 2, 3));
}

TEST(Homogeneous, EqualityNeedsOneCommonFactor) {
    EXPECT_FALSE(homogeneousEqual({2, 4, 6, 1}, {1, 2, 3, 1}));
    EXPECT_TRUE(homogeneousEqual({-1, -2, -3, -1}, {1, 2, 3, 1}));
    EXPECT_FALSE(homogeneousEqual({0, 0, 0, 0}, {1, 2, 3, 1}));
    EXPECT_FALSE(homogeneousEqual({1, 2, 3, 1}, {0, 0, 0, 0}));
}

TEST(Homogeneous, PointAtInfinityIsADirection) {
    const Cartesian c = toCartesian({3, 0, 4, 0});
    EXPECT_TRUE(c.atInfinity);
    EXPECT_NEAR(c.direction.x, 0.6f, 1e-6f);
    EXPECT_NEAR(c.direction.z, 0.8f, 1e-6f);
    EXPECT_FALSE(std::isnan(c.point.x));
    const Cartesian zero = toCartesian({0, 0, 0, 0});
    EXPECT_TRUE(zero.atInfinity);
    EXPECT_EQ(zero.direction, glm::vec3(0));
}

TEST(Homogeneous, NormalizedPointRunsOffAsWGoesToZero) {
    // As w -> 0+, (x/w, y/w, z/w) grows along (x, y, z).
    float last = 0;
    for (float w : {1.0f, 0.5f, 0.1f, 0.01f, 0.001f}) {
        const Cartesian c = toCartesian({1, 2, 2, w});
        const float len = glm::length(c.point);
        EXPECT_GT(len, last);
        EXPECT_NEAR(glm::dot(c.point / len, glm::vec3(1, 2, 2) / 3.0f), 1.0f, 1e-5f);
        last = len;
    }
}

TEST(Homogeneous, SumAndScalarProduct) {
    EXPECT_EQ(add({1, 2, 3, 1}, {3, 2, 1, 1}), glm::vec4(4, 4, 4, 2));
    EXPECT_EQ(scale(2, {1, 2, 3, 1}), glm::vec4(2, 4, 6, 2));
    // The sum of two representatives depends on their w: a weighted average.
    const glm::vec3 a(0, 0, 0), b(4, 0, 0);
    const Cartesian s1 = toCartesian(add({a, 1}, {b, 1}));
    EXPECT_EQ(s1.point, glm::vec3(2, 0, 0));  // midpoint
    const Cartesian s2 = toCartesian(add(scale(3, {a, 1}), {b, 1}));
    EXPECT_EQ(s2.point, glm::vec3(1, 0, 0));  // (3·a + 1·b) / 4
}

TEST(Homogeneous, ApplyMatchesGlmProduct) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-5, 5);
    for (int n = 0; n < 1000; ++n) {
        glm::mat4 t;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) t[c][r] = u(rng);
        const glm::vec4 p(u(rng), u(rng), u(rng), u(rng));
        const glm::vec4 expected = t * p;
        const glm::vec4 got = apply(t, p);
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], expected[i], 1e-4f);
    }
}

TEST(Homogeneous, TranslationMovesPointsNotDirections) {
    const glm::mat4 t = mat4FromRows(1, 0, 0, 2,  //
                                     0, 1, 0, 3,  //
                                     0, 0, 1, 4,  //
                                     0, 0, 0, 1);
    EXPECT_EQ(t, glm::translate(glm::mat4(1), glm::vec3(2, 3, 4)));
    EXPECT_EQ(apply(t, {1, 1, 1, 1}), glm::vec4(3, 4, 5, 1));
    EXPECT_EQ(apply(t, {1, 1, 1, 0}), glm::vec4(1, 1, 1, 0));
}

TEST(Homogeneous, RowsHelperReadsLikeTheSlide) {
    const glm::mat4 m = mat4FromRows(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(at(m, r, c), float(4 * r + c));
}
