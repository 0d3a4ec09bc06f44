// Every shader file of the project compiled as GLSL ES 3.00 in the browser (the web build's
// test, web/tests or the page's ?check): each stage on its own, then each NAME.vert with its
// NAME.frag linked, with the same loader (and the same rewrite) the chapters use.
#pragma once

#include <string>

#include "core/json.hpp"

namespace ms::web {

// {"renderer", "compiled": N, "linked": M, "failed": [{file, error}]} on a context made on `selector`.
json::Value checkAllShaders(const std::string& selector);

}  // namespace ms::web
