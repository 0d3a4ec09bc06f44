#include "exercise/slots.hpp"

#include <exception>

#include "math/interpolation.hpp"

namespace ms::exercise {

namespace {

// The student's functions behind the slots: called through a guard, so that an exception (a
// TODO() left in a helper, a throw) draws the reference instead of ending the demo.
struct Student {
    decltype(Slots::toCartesian) toCartesian = nullptr;
    decltype(Slots::compose) compose = nullptr;
    decltype(Slots::flatMean) flatMean = nullptr;
};
Student& student() {
    static Student s;  // with slots(): the one table of this process
    return s;
}

template <class F, class... Args>
auto guarded(F mine, F reference, const Args&... args) {
    try {
        return mine(args...);
    } catch (const std::exception&) {
        return reference(args...);
    }
}
math::Cartesian toCartesianSlot(const glm::vec4& a, float eps) { return guarded(student().toCartesian, &math::toCartesian, a, eps); }
glm::mat4 composeSlot(const std::vector<math::Step>& s) { return guarded(student().compose, &math::compose, s); }
glm::vec3 flatMeanSlot(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return guarded(student().flatMean, &math::flatMean, a, b, c);
}

Slots referenceSlots() {
    Slots s;
    s.flatMean = &math::flatMean;
    return s;
}

}  // namespace

Slots& slots() {
    static Slots table = referenceSlots();  // the one table: the demo's call sites and the Session share it
    return table;
}

bool plug(const std::string& symbol, const void* fn) {
    Slots& s = slots();
    Student& m = student();
    if (symbol == "toCartesian") {
        m.toCartesian = reinterpret_cast<decltype(m.toCartesian)>(const_cast<void*>(fn));
        s.toCartesian = &toCartesianSlot;
    } else if (symbol == "compose") {
        m.compose = reinterpret_cast<decltype(m.compose)>(const_cast<void*>(fn));
        s.compose = &composeSlot;
    } else if (symbol == "flatMean") {
        m.flatMean = reinterpret_cast<decltype(m.flatMean)>(const_cast<void*>(fn));
        s.flatMean = &flatMeanSlot;
    } else {
        return false;
    }
    return true;
}

bool hasSlot(const std::string& symbol) { return symbol == "toCartesian" || symbol == "compose" || symbol == "flatMean"; }

void unplugAll() { slots() = referenceSlots(); }

}  // namespace ms::exercise
