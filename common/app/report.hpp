// --report PATH.json: what the panel shows, for a program to read. The framework writes the
// demo, its preset, every parameter, the camera and the probe; a demo adds its live values
// (Demo::report) from the same record its panel draws from. The keys are documented per demo
// in docs/NN_topic.md ("Report keys") and stay stable: the exercises and outside checks read them.
#pragma once

#include "app/camera.hpp"
#include "app/params.hpp"
#include "core/json.hpp"

namespace ms {

// A parameter's value as JSON: a number, a bool, an enum's name, an array for vectors and colours.
json::Value paramValue(const Param& p);
// Every parameter, by name, in declaration order.
json::Value paramsReport(const Params& params);
// The orbit camera: yaw_deg, pitch_deg, distance, target, eye, fovy_deg, near, far, aspect,
// view and projection (rows).
json::Value cameraReport(const OrbitCamera& camera, float aspect);

}  // namespace ms
