#include "app/report.hpp"

#include <cstdlib>
#include <sstream>

namespace ms {

json::Value paramValue(const Param& p) {
    const std::string text = p.valueString();
    switch (p.type()) {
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

}  // namespace ms
