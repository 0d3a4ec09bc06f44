#include "app/transitions.hpp"

#include <algorithm>
#include <cmath>

namespace ms {

float easeInOut(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

namespace {
// The signed difference b - a of two angles in degrees, in [-180, 180]: the short way
// (for a half turn, either way is as short: the straight one).
float shortestDeltaDeg(float a, float b) {
    if (std::abs(b - a) <= 180.0f) return b - a;
    float d = std::fmod(b - a, 360.0f);
    if (d >= 180.0f) d -= 360.0f;
    if (d < -180.0f) d += 360.0f;
    return d;
}

bool continuous(ParamType t) {
    return t == ParamType::Float || t == ParamType::Color || t == ParamType::Vec3 || t == ParamType::Vec4;
}
}  // namespace

glm::vec4 interpolateParam(const Param& param, const glm::vec4& from, const glm::vec4& to, float s) {
    if (!continuous(param.type())) return s < 1.0f ? from : to;
    glm::vec4 v = to;
    for (int i = 0; i < param.componentCount(); ++i) {
        if (param.isPeriodicAngle()) {
            // Two values one whole turn apart are the same direction; between them the
            // straight way is the only one that shows a change.
            float d = shortestDeltaDeg(from[i], to[i]);
            if (d == 0.0f) d = to[i] - from[i];
            float a = from[i] + s * d;
            if (a > param.maxValue()) a -= 360.0f;
            if (a < param.minValue()) a += 360.0f;
            v[i] = a;
        } else {
            v[i] = from[i] + s * (to[i] - from[i]);
        }
    }
    return v;
}

Transitions::Snapshot Transitions::snapshot(const Params& params) {
    Snapshot s;
    for (const auto& p : params.all()) s.push_back(p->components());
    return s;
}

int Transitions::start(Params& params, const Snapshot& before, bool animate) {
    moves_.clear();
    for (Param* p : changed_) p->setHighlight(0.0f);
    changed_.clear();
    elapsed_ = 0.0f;
    const auto& all = params.all();
    for (size_t i = 0; i < all.size() && i < before.size(); ++i) {
        Param& p = *all[i];
        const glm::vec4 to = p.components();
        if (to == before[i]) continue;
        changed_.push_back(&p);
        p.setHighlight(1.0f);
        if (!animate || !continuous(p.type())) continue;
        p.setComponents(before[i]);
        moves_.push_back({&p, before[i], to, p.components()});
    }
    highlightLeft_ = changed_.empty() ? 0.0f : kHighlight;
    return int(changed_.size());
}

void Transitions::advance(float dt) {
    highlightLeft_ = std::max(0.0f, highlightLeft_ - dt);
    for (Param* p : changed_) p->setHighlight(highlightLeft_ / kHighlight);
    if (moves_.empty()) return;
    elapsed_ += dt;
    const float t = elapsed_ / kDuration;
    const float s = easeInOut(t);
    for (auto it = moves_.begin(); it != moves_.end();) {
        // A widget dragged (or the demo writing the value) during the step takes it over.
        if (it->param->components() != it->written) {
            it = moves_.erase(it);
            continue;
        }
        if (t >= 1.0f) it->param->setComponents(it->to);  // exactly the preset's value
        else it->param->setComponents(interpolateParam(*it->param, it->from, it->to, s));
        it->written = it->param->components();
        ++it;
    }
    if (t >= 1.0f) moves_.clear();
}

float Transitions::highlight(const Param& param) const {
    if (highlightLeft_ <= 0.0f || std::find(changed_.begin(), changed_.end(), &param) == changed_.end()) return 0.0f;
    return highlightLeft_ / kHighlight;
}


}  // namespace ms
