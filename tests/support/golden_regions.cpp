#include "golden_regions.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ms::test {

image::Image crop(const image::Image& img, Region r) {
    image::Image out;
    out.width = r.w;
    out.height = r.h;
    out.rgba.resize(size_t(r.w) * size_t(r.h) * 4);
    for (int y = 0; y < r.h; ++y) std::memcpy(out.at(0, y), img.at(r.x, r.y + y), size_t(r.w) * 4);
    return out;
}

std::map<std::string, std::string> readRendererFile(const std::string& path) {
    std::map<std::string, std::string> kv;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto colon = line.find(": ");
        if (colon != std::string::npos) kv[line.substr(0, colon)] = line.substr(colon + 2);
    }
    return kv;
}

namespace {

std::string get(const std::map<std::string, std::string>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? "(unrecorded)" : it->second;
}

// The panel's most frequent colour: its background, a scissored clear of ImGui's WindowBg.
std::uint32_t dominantColour(const image::Image& img) {
    std::map<std::uint32_t, long> count;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const auto* p = img.at(x, y);
            ++count[std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]];
        }
    return std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
}

double fractionNot(const image::Image& img, std::uint32_t rgb) {
    long n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const auto* p = img.at(x, y);
            n += (std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]) != rgb;
        }
    return double(n) / double(std::max(1, img.width * img.height));
}

std::string hex(std::uint32_t rgb) {
    char b[16];
    std::snprintf(b, sizeof b, "#%06x", rgb);
    return b;
}

}  // namespace

GoldenVerdict compareGolden(const image::Image& actual, const image::Image& expected,
                            const std::map<std::string, std::string>& meta,
                            const std::map<std::string, std::string>& renderer) {
    GoldenVerdict v;
    v.whole = image::compare(actual, expected);
    std::ostringstream report, why;
    const std::string imguiHere = get(meta, "imgui"), imguiGolden = get(renderer, "imgui");
    const std::string glHere = get(meta, "gl_renderer"), glGolden = get(renderer, "gl_renderer");
    int panelPx = 0;
    if (const auto it = meta.find("panel_width_px"); it != meta.end()) panelPx = std::stoi(it->second);
    if (v.whole.sizeMismatch || panelPx <= 0 || panelPx >= actual.width) {
        // No panel (or sizes differ): the whole image is the scene.
        report << "whole image (" << (panelPx <= 0 ? "no panel" : "size differs") << "): " << v.whole.summary();
        v.pass = v.whole.pass;
        if (!v.pass) why << "the image differs: " << v.whole.summary();
        v.report = report.str();
        v.failure = why.str();
        return v;
    }
    const Region sceneRect{panelPx, 0, actual.width - panelPx, actual.height};
    const Region panelRect{0, 0, panelPx, actual.height};
    const image::CompareResult scene = image::compare(crop(actual, sceneRect), crop(expected, sceneRect));
    const image::CompareResult panel = image::compare(crop(actual, panelRect), crop(expected, panelRect));
    report << "scene x>=" << panelPx << ": " << scene.summary();
    if (glHere != glGolden) report << " [renderer " << glHere << ", golden's " << glGolden << "]";
    if (!scene.pass) why << "the 3D scene differs: " << scene.summary() << "; ";
    if (imguiHere == imguiGolden) {
        report << "; panel x<" << panelPx << " (ImGui " << imguiHere << " as the golden, strict): " << panel.summary();
        if (!panel.pass) why << "the panel differs: " << panel.summary() << "; ";
    } else {
        // The text layout is ImGui's: compare what does not depend on its version.
        const image::Image a = crop(actual, panelRect), e = crop(expected, panelRect);
        const std::uint32_t bgA = dominantColour(a), bgE = dominantColour(e);
        const double inkA = fractionNot(a, bgA), inkE = fractionNot(e, bgE);
        const image::CompareResult edge = image::compare(crop(actual, {panelPx - 1, 0, 1, actual.height}),
                                                         crop(expected, {panelPx - 1, 0, 1, actual.height}));
        report << "; panel x<" << panelPx << ": NOT compared strictly (ImGui " << imguiHere
               << " here, golden made with ImGui " << imguiGolden << "); strict rule would give: " << panel.summary()
               << "; compared instead: background " << hex(bgA) << " vs " << hex(bgE) << ", edge column "
               << (edge.pass ? "matches" : "differs") << ", text covers " << int(inkA * 1000.0 + 0.5) / 10.0 << "% vs "
               << int(inkE * 1000.0 + 0.5) / 10.0 << "%";
        if (bgA != bgE) why << "the panel background is " << hex(bgA) << ", the golden's " << hex(bgE) << "; ";
        if (!edge.pass) why << "the panel's edge column differs: " << edge.summary() << "; ";
        // Same widgets and font, another layout engine: the amount of text stays within a third.
        if (inkA < inkE * 2.0 / 3.0 || inkA > inkE * 1.5)
            why << "the panel holds " << inkA * 100.0 << "% text pixels, the golden " << inkE * 100.0 << "%; ";
    }
    v.report = report.str();
    v.failure = why.str();
    v.pass = v.failure.empty();
    return v;
}

}  // namespace ms::test
