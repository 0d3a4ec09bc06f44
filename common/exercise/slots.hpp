// The formulas a demo takes through a slot, so that `./run exercise NAME` can put the student's
// function in the reference's place (the demo calls slots().compose(...) where it called
// math::compose(...)). Every slot holds the reference until a Session plugs a student's function in.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/homogeneous.hpp"
#include "math/transforms.hpp"

namespace ms::exercise {

struct Slots {
    math::Cartesian (*toCartesian)(const glm::vec4&, float) = &math::toCartesian;
    glm::mat4 (*compose)(const std::vector<math::Step>&) = &math::compose;
    glm::vec3 (*flatMean)(const glm::vec3&, const glm::vec3&, const glm::vec3&) = nullptr;  // set in slots.cpp
};

// The process's one slot table (a demo runs one exercise at a time).
Slots& slots();
// Puts `fn` in the slot of the exercise function `symbol` ("compose"); false when no demo
// call site goes through that function (the exercise is then checked, not shown).
bool plug(const std::string& symbol, const void* fn);
bool hasSlot(const std::string& symbol);
// Every slot back to its reference.
void unplugAll();

}  // namespace ms::exercise
