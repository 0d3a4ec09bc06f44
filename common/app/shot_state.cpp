#include "app/shot_state.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "app/number.hpp"
#include "image/image.hpp"
#include "core/language.hpp"

using ms::i18n::format;

namespace ms {

ShotState readShotState(const std::string& path, const std::string& demoId) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw UsageError(format(_("--from {1}: no such file (allowed: a PNG written by {2} --screenshot or F12)"), {path, demoId}));
    image::Metadata meta;
    image::Image img;
    try {
        meta = image::readPngText(path);
        img = image::readPng(path);
    } catch (const std::exception&) {
        throw UsageError(format(_("--from {1}: not a readable PNG (allowed: a PNG written by {2} --screenshot or F12)"), {path, demoId}));
    }
    ShotState s;
    s.size = {img.width, img.height};
    std::string demo, panelWidth;
    for (const auto& [k, v] : meta) {
        if (k == "demo") demo = v;
        else if (k == "preset") s.preset = v == "(none)" ? "" : v;
        else if (k == "language") s.language = v;
        else if (k == "panel_width_px") panelWidth = v;
        else if (k == "ui_scale") {
            double d = 0.0;
            if (num::readReal(v, 0.5, 4.0, d) == num::Refusal::None) s.uiScale = float(d);
        } else if (k == "time") {
            double d = 0.0;
            if (num::readReal(v, 0.0, 86400.0, d) != num::Refusal::None)
                throw UsageError(format(_("--from {1}: its time '{2}' is not a number of seconds from 0 to 86400"), {path, v}));
            s.time = d;
        } else if (k.rfind("param.", 0) == 0) {
            s.params.emplace_back(k.substr(6), v);
        }
    }
    if (demo.empty() || s.params.empty())
        throw UsageError(format(_("--from {1}: the PNG has no mathsynth metadata (allowed: a PNG written by {2} --screenshot or F12)"),
                                {path, demoId}));
    if (demo != demoId)
        throw UsageError(format(_("--from {1}: the screenshot is from the {2} demo, not {3}: allowed a PNG written by {3}; open it with {2} --from"),
                                {path, demo, demoId}));
    s.noUi = panelWidth == "0";
    return s;
}

}  // namespace ms
