// Preset steps (app/transitions): the eased curve, angles the short way, discrete values
// at once, and the exact end state. Expected values come from the formulas themselves:
// smoothstep s(t) = 3t² − 2t³, and the short way between two angles.
#include <gtest/gtest.h>

#include "app/params.hpp"
#include "app/transitions.hpp"

namespace {

struct Rig {
    float yawDeg = 0.0f, fovyDeg = 60.0f, turnDeg = 0.0f, k = 1.0f;
    glm::vec3 euler{0.0f}, color{0.0f};
    bool show = false;
    int view = 0, count = 1;
    ms::Params p;
    Rig() {
        p.addFloat("yaw", &yawDeg, 0.0f, -180.0f, 180.0f).unit("°");
        p.addFloat("fovy", &fovyDeg, 60.0f, 1.0f, 170.0f).unit("°");
        p.addFloat("turn", &turnDeg, 0.0f, -720.0f, 720.0f).unit("°").turn();
        p.addFloat("k", &k, 1.0f, -3.0f, 3.0f);
        p.addVec3("euler", &euler, glm::vec3(0.0f), -360.0f, 360.0f).unit("°");
        p.addColor("color", &color, glm::vec3(0.0f));
        p.addBool("show", &show, false);
        p.addEnum("view", &view, {"a", "b"}, 0);
        p.addInt("count", &count, 1, 1, 8);
    }
};

float smoothstep(float t) { return t * t * (3.0f - 2.0f * t); }

}  // namespace

TEST(Transitions, EaseStartsAndStopsGently) {
    EXPECT_FLOAT_EQ(ms::easeInOut(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(ms::easeInOut(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(ms::easeInOut(0.5f), 0.5f);
    EXPECT_FLOAT_EQ(ms::easeInOut(0.25f), 0.15625f);  // 3/16 − 2/64
    EXPECT_LT(ms::easeInOut(0.05f), 0.05f);           // slower than linear at the start...
    EXPECT_GT(ms::easeInOut(0.95f), 0.95f);           // ...and at the end
    EXPECT_FLOAT_EQ(ms::easeInOut(-1.0f), 0.0f);
    EXPECT_FLOAT_EQ(ms::easeInOut(2.0f), 1.0f);
}

TEST(Transitions, KnowsWhichParametersAreAngles) {
    Rig r;
    EXPECT_TRUE(r.p.get("yaw").isPeriodicAngle());
    EXPECT_TRUE(r.p.get("euler").isPeriodicAngle());
    EXPECT_TRUE(r.p.get("fovy").isAngle());
    EXPECT_FALSE(r.p.get("fovy").isPeriodicAngle());  // a range under one turn has one way only
    EXPECT_FALSE(r.p.get("turn").isPeriodicAngle());  // an amount of turning
    EXPECT_FALSE(r.p.get("k").isAngle());
}

TEST(Transitions, AnglesGoTheShortWayRound) {
    Rig r;
    const ms::Param& yaw = r.p.get("yaw");
    // 170° → −170° is 20° through ±180°, not 340° through 0°.
    EXPECT_NEAR(std::abs(ms::interpolateParam(yaw, glm::vec4(170.0f), glm::vec4(-170.0f), 0.5f).x), 180.0f, 1e-4f);
    EXPECT_NEAR(ms::interpolateParam(yaw, glm::vec4(170.0f), glm::vec4(-170.0f), 0.25f).x, 175.0f, 1e-4f);
    EXPECT_NEAR(ms::interpolateParam(yaw, glm::vec4(170.0f), glm::vec4(-170.0f), 0.75f).x, -175.0f, 1e-4f);
    EXPECT_NEAR(ms::interpolateParam(yaw, glm::vec4(-90.0f), glm::vec4(90.0f), 0.5f).x, 0.0f,
                1e-4f);  // a half turn: either way, not wrapped
    // Component-wise, each component its own short way.
    const glm::vec4 e = ms::interpolateParam(r.p.get("euler"), glm::vec4(350.0f, 0.0f, -60.0f, 0.0f),
                                             glm::vec4(10.0f, 90.0f, 80.0f, 0.0f), 0.5f);
    EXPECT_NEAR(e.x, 360.0f, 1e-4f);  // 350 → 370 ≡ 10: through 360
    EXPECT_NEAR(e.y, 45.0f, 1e-4f);
    EXPECT_NEAR(e.z, 10.0f, 1e-4f);
    // An amount of turning and a bounded angle go straight.
    EXPECT_NEAR(ms::interpolateParam(r.p.get("turn"), glm::vec4(0.0f), glm::vec4(270.0f), 0.5f).x, 135.0f, 1e-4f);
    EXPECT_NEAR(ms::interpolateParam(r.p.get("turn"), glm::vec4(0.0f), glm::vec4(360.0f), 0.5f).x, 180.0f, 1e-4f);
    EXPECT_NEAR(ms::interpolateParam(r.p.get("fovy"), glm::vec4(10.0f), glm::vec4(170.0f), 0.5f).x, 90.0f, 1e-4f);
}

TEST(Transitions, StepAnimatesContinuousValuesAndSwitchesTheRest) {
    Rig r;
    const auto before = ms::Transitions::snapshot(r.p);
    // The preset's end state.
    r.yawDeg = 170.0f;
    r.k = -2.0f;
    r.color = {1.0f, 0.5f, 0.0f};
    r.show = true;
    r.view = 1;
    r.count = 5;
    ms::Transitions t;
    EXPECT_EQ(t.start(r.p, before, true), 6);
    EXPECT_TRUE(t.moving());
    // Back at the start for the continuous ones; the discrete ones already switched.
    EXPECT_FLOAT_EQ(r.yawDeg, 0.0f);
    EXPECT_FLOAT_EQ(r.k, 1.0f);
    EXPECT_TRUE(r.show);
    EXPECT_EQ(r.view, 1);
    EXPECT_EQ(r.count, 5);
    // A quarter of the way in time: s(1/4) of the way in value.
    t.advance(ms::Transitions::kDuration * 0.25f);
    const float s = smoothstep(0.25f);
    EXPECT_NEAR(r.yawDeg, 170.0f * s, 1e-3f);
    EXPECT_NEAR(r.k, 1.0f + (-3.0f) * s, 1e-4f);
    EXPECT_NEAR(r.color.y, 0.5f * s, 1e-5f);
    EXPECT_GT(t.highlight(r.p.get("k")), 0.0f);
    EXPECT_EQ(t.highlight(r.p.get("fovy")), 0.0f);  // did not change
    // The widgets draw the same tint wherever a demo draws them.
    EXPECT_FLOAT_EQ(r.p.get("k").highlight(), t.highlight(r.p.get("k")));
    EXPECT_EQ(r.p.get("fovy").highlight(), 0.0f);
    // The end: exactly the preset's values, and nothing moves any more.
    t.advance(ms::Transitions::kDuration);
    EXPECT_FALSE(t.moving());
    EXPECT_EQ(r.yawDeg, 170.0f);
    EXPECT_EQ(r.k, -2.0f);
    EXPECT_EQ(r.color, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_TRUE(t.animating());  // the highlight still fades
    t.advance(ms::Transitions::kHighlight);
    EXPECT_FALSE(t.animating());
    EXPECT_EQ(r.p.get("k").highlight(), 0.0f);
}

TEST(Transitions, InstantWhenOff) {
    Rig r;
    const auto before = ms::Transitions::snapshot(r.p);
    r.k = 2.5f;
    ms::Transitions t;
    EXPECT_EQ(t.start(r.p, before, false), 1);
    EXPECT_FALSE(t.moving());
    EXPECT_EQ(r.k, 2.5f);
    EXPECT_GT(t.highlight(r.p.get("k")), 0.0f);  // still shown as changed
}

TEST(Transitions, DraggingAWidgetTakesTheValueOver) {
    Rig r;
    const auto before = ms::Transitions::snapshot(r.p);
    r.k = 3.0f;
    ms::Transitions t;
    t.start(r.p, before, true);
    t.advance(0.1f);
    r.k = -1.0f;  // the user's slider
    t.advance(0.1f);
    EXPECT_EQ(r.k, -1.0f);
    EXPECT_FALSE(t.moving());
}
