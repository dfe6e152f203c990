#include <gtest/gtest.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_reader.hpp"

using wheelleg::InputError;
using wheelleg::io::JsonNode;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(JsonReader, MessagesNameFileAndPointer) {
  auto doc = nlohmann::json::parse(R"({"wheel": {"rim_radius_mm": -3, "n": 2.5, "s": 1}})");
  JsonNode root(doc, "robot.json");
  EXPECT_EQ(error_of([&] { root.at("wheel").at("rim_radius_mm").positive(); }),
            "robot.json: /wheel/rim_radius_mm: expected a positive number, got -3");
  EXPECT_EQ(error_of([&] { root.at("wheel").at("n").integer_in(0, 9); }),
            "robot.json: /wheel/n: expected an integer, got 2.5");
  EXPECT_EQ(error_of([&] { root.at("wheel").at("s").string(); }),
            "robot.json: /wheel/s: expected a string, got 1");
  EXPECT_EQ(error_of([&] { root.at("wheel").at("missing"); }),
            "robot.json: /wheel: missing required key \"missing\"");
  EXPECT_EQ(error_of([&] { root.at("wheel").only_keys({"rim_radius_mm", "n"}); }),
            "robot.json: /wheel/s: unknown key \"s\"");
}

TEST(JsonReader, RangesAndFiniteness) {
  auto doc = nlohmann::json::parse(R"({"a": 5, "b": 0, "arr": [1, 2]})");
  JsonNode root(doc, "f.json");
  EXPECT_DOUBLE_EQ(root.at("a").number_in(0, 10), 5.0);
  EXPECT_THROW(root.at("a").number_in(6, 10), InputError);
  EXPECT_THROW(root.at("b").positive(), InputError);
  EXPECT_DOUBLE_EQ(root.at("b").non_negative(), 0.0);
  EXPECT_EQ(root.at("arr").numbers(2).size(), 2u);
  EXPECT_THROW(root.at("arr").numbers(3), InputError);
  nlohmann::json inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(JsonNode(inf, "f.json").number(), InputError);
}

TEST(JsonReader, AssumptionObjectsUnwrap) {
  auto doc = nlohmann::json::parse(R"({"x": {"value": 50, "assumption": "why"},
                                       "y": {"value": 1, "assumption": "w", "extra": 2},
                                       "z": {"value": 1}})");
  JsonNode root(doc, "f.json");
  EXPECT_DOUBLE_EQ(root.at("x").positive(), 50.0);
  EXPECT_EQ(error_of([&] { root.at("y").positive(); }), "f.json: /y/extra: unknown key \"extra\"");
  EXPECT_EQ(error_of([&] { root.at("z").positive(); }),
            "f.json: /z: missing required key \"assumption\"");
}

TEST(JsonReader, MalformedTextNamesTheFile) {
  std::string msg = error_of([] { wheelleg::io::parse_json_text("{ nope", "bad.json"); });
  EXPECT_EQ(msg.rfind("bad.json: malformed JSON at byte", 0), 0u) << msg;
}

TEST(JsonReader, ObjectsInPlaceOfNumbersFailInsteadOfRecursing) {
  // issue 9: `{}` or {"value": {}} in place of a number recursed without end (a crash).
  auto doc = nlohmann::json::parse(R"({"a": {}, "b": {"value": {}, "assumption": "w"},
                                       "c": {"value": [1], "assumption": "w"}, "d": {"value": {"value": 1}}})");
  JsonNode root(doc, "f.json");
  for (const char* key : {"a", "b", "c", "d"}) {
    EXPECT_THROW(root.at(key).positive(), InputError) << key;
    EXPECT_THROW(root.at(key).number(), InputError) << key;
    EXPECT_THROW(root.at(key).non_negative(), InputError) << key;
    EXPECT_THROW(root.at(key).integer_in(0, 9), InputError) << key;
  }
  EXPECT_EQ(error_of([&] { root.at("b").positive(); }), "f.json: /b/value: expected a plain value, got an object");
  EXPECT_NE(error_of([&] { root.at("a").positive(); }).find("f.json: /a: expected a value, or"), std::string::npos);
}
