// --report PATH.json: what the panel shows, for a program to read. The framework writes the
// demo, its preset, every parameter, the camera and the probe, and the demo's live values: the
// record its panel draws (Record::value and the items' values). The keys are documented per demo
// in docs/NN_topic.md ("Report keys") and stay stable: the exercises and outside checks read them.
// The browser's state() (web/session.cpp) is this same report, built by buildReport, plus the
// parameters' schema and the presets (what --list-params and --list-presets print, as data).
#pragma once

#include <string>
#include <vector>

#include "app/camera.hpp"
#include "app/demo.hpp"
#include "app/params.hpp"
#include "app/record.hpp"
#include "core/json.hpp"

namespace ms {

// A parameter's value as JSON: a number, a bool, an enum's name, an array for vectors and colours.
json::Value paramValue(const Param& p);
// Every parameter, by name, in declaration order.
json::Value paramsReport(const Params& params);
// The orbit camera: yaw_deg, pitch_deg, distance, target, eye, fovy_deg, near, far, aspect,
// view and projection (rows).
json::Value cameraReport(const OrbitCamera& camera, float aspect);

// What a report is made of, whoever writes it (App::writeReport, the browser's state()).
struct ReportInput {
    const DemoInfo& info;
    const Params& params;
    int preset;  // -1: none
    double time;
    const Frame& frame;
    const OrbitCamera& camera;
    const std::vector<std::string>& notices;  // the banners still shown
    const panel::Record& record;              // described from the derived state just now
    const json::Value* probe = nullptr;       // --probe's {pixel, readout}, or none
    const std::string* panelText = nullptr;   // the panel's text as ImGui drew it (native only)
};
// The report's object: demo, chapter, preset, time, framebuffer, viewport, params, camera,
// [probe], [panel_text], notices, values (the record's, then the demo's), panel (the record).
json::Value buildReport(const ReportInput& in);

// The columns --list-params prints for one parameter: its type name, default, allowed values and
// description (label [unit] — help), in the current language.
const char* paramTypeName(ParamType type);
std::string paramDescription(const Param& p);
// --list-params as data: [{name, type, label, description, group, default, default_text, allowed,
// min, max, step, unit, choices, choice_labels, hidden}], in declaration order, in the current language.
json::Value paramsSchema(const Params& params);
// --list-presets as data: [{name, title, caption}], titles and captions in the current language.
json::Value presetsList(const Params& params);

}  // namespace ms
