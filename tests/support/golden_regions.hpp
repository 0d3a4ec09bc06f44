// The golden policy across renderers and ImGui versions (docs/testing.md, "Goldens on another
// release"): a screenshot is two regions, the 3D scene and the UI panel on its left. The
// scene is always compared; the panel's text layout belongs to the ImGui version,
// so it is compared strictly only where that version matches the golden's
// RENDERER.txt, and otherwise by what does not depend on it. Every comparison
// goes through ms::image::compare, the suite's one pixel rule, on sub-images.
#pragma once

#include <map>
#include <string>

#include "image/image.hpp"

namespace ms::test {

struct Region {
    int x = 0, y = 0, w = 0, h = 0;
};

// The pixels of `r` as an image of their own (r must lie inside `img`).
image::Image crop(const image::Image& img, Region r);

// "key: value" lines of a golden folder's RENDERER.txt ('#' lines are comments); empty if absent.
std::map<std::string, std::string> readRendererFile(const std::string& path);

// One golden comparison, region by region, with the lines it prints and its verdict.
struct GoldenVerdict {
    bool pass = false;
    std::string report;       // printed by the test whether it passes or not
    std::string failure;      // why it failed (empty when it passed)
    image::CompareResult whole;  // the whole image (for the failure report's images)
};

// `actualMeta` is the actual screenshot's PNG text (imgui, panel_width_px, gl_renderer);
// `renderer` the golden folder's RENDERER.txt.
GoldenVerdict compareGolden(const image::Image& actual, const image::Image& expected,
                            const std::map<std::string, std::string>& actualMeta,
                            const std::map<std::string, std::string>& renderer);

}  // namespace ms::test
