// Steps the eye can follow: going to a preset animates the numeric parameters that
// change, over kDuration seconds on an eased curve, instead of making the picture jump.
//   - floats, vectors and colours component-wise; periodic angles (Param::isPeriodicAngle)
//     the short way round, wrapped back into their range;
//   - booleans, enums and integers (counts: lights, subdivisions) switch at once;
//   - the last frame writes the preset's exact values, so a step ends in the very state
//     that --preset gives (goldens and screenshots do not depend on the transition).
// The panel highlights the parameters that changed for kHighlight seconds. The App turns
// transitions off offscreen, with a fixed clock (--time) and with --no-transitions.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "app/params.hpp"

namespace ms {

// 0 → 0, 1 → 1, flat at both ends (smoothstep): the motion starts and stops gently.
float easeInOut(float t);

// The value of `param`'s kind between `from` (s = 0) and `to` (s = 1), as a transition
// draws it (component-wise; periodic angles the short way, wrapped into [min, max]).
glm::vec4 interpolateParam(const Param& param, const glm::vec4& from, const glm::vec4& to, float s);

class Transitions {
public:
    static constexpr float kDuration = 0.6f;   // seconds: long enough to follow, short enough not to wait
    static constexpr float kHighlight = 1.5f;  // seconds the panel marks what changed

    // Every parameter's value, in declaration order: taken before a preset is applied.
    using Snapshot = std::vector<glm::vec4>;
    static Snapshot snapshot(const Params& params);

    // Called after the preset's values were applied (they are the end state). With
    // `animate`, the continuous parameters that changed are put back at their `before`
    // values and move from there; without, the step stays instant. Either way the
    // changed parameters are highlighted. Returns how many parameters changed.
    int start(Params& params, const Snapshot& before, bool animate);
    // Moves the running transition on by dt seconds and writes the values.
    void advance(float dt);

    bool moving() const { return !moves_.empty(); }
    // Something to draw: a transition moving or a highlight fading.
    bool animating() const { return moving() || highlightLeft_ > 0.0f; }
    // 1 just after the step, fading to 0; 0 for a parameter that did not change. The
    // same value is handed to each changed Param (Param::setHighlight) for its widget.
    float highlight(const Param& param) const;

private:
    struct Move {
        Param* param;
        glm::vec4 from, to, written;
    };
    std::vector<Move> moves_;
    std::vector<Param*> changed_;
    float elapsed_ = 0.0f, highlightLeft_ = 0.0f;
};

}  // namespace ms
