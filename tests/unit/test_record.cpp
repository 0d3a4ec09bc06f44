// The panel record (app/record.hpp): what a demo declares reaches --report under its keys, in
// its order, and a key given twice is refused (two items would share one report value).
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <stdexcept>

#include "app/params.hpp"
#include "app/record.hpp"

using ms::panel::Kind;
using ms::panel::Record;

TEST(Record, ValuesKeepTheirKeysOrderAndNesting) {
    Record r;
    r.heading("class", "The point A");
    r.formula("A", "A = (1, 2, 3, 1)", glm::vec4(1, 2, 3, 1));
    r.value("k", 2.0f);
    r.value("projective.meets_plane", true);
    r.formula("projective.point_2d", "(0.5, 1)", glm::vec2(0.5f, 1.0f));
    r.note("add_w", "add w = 1");  // no value: in the panel only
    r.matrix("T", "T", glm::mat3(2.0f));
    // Written out by hand: the values object, in the order given, nested at the dots; a matrix by rows.
    EXPECT_EQ(r.values().dump(),
              "{\n  \"A\": [1, 2, 3, 1],\n  \"k\": 2,\n  \"projective\": {\n    \"meets_plane\": true,\n    "
              "\"point_2d\": [0.5, 1]\n  },\n"
              "  \"T\": [\n    [2, 0, 0],\n    [0, 2, 0],\n    [0, 0, 2]\n  ]\n}");
    ASSERT_EQ(r.items().size(), 5u);
    EXPECT_EQ(r.items()[0].kind, Kind::Heading);
    EXPECT_EQ(r.items()[4].size, 3);
}

TEST(Record, ReportListsEveryItemByKey) {
    Record r;
    r.heading("h", "Heading");
    r.warning("w", "careful");
    r.symbolicMatrix("M", "M", {"cos α", "−sin α", "sin α", "cos α"}, 2, 2);
    r.plot("speed", "speed", {{0.0f, 1.0f}}, {glm::vec3(1.0f)}, 0.0f, 1.0f, 0.5f);
    const std::string text = ms::panel::recordReport(r).dump();
    for (const char* want : {"\"h\": {\n    \"kind\": \"heading\",\n    \"text\": \"Heading\"", "\"kind\": \"warning\"",
                             "\"kind\": \"symbolic_matrix\"", "\"−sin α\"", "\"kind\": \"plot\"", "\"t\": 0.5"})
        EXPECT_NE(text.find(want), std::string::npos) << want << " in " << text;
}

TEST(Record, AReadoutKeepsItsTextAndGivesItsValues) {
    Record r;
    ms::json::Value probe = ms::json::Value::object();
    probe["hit"] = true;
    r.readout("probe", "n • d = 0.50\n! behind the light", probe);
    ASSERT_EQ(r.items().size(), 1u);
    EXPECT_EQ(r.items()[0].kind, Kind::Readout);
    EXPECT_EQ(r.items()[0].text, "n • d = 0.50\n! behind the light");  // the renderer splits it, "! " a warning
    EXPECT_EQ(r.values().dump(), "{\n  \"probe\": {\n    \"hit\": true\n  }\n}");
}

TEST(Record, RefusesAKeyTwiceAndAnItemWithoutKey) {
    Record r;
    r.formula("A", "A", 1.0f);
    EXPECT_THROW(r.note("A", "again"), std::logic_error);
    EXPECT_THROW(r.value("A", 2.0f), std::logic_error);  // the report would hold one of the two
    EXPECT_THROW(r.heading("", "no key"), std::logic_error);
    EXPECT_THROW(r.symbolicMatrix("S", "S", {"a", "b", "c"}, 2, 2), std::logic_error);
    r.clear();
    EXPECT_NO_THROW(r.formula("A", "A", 1.0f));  // a new record each change
}

TEST(Record, ButtonsAndTablesCarryTheirActionsAsData) {
    using ms::panel::Action;
    using ms::panel::ButtonStyle;
    Record r;
    r.buttons("steps.0", "S1 = T",
              {{"↑", Action::setting({{"slot_1", "2"}, {"slot_2", "1"}}), ButtonStyle::Up, false},
               {"×", Action::setting({{"slot_1", "0"}}), ButtonStyle::Small, true}},
              7.0f);
    r.table("synthesis", "Synthesis", {"Euler", "Matrix"}, {"Continuity"},
            {{"Non", Action::toPreset("path-euler-jump"), "The angles jump.", true}, {"Oui", {}, "", false}});
    EXPECT_THROW(r.table("bad", "", {"a", "b"}, {"r"}, {{"x", {}, "", false}}), std::logic_error);  // 1 cell for 1 × 2
    ASSERT_EQ(r.items().size(), 2u);
    EXPECT_EQ(r.items()[0].kind, Kind::Buttons);
    EXPECT_EQ(r.items()[0].column, 7.0f);
    EXPECT_EQ(r.items()[1].table.size(), 2u);
    EXPECT_EQ(r.values().dump(), "{}");  // controls are not values
    const std::string text = ms::panel::recordReport(r).dump();
    // Written out by hand: a button's action writes its parameters in order; a cell's goes to a preset.
    for (const char* want :
         {"\"kind\": \"buttons\"", "\"label\": \"↑\"",
          "\"action\": {\n          \"set\": {\n            \"slot_1\": \"2\",\n            \"slot_2\": \"1\"",
          "\"style\": \"up\"", "\"enabled\": false", "\"kind\": \"table\"", "\"columns\": [\n      \"Euler\",",
          "\"label\": \"Continuity\"", "\"action\": {\n              \"preset\": \"path-euler-jump\"",
          "\"note\": \"The angles jump.\"", "\"active\": true"})
        EXPECT_NE(text.find(want), std::string::npos) << want << " in " << text;
    EXPECT_EQ(text.find("\"action\": null"), std::string::npos) << "a plain cell has no action: " << text;
}

TEST(Record, AnEmptyActionIsNothing) {
    EXPECT_TRUE(ms::panel::Action{}.empty());
    EXPECT_FALSE(ms::panel::Action::toPreset("a").empty());
    EXPECT_EQ(ms::panel::actionJson({}).kind(), ms::json::Value::Kind::Null);
}

TEST(Record, BesideMarksTheLastMatrixOnlyAndTheReportSaysSo) {
    Record r;
    EXPECT_THROW(r.beside(), std::logic_error);  // nothing to place
    r.symbolicMatrix("T", "T", {"1", "t_x", "0", "1"}, 2, 2);
    EXPECT_THROW(r.beside(), std::logic_error);  // only a matrix of numbers goes beside
    r.matrix("T_numbers", "T", glm::mat3(1.0f), 0, 2, false);
    r.beside();
    ASSERT_EQ(r.items().size(), 2u);
    EXPECT_FALSE(r.items()[0].beside);
    EXPECT_TRUE(r.items()[1].beside);
    EXPECT_EQ(r.values().dump(), "{}");  // report = false: a matrix for the eye, no value
    const std::string text = ms::panel::recordReport(r).dump();
    EXPECT_NE(text.find("\"beside\": true"), std::string::npos) << text;
    EXPECT_EQ(text.find("\"beside\""), text.rfind("\"beside\"")) << text;  // the symbolic matrix has none
}

TEST(Record, AParameterWidgetIsPlacedByNameAndGivesNoValue) {
    ms::Params params;
    bool gimbal = true, axis = false;
    ms::Param& showGimbal = params.addBool("show_gimbal", &gimbal, true).label("gimbal");
    ms::Param& showAxis = params.addBool("show_axis", &axis, false);
    Record r;
    r.param(showGimbal, false, 5.5f);
    r.param(showAxis, true);
    ASSERT_EQ(r.items().size(), 2u);
    EXPECT_EQ(r.items()[0].kind, Kind::Param);
    EXPECT_EQ(r.items()[0].key, "show_gimbal");  // the parameter's name is its key
    EXPECT_EQ(r.items()[0].param, &showGimbal);
    EXPECT_EQ(r.items()[0].labelEm, 5.5f);
    EXPECT_FALSE(r.items()[0].sameLine);
    EXPECT_TRUE(r.items()[1].sameLine);
    EXPECT_EQ(r.values().dump(), "{}");  // its value is the parameter's, in --report's "params"
    const std::string text = ms::panel::recordReport(r).dump();
    for (const char* want :
         {"\"kind\": \"param\"", "\"text\": \"gimbal\"", "\"param\": \"show_gimbal\"", "\"same_line\": true"})
        EXPECT_NE(text.find(want), std::string::npos) << want << " in " << text;
    EXPECT_THROW(r.param(showAxis), std::logic_error);  // one widget per parameter in a record
}

// The layout hint: the next item beside the last one (the slide's symbols and today's numbers).
TEST(Record, BesideNextMarksTheLastItemAndReachesTheReport) {
    Record r;
    EXPECT_THROW(r.besideNext(22.0f), std::logic_error);  // no item to put anything beside
    r.symbolicMatrix("M_symbols", "M", {"1", "0", "0", "1"}, 2, 2);
    r.besideNext(22.0f);
    r.matrix("M", "", glm::mat4(1.0f), 0, 2, false);
    ASSERT_EQ(r.items().size(), 2u);
    EXPECT_EQ(r.items()[0].besideNextEm, 22.0f);
    EXPECT_EQ(r.items()[1].besideNextEm, 0.0f);  // only the item it was asked for
    const std::string panel = ms::panel::recordReport(r).dump();
    EXPECT_NE(panel.find("\"beside_next_em\": 22"), std::string::npos);
    EXPECT_EQ(panel.find("beside_next_em"), panel.rfind("beside_next_em"));  // once
}
