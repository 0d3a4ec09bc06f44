#include "app/shot_state.hpp"

#include <filesystem>
#include <set>

#include "core/errors.hpp"
#include "core/number.hpp"
#include "image/image.hpp"
#include "core/language.hpp"
#include "core/read_file.hpp"
#include "core/theme.hpp"

using ms::i18n::format;

namespace ms {

ShotState readShotState(const std::string& path, const std::string& demoId) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw UsageError(
            format(_("--from {1}: no such file (allowed: a PNG written by {2} --screenshot or F12)"), {path, demoId}));
    image::Metadata meta;
    image::PngHeader header;
    try {
        meta = image::readPngText(path, &header);  // the pixels are never decoded: only the size is needed
    } catch (const image::NotPng&) {
        throw UsageError(format(_("--from {1}: not a readable PNG (allowed: a PNG written by {2} --screenshot or F12)"),
                                {path, demoId}));
    } catch (const RuntimeError& e) {
        throw UsageError(
            format(_("--from {1}: {2}"), {path, e.what()}));  // a folder, a FIFO, too much text: the reader's line
    }
    // Each value obeys the limits of the flag it stands for.
    auto bad = [&](const std::string& key, const std::string& value, const std::string& limits) {
        throw UsageError(
            format(_("--from {1}: its {2} '{3}' is refused: allowed {4}"), {path, key, excerpt(value), limits}));
    };
    ShotState s;
    s.size = {header.width, header.height};
    std::string demo, panelWidth;
    std::set<std::string> seen;
    for (const auto& [k, v] : meta) {
        if (!seen.insert(k).second)
            throw UsageError(format(_("--from {1}: its '{2}' is given twice: allowed once, as a screenshot writes it"),
                                    {path, excerpt(k)}));
        if (k == "demo") demo = v;
        else if (k == "preset") s.preset = v == "(none)" ? "" : v;
        else if (k == "language") {
            if (!i18n::parse(v)) bad(k, v, "fr|en, as --lang");
            s.language = v;
        } else if (k == "theme") {
            if (!theme::parse(v)) bad(k, v, std::string(theme::kAllowed) + ", as --theme");
            s.theme = v;
        } else if (k == "panel_width_px") {
            long long px = 0;
            if (num::readInteger(v, 0, 8192, px) != num::Refusal::None) bad(k, v, _("an integer from 0 to 8192"));
            panelWidth = v;
        } else if (k == "ui_scale") {
            double d = 0.0;
            if (num::readReal(v, 0.5, 4.0, d) != num::Refusal::None)
                bad(k, v, _("a number from 0.5 to 4, as --ui-scale"));
            s.uiScale = float(d);
        } else if (k == "time") {
            double d = 0.0;
            if (num::readReal(v, 0.0, 86400.0, d) != num::Refusal::None)
                throw UsageError(format(_("--from {1}: its time '{2}' is not a number of seconds from 0 to 86400"),
                                        {path, excerpt(v)}));
            s.time = d;
        } else if (k.rfind("param.", 0) == 0) {
            s.params.emplace_back(k.substr(6), v);
        }
    }
    if (demo.empty() || s.params.empty())
        throw UsageError(format(
            _("--from {1}: the PNG has no mathsynth metadata (allowed: a PNG written by {2} --screenshot or F12)"),
            {path, demoId}));
    if (demo != demoId)
        throw UsageError(format(_("--from {1}: the screenshot is from the {2} demo, not {3}: allowed a PNG written by "
                                  "{3}; open it with {2} --from"),
                                {path, excerpt(demo), demoId}));
    if (header.width < 16 || header.height < 16 || header.width > 8192 || header.height > 8192)
        bad("size", std::to_string(header.width) + "x" + std::to_string(header.height),
            _("WxH with 16 <= W, H <= 8192, as --size"));
    s.noUi = panelWidth == "0";
    return s;
}

}  // namespace ms
