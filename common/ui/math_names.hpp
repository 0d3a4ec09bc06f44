// What a person reads for common/math's cases: the names and explanations the panels show
// (marked with N_, translated where shown with i18n::tr). common/math itself holds no UI text;
// its stable keys for --report (math::caseKey) stay there.
#pragma once

#include "math/interpolation.hpp"
#include "math/projections.hpp"
#include "math/transforms.hpp"

namespace ms::ui {

// Chapter 1.2: "homothety" / "anisotropic dilation" / "invalid factors", for labels.
const char* scaleKindName(math::ScaleKind kind);

// Chapter 1.3: a case's short name ("behind the eye") and one sentence that explains it.
const char* caseName(math::ProjectionCase c);
const char* explain(math::ProjectionCase c);

// Chapter 3.3: the reason for a barycentric status, for the demo's panel.
const char* describe(math::BaryStatus status);
// A shading mode's short name ("flat (mean)", "Gouraud", ...), for panels and bench tables.
const char* shadingModeName(math::ShadingMode mode);

}  // namespace ms::ui
