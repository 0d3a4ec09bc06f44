// Helpers for writing an exercise's check (exercises/checks/*.cpp): inputs from a seed, the
// behaviours that compare what a result does, and the text a student reads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "exercise/exercise.hpp"

namespace ms::exercise {

// A function pointer in an Impl, and back.
template <class F>
Impl cpp(F* f) { return Impl{reinterpret_cast<const void*>(f), {}}; }
template <class F>
F* fnOf(const Impl& impl) { return reinterpret_cast<F*>(const_cast<void*>(impl.fn)); }

// A small, portable generator (xorshift32): the same inputs on every machine for one seed.
struct Rng {
    std::uint32_t state;
    explicit Rng(std::uint32_t seed) : state(seed ? seed : 1u) {}
    std::uint32_t next() {
        state ^= state << 13; state ^= state >> 17; state ^= state << 5;
        return state;
    }
    float uniform(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(next() >> 8) / 16777216.0f; }
    // A number with few digits (a student can retype it): `decimals` after the point.
    float nice(float lo, float hi, int decimals = 2);
    glm::vec3 vec3(float lo, float hi) { return {nice(lo, hi), nice(lo, hi), nice(lo, hi)}; }
    glm::vec3 unit();  // a random unit vector
};

std::string fmt(float v);
std::string fmt(const glm::vec3& v);
std::string fmt(const glm::vec4& v);
std::string fmt(const glm::quat& q);  // "w + x.i + y.j + z.k" as (w, x, y, z)
std::string fmtRows(const glm::mat4& m);  // rows, as the slides print them
std::string fmtRows(const glm::mat3& m);

// What a 4x4 matrix does: M·p for a fixed set of points (and, with `divide`, each image after
// the division by w; points whose w is 0 are then skipped). Text: the matrix's rows.
Behaviour matrixActing(const glm::mat4& m, bool divide);
// What a 3x3 rotation does to a fixed set of vectors, plus RᵀR − I and det R − 1 (both 0 for a rotation).
Behaviour rotationActing(const glm::mat3& r);
// A rotation quaternion, compared through what it does (Q and −Q alike): its matrix applied to vectors.
Behaviour quatActing(const glm::quat& q);
Behaviour values(std::vector<float> v, std::string text);
Behaviour vecBehaviour(const glm::vec3& v);

}  // namespace ms::exercise
