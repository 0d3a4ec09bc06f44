// The --report writer (common/core/json) against the tests' own reader (tests/support/json_read),
// which shares no code with it: values read back equal, matrices come out as the course's rows.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "core/json.hpp"
#include "json_read.hpp"

using ms::json::Value;
using ms::test::parseJson;

TEST(Json, NumbersReadBackToTheSameFloat) {
    const float values[] = {0.05f, 1.0f / 3.0f, -2.5e-7f, 123456.789f, 3.14159265f, 0.0f, -0.0f, 1e30f};
    Value a = Value::array();
    for (float v : values) a.push(v);
    const auto j = parseJson(a.dump());
    ASSERT_EQ(j.items.size(), std::size(values));
    for (size_t i = 0; i < std::size(values); ++i) EXPECT_EQ(float(j[i].num()), values[i]) << a.dump();
    EXPECT_EQ(Value(0.05f).dump(), "0.05");  // the fewest digits, not 0.0500000007
    EXPECT_EQ(Value(-0.0f).dump(), "0");
    EXPECT_EQ(Value(0.1).dump(), "0.1");
}

TEST(Json, NonFiniteIsNull) {
    Value o = Value::object();
    o["nan"] = std::numeric_limits<float>::quiet_NaN();
    o["inf"] = std::numeric_limits<double>::infinity();
    const auto j = parseJson(o.dump());
    EXPECT_EQ(j["nan"].kind, ms::test::Json::Kind::Null);
    EXPECT_EQ(j["inf"].kind, ms::test::Json::Kind::Null);
}

// glm stores columns; the report writes rows: a translation's t stands in the last column.
TEST(Json, MatricesAreWrittenAsRows) {
    const glm::mat4 t = glm::translate(glm::mat4(1.0f), glm::vec3(2.0f, -1.0f, 5.0f));
    const auto j = parseJson(Value(t).dump());
    ASSERT_EQ(j.items.size(), 4u);
    EXPECT_EQ(j.at("0.3").num(), 2.0);
    EXPECT_EQ(j.at("1.3").num(), -1.0);
    EXPECT_EQ(j.at("2.3").num(), 5.0);
    EXPECT_EQ(j.at("3.0").num(), 0.0);
    EXPECT_EQ(j.at("3.3").num(), 1.0);
    glm::mat3 m(0.0f);
    m[2][0] = 7.0f;  // column 2, row 0
    EXPECT_EQ(parseJson(Value(m).dump()).at("0.2").num(), 7.0);
}

TEST(Json, StringsAreEscapedAndKeysKeepTheirOrder) {
    Value o = Value::object();
    o["z"] = "quote \" backslash \\ newline \n tab \t bell \x07 accents é ∞";
    o["a"] = true;
    o["m"] = Value();
    o["z2"] = glm::vec3(1, 2, 3);
    o["a"] = false;  // replaced, in place
    const std::string text = o.dump();
    EXPECT_LT(text.find("\"z\""), text.find("\"a\""));
    EXPECT_LT(text.find("\"a\""), text.find("\"m\""));
    const auto j = parseJson(text);
    EXPECT_EQ(j["z"].string, "quote \" backslash \\ newline \n tab \t bell \x07 accents é ∞");
    EXPECT_FALSE(j["a"].boolean);
    EXPECT_EQ(j["m"].kind, ms::test::Json::Kind::Null);
    EXPECT_EQ(j.at("z2.2").num(), 3.0);
    EXPECT_EQ(j.fields.size(), 4u);
}

TEST(Json, NestedObjectsAndArrays) {
    Value o = Value::object();
    o["camera"]["fovy_deg"] = 45.0f;
    Value& list = o["list"];
    list = Value::array();
    list.push(Value::object())["k"] = 1;
    list.push(Value::array()).push("x");
    const auto j = parseJson(o.dump());
    EXPECT_EQ(j.at("camera.fovy_deg").num(), 45.0);
    EXPECT_EQ(j.at("list.0.k").num(), 1.0);
    EXPECT_EQ(j.at("list.1.0").string, "x");
    EXPECT_EQ(parseJson(Value::object().dump()).kind, ms::test::Json::Kind::Object);
    EXPECT_EQ(parseJson(Value::array().dump()).kind, ms::test::Json::Kind::Array);
}
