#include "ui/math_names.hpp"

#include "core/language.hpp"  // N_: marked for translation, translated where shown (i18n::tr)

namespace ms::ui {

// ---- Chapter 1.2: transformations ------------------------------------------------------------

const char* scaleKindName(math::ScaleKind kind) {
    switch (kind) {
        case math::ScaleKind::Homothety: return N_("homothety");
        case math::ScaleKind::AnisotropicDilation: return N_("anisotropic dilation");
        case math::ScaleKind::Invalid: break;
    }
    return N_("invalid factors");
}

// ---- Chapter 1.3: projections ----------------------------------------------------------------

const char* caseName(math::ProjectionCase c) {
    switch (c) {
        case math::ProjectionCase::Ok: return N_("ok");
        case math::ProjectionCase::BehindEye: return N_("behind the eye");
        case math::ProjectionCase::OnEyePlane: return N_("on the eye plane");
        case math::ProjectionCase::ParallelToImage: return N_("parallel to the image");
        case math::ProjectionCase::FocalTooSmall: return N_("f → 0");
        case math::ProjectionCase::FocalNegative: return N_("f < 0");
        case math::ProjectionCase::NearNotBeforeFar: return N_("near ≥ far");
        case math::ProjectionCase::NearNotPositive: return N_("near ≤ 0");
        case math::ProjectionCase::BadFieldOfView: return N_("bad field of view");
        case math::ProjectionCase::EmptyWindow: return N_("empty window");
        case math::ProjectionCase::InvalidInput: return N_("invalid input");
    }
    return N_("unknown");
}

const char* explain(math::ProjectionCase c) {
    switch (c) {
        case math::ProjectionCase::Ok: return N_("In front of the eye: divided by w > 0.");
        case math::ProjectionCase::BehindEye:
            return N_("w < 0: the point is behind the eye. Dividing by w flips its image through "
                   "the eye, so it is not drawn (OpenGL clips it).");
        case math::ProjectionCase::OnEyePlane:
            return N_("w = 0: the point lies on the eye's plane. Its ray never meets the image "
                   "plane: no division, the image is a point at infinity.");
        case math::ProjectionCase::ParallelToImage:
            return N_("w = 0 for their direction: these lines are parallel to the image plane, or the "
                   "projection is orthographic. Their images stay parallel: no vanishing point.");
        case math::ProjectionCase::FocalTooSmall:
            return N_("f → 0: the image plane passes through the eye, 1/f is undefined and every "
                   "image shrinks onto the eye. Shown as f·M, the same projection up to a factor (A ≡ k·A).");
        case math::ProjectionCase::FocalNegative:
            return N_("f < 0: the image plane is behind the eye. The scene in front gets w < 0 "
                   "and its image comes out upside down, as in a camera obscura.");
        case math::ProjectionCase::NearNotBeforeFar:
            return N_("near ≥ far: there is no depth range between the two planes, so the "
                   "matrix is not built.");
        case math::ProjectionCase::NearNotPositive:
            return N_("near ≤ 0: the near plane must be in front of the eye for a perspective "
                   "(its depth divides by the distance).");
        case math::ProjectionCase::BadFieldOfView:
            return N_("The field of view must lie strictly between 0 and 180 degrees.");
        case math::ProjectionCase::EmptyWindow:
            return N_("The picture window has no width or no height (left = right, bottom = top "
                   "or aspect ≤ 0).");
        case math::ProjectionCase::InvalidInput: return N_("A value is NaN or infinite: nothing computed.");
    }
    return N_("Unknown case.");
}

// ---- Chapter 3.3: interpolation --------------------------------------------------------------

const char* describe(math::BaryStatus status) {
    switch (status) {
        case math::BaryStatus::Ok: return N_("ok");
        case math::BaryStatus::DegenerateTriangle: return N_("degenerate triangle (zero area): lambda set to 1/3 each");
        case math::BaryStatus::VertexBehindEye:
            return N_("a vertex has w <= 0 (behind the eye): no perspective correction");
    }
    return N_("unknown");
}

const char* shadingModeName(math::ShadingMode mode) {
    switch (mode) {
        case math::ShadingMode::FlatMean: return N_("flat (mean)");
        case math::ShadingMode::Gouraud: return N_("Gouraud");
        case math::ShadingMode::Phong: return N_("Phong");
        case math::ShadingMode::FlatProvoking: return N_("flat (provoking vertex)");
        case math::ShadingMode::FlatFaceNormal: return N_("flat (face normal)");
    }
    return N_("unknown");
}

}  // namespace ms::ui
