#include "app/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <sstream>

#include "core/language.hpp"

namespace ms {

namespace {
// A parameter's text (valueString's or defaultString's: dot-decimal) as JSON of its type.
json::Value textValue(ParamType type, const std::string& text) {
    switch (type) {
        case ParamType::Float:
        case ParamType::Int: return std::strtod(text.c_str(), nullptr);  // valueString is dot-decimal
        case ParamType::Bool: return text == "true";
        case ParamType::Enum: return text;
        case ParamType::Color:
        case ParamType::Vec3:
        case ParamType::Vec4: {
            json::Value a = json::Value::array();
            std::stringstream parts(text);
            std::string part;
            while (std::getline(parts, part, ',')) a.push(std::strtod(part.c_str(), nullptr));
            return a;
        }
    }
    return {};
}
}  // namespace

json::Value paramValue(const Param& p) { return textValue(p.type(), p.valueString()); }

json::Value paramsReport(const Params& params) {
    json::Value out = json::Value::object();
    for (const auto& p : params.all()) out[p->name()] = paramValue(*p);
    return out;
}

json::Value cameraReport(const OrbitCamera& camera, float aspect) {
    json::Value c = json::Value::object();
    c["yaw_deg"] = camera.yawDeg;
    c["pitch_deg"] = camera.pitchDeg;
    c["distance"] = camera.distance;
    c["target"] = camera.target;
    c["eye"] = camera.eye();
    c["fovy_deg"] = camera.fovyDeg;
    c["near"] = camera.nearPlane;
    c["far"] = camera.farPlane;
    c["aspect"] = aspect;
    c["view"] = camera.view();
    c["projection"] = camera.projection(aspect);
    return c;
}

json::Value buildReport(const ReportInput& in) {
    json::Value r = json::Value::object();
    r["demo"] = in.info.id;
    r["chapter"] = in.info.chapter;
    r["preset"] = in.preset >= 0 ? json::Value(in.params.presets()[size_t(in.preset)].name) : json::Value();
    r["time"] = in.time;
    r["framebuffer"] = in.frame.framebuffer;
    r["viewport"] = glm::vec4(in.frame.viewport);
    r["params"] = paramsReport(in.params);
    r["camera"] = cameraReport(in.camera, in.frame.aspect);
    if (in.probe) r["probe"] = *in.probe;
    if (in.panelText) {
        // The panel's text, line by line as ImGui drew it (empty without a panel): what a reader
        // sees, for the notation test (tests/docs) and outside checks.
        json::Value& panel = r["panel_text"];
        panel = json::Value::array();
        const std::string& text = *in.panelText;
        for (size_t from = 0; from < text.size();) {
            const size_t end = std::min(text.find('\n', from), text.size());
            if (end > from) panel.push(text.substr(from, end - from));
            from = end + 1;
        }
    }
    json::Value& notices = r["notices"];
    notices = json::Value::array();
    for (const auto& n : in.notices) notices.push(n);
    json::Value& values = r["values"];
    values = in.record.values();  // the record's values under their keys (Record::value and the items')
    r["panel"] = panel::recordReport(in.record);  // every item of the panel record, by its key
    return r;
}

const char* paramTypeName(ParamType type) {
    static const char* kTypes[] = {"float", "int", "bool", "enum", "color", "vec3", "vec4"};
    return kTypes[int(type)];
}

std::string paramDescription(const Param& p) {
    std::string desc = i18n::tr(p.displayLabel());
    if (!p.unitText().empty()) desc += " [" + i18n::tr(p.unitText()) + "]";
    if (!p.helpText().empty()) desc += " — " + i18n::tr(p.helpText());
    return desc;
}

namespace {
// The step of a float's widget: one unit of its format's last decimal ("%.2f": 0.01; "%.3f" by default).
double formatStep(const std::string& format) {
    int decimals = 3;
    if (const auto dot = format.find('.'); dot != std::string::npos && dot + 1 < format.size())
        decimals = std::atoi(format.c_str() + dot + 1);
    return std::pow(10.0, -double(decimals));
}
}  // namespace

json::Value paramsSchema(const Params& params) {
    json::Value out = json::Value::array();
    for (const auto& p : params.all()) {
        json::Value e = json::Value::object();
        e["name"] = p->name();
        e["type"] = paramTypeName(p->type());
        e["label"] = i18n::tr(p->displayLabel());
        e["description"] = paramDescription(*p);
        e["group"] = i18n::tr(p->groupName());
        e["default"] = textValue(p->type(), p->defaultString());
        e["default_text"] = p->defaultString();
        e["allowed"] = p->rangeString();
        const bool ranged = p->type() == ParamType::Float || p->type() == ParamType::Int ||
                            p->type() == ParamType::Vec3 || p->type() == ParamType::Vec4;
        e["min"] = ranged ? json::Value(p->minValue()) : json::Value();
        e["max"] = ranged ? json::Value(p->maxValue()) : json::Value();
        e["step"] = p->type() == ParamType::Int ? json::Value(1)
                    : ranged                    ? json::Value(formatStep(p->formatText()))
                                                : json::Value();
        e["unit"] = i18n::tr(p->unitText());
        json::Value& choices = e["choices"];  // the names --set takes...
        choices = json::Value::array();
        for (const auto& c : p->choices()) choices.push(c);
        json::Value& labels = e["choice_labels"];  // ...and as the reader sees them
        labels = json::Value::array();
        for (const auto& c : p->choices()) labels.push(i18n::tr(c));
        e["hidden"] = p->isHidden();
        out.push(std::move(e));
    }
    return out;
}

json::Value presetsList(const Params& params) {
    json::Value out = json::Value::array();
    for (const auto& p : params.presets()) {
        json::Value e = json::Value::object();
        e["name"] = p.name;
        e["title"] = i18n::tr(p.title);
        e["caption"] = i18n::tr(p.caption);
        out.push(std::move(e));
    }
    return out;
}

}  // namespace ms
