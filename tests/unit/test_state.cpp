// The browser's state() is --report plus what --list-params and --list-presets print, as data
// (app/report.hpp): the schema and the presets list, built here natively with the same code the
// web build compiles, against a declaration written out by hand and against a real demo's
// parameters and its presets file read line by line.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/demo.hpp"
#include "app/report.hpp"
#include "core/config.hpp"
#include "core/language.hpp"

ms::DemoEntry mathsynthDemo_Lighting();

TEST(State, SchemaEntriesAreTheDeclaredParameters) {
    ms::Params p;
    float alpha = 0.0f;
    int steps = 0;
    bool on = false;
    int view = 0;
    glm::vec3 colour{0.0f};
    p.addFloat("alpha", &alpha, 32.0f, 1.0f, 256.0f).label("shininess").unit("°").help("the exponent").format("%.2f");
    p.addInt("steps", &steps, 4, 1, 12);
    p.addBool("on", &on, true);
    p.addEnum("view", &view, {"single", "four-panels"}, 1);
    p.addColor("C_d", &colour, {0.5f, 0.25f, 1.0f});
    ms::i18n::select(ms::i18n::Language::English);
    const std::string s = ms::paramsSchema(p).dump();
    // Each entry as the declaration above says, field by field (the types as --list-params names them).
    const std::vector<std::string> want = {
        "\"name\": \"alpha\",\n    \"type\": \"float\",\n    \"label\": \"shininess\",\n    \"description\": "
        "\"shininess [°] — the exponent\"",
        "\"default\": 32,\n    \"default_text\": \"32\",\n    \"allowed\": \"[1, 256]\",\n    \"min\": 1,\n    "
        "\"max\": 256,\n    \"step\": 0.01,\n    \"unit\": \"°\"",
        "\"name\": \"steps\",\n    \"type\": \"int\"",
        "\"min\": 1,\n    \"max\": 12,\n    \"step\": 1",
        "\"name\": \"on\",\n    \"type\": \"bool\"",
        "\"default\": true",
        "\"name\": \"view\",\n    \"type\": \"enum\"",
        "\"default\": \"four-panels\"",
        "\"choices\": [\n      \"single\",\n      \"four-panels\"\n    ],\n    \"choice_labels\": [\n      \"single\",",
        "\"name\": \"C_d\",\n    \"type\": \"color\"",
        "\"default\": [0.5, 0.25, 1]",
    };
    for (const auto& w : want) EXPECT_NE(s.find(w), std::string::npos) << w << "\nin\n" << s;
    // A colour has no numeric range: min, max and step are null, not [0, 1] made up.
    EXPECT_NE(
        s.find(
            "\"type\": \"color\",\n    \"label\": \"C_d\",\n    \"description\": \"C_d\",\n    \"group\": \"\",\n    "
            "\"default\": [0.5, 0.25, 1],\n    \"default_text\": \"0.5,0.25,1\",\n    \"allowed\": \"r,g,b each in [0, "
            "1]\",\n    "
            "\"min\": null,\n    \"max\": null,\n    \"step\": null"),
        std::string::npos)
        << s;
}

TEST(State, SchemaAndPresetsOfARealDemoAreItsParamsAndItsPresetsFile) {
    ms::i18n::select(ms::i18n::Language::English);
    const ms::DemoEntry entry = mathsynthDemo_Lighting();
    const auto demo = entry.make();
    ms::Params params;
    ms::declareDemo(*demo, params, entry.info);
    // The schema: one entry a parameter, in order, with its type and default text.
    const ms::json::Value schema = ms::paramsSchema(params);
    const std::string s = schema.dump();
    std::size_t at = 0;
    for (const auto& p : params.all()) {
        const std::string want =
            "\"name\": \"" + p->name() + "\",\n    \"type\": \"" + ms::paramTypeName(p->type()) + "\"";
        const std::size_t found = s.find(want, at);
        ASSERT_NE(found, std::string::npos) << want;
        at = found + want.size();
        EXPECT_NE(s.find("\"default_text\": \"" + p->defaultString() + "\"", at), std::string::npos) << p->name();
    }
    // The presets: the [NAME] sections of demos/05_lighting/presets.ini, in the file's order,
    // each with its `title =` line (read here with a regex, not with the presets reader).
    std::ifstream file(std::string(MATHSYNTH_DEMO_DIR) + "/05_lighting/presets.ini");
    ASSERT_TRUE(file) << MATHSYNTH_DEMO_DIR;
    std::vector<std::pair<std::string, std::string>> sections;
    const std::regex header(R"(^\[([^\]]+)\]\s*$)"), title(R"(^title\s*=\s*(.*?)\s*$)");
    for (std::string line; std::getline(file, line);) {
        std::smatch m;
        if (std::regex_match(line, m, header)) sections.push_back({m[1].str(), ""});
        else if (!sections.empty() && std::regex_match(line, m, title)) sections.back().second = m[1].str();
    }
    ASSERT_GE(sections.size(), 5u);
    const std::string list = ms::presetsList(params).dump();
    at = 0;
    for (const auto& [name, t] : sections) {
        const std::string want = "\"name\": \"" + name + "\",\n    \"title\": \"" + t + "\"";
        const std::size_t found = list.find(want, at);
        EXPECT_NE(found, std::string::npos) << want << "\nin\n" << list;
        if (found != std::string::npos) at = found;
    }
}
