// Checks of chapter 1.3's exercises: the slide's perspective and orthographic matrices, compared
// through the images of points after the division by w (so k·M, the same projection, passes).
#include "core/language.hpp"
#include "exercise/checks.hpp"
#include "math/projections.hpp"
#include "math/rows.hpp"

namespace ms::exercise {
namespace {

using FocalToMat = glm::mat4(float);
glm::mat4 refPerspective(float f) { return math::seedPerspective(f).matrix; }
glm::mat4 refOrthographic(float f) { return math::seedOrthographic(f).matrix; }

// ---- the known mistakes, once each
glm::mat4 perspectiveTransposed(float f) {
    return glm::transpose(math::seedPerspective(f).matrix);
}  // 1/f in the last column
glm::mat4 perspectiveF(float f) {  // f where 1/f belongs
    return math::mat4FromRows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, f, 0);
}
glm::mat4 perspectiveLastCell(float f) {  // 1/f in the bottom-right cell: w = z/f + ... no, w = 1/f
    return math::mat4FromRows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 / f);
}
glm::mat4 orthographicScaleZ(float f) {  // f in the (3, 3) cell: z scaled, not set to f
    return math::mat4FromRows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, f, 0, 0, 0, 0, 1);
}
glm::mat4 orthographicTransposed(float f) { return glm::transpose(math::seedOrthographic(f).matrix); }

std::vector<Case> focalCases(const char* fn, std::uint32_t seed) {
    Rng rng(seed);
    std::vector<float> fs = {1.0f, 2.0f, 0.5f, -1.0f, 0.001f};
    for (int i = 0; i < 4; ++i) fs.push_back(rng.nice(0.2f, 5.0f));
    std::vector<Case> cases;
    for (float f : fs)
        cases.push_back({std::string(fn) + "(f = " + fmt(f) + ")", "f = " + fmt(f),
                         [f](const Impl& impl) { return matrixActing(fnOf<FocalToMat>(impl)(f), true); }});
    return cases;
}

}  // namespace

const Exercise& perspectiveExercise() {
    static const Exercise ex{
        "perspective",
        "03_projections",
        Kind::Cpp,
        "seedPerspective",
        N_("The perspective matrix of the slide"),
        N_("the projection as a matrix: w = z/f, and the division by w that makes parallel lines meet"),
        "projections",
        {N_("The matrix alone does not project: it makes w = z/f, and the division by w gives (f·x/z, f·y/z, f)."),
         N_("In the projections demo, change f and look at the last row of the matrix."),
         N_("mat4FromRows(1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 1/f, 0).")},
        cpp<FocalToMat>(&refPerspective),
        {{"transposed", N_("1/f in the wrong cell: the last column instead of the last row (transposed)"),
          N_("w must depend on z: the 1/f goes in row 4, column 3 (GLM: m[2][3])."),
          cpp<FocalToMat>(&perspectiveTransposed)},
         {"f-not-inverse", N_("f instead of 1/f"),
          N_("The slide's cell is 1/f: w = z/f, so that the point at z = f keeps its place."),
          cpp<FocalToMat>(&perspectiveF)},
         {"last-cell", N_("1/f in the bottom-right cell (w does not depend on z)"),
          N_("The bottom-right cell is 0: w is z/f, not a constant."), cpp<FocalToMat>(&perspectiveLastCell)}},
        [](std::uint32_t seed) { return focalCases("seedPerspective", seed); }};
    return ex;
}

const Exercise& orthographicExercise() {
    static const Exercise ex{
        "orthographic",
        "03_projections",
        Kind::Cpp,
        "seedOrthographic",
        N_("The orthographic matrix of the slide"),
        N_("a projection that sends every point onto z = f, with no division that changes anything"),
        "projections",
        {N_("Every point lands on the plane z = f: the third row must ignore z and give f (times w = 1)."),
         N_("In the projections demo, blend to orthographic: parallel lines stay parallel."),
         N_("mat4FromRows(1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0, f,  0, 0, 0, 1).")},
        cpp<FocalToMat>(&refOrthographic),
        {{"scale-z", N_("f on the diagonal: z multiplied by f instead of replaced by f"),
          N_("The third row is (0, 0, 0, f): z is dropped and f comes from w = 1."),
          cpp<FocalToMat>(&orthographicScaleZ)},
         {"transposed", N_("f in the last row instead of the last column (transposed)"),
          N_("GLM's m[c][r] is column c: the f goes in m[3][2]."), cpp<FocalToMat>(&orthographicTransposed)}},
        [](std::uint32_t seed) { return focalCases("seedOrthographic", seed); }};
    return ex;
}

}  // namespace ms::exercise
