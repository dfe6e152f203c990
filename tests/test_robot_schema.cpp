// data/schema/robot.schema.json against the robot loader: every built-in robot validates, and
// every mutation the schema rejects (a number out of range, of the wrong type, an object in
// place of a number, a missing or unknown key) the loader rejects too, with InputError.
//
// The validator below implements the part of JSON Schema 2020-12 the schema uses (type,
// const, minLength, minimum, maximum, exclusiveMinimum, properties, required,
// additionalProperties, anyOf) so the test needs no network and no extra package.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/io/robot_io.hpp"

using nlohmann::json;
using namespace wheelleg;

namespace {

const json& schema() {
  static const json s = [] {
    std::ifstream in(std::string(WHEELLEG_SOURCE_DIR) + "/data/schema/robot.schema.json");
    std::stringstream ss;
    ss << in.rdbuf();
    return json::parse(ss.str());
  }();
  return s;
}

const std::vector<std::string> kKnownKeywords = {"$schema", "$id", "title", "description", "type", "const",
                                                 "minLength", "minimum", "maximum", "exclusiveMinimum",
                                                 "properties", "required", "additionalProperties", "anyOf"};

bool type_ok(const json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "string") return v.is_string();
  if (t == "integer") return v.is_number_integer();
  if (t == "number") return v.is_number() && std::isfinite(v.get<double>());
  if (t == "array") return v.is_array();
  if (t == "boolean") return v.is_boolean();
  ADD_FAILURE() << "schema type not handled by the test's validator: " << t;
  return false;
}

/// "" when `v` satisfies `s`, else the JSON pointer and reason of the first violation.
std::string validate(const json& v, const json& s, const std::string& ptr) {
  for (auto it = s.begin(); it != s.end(); ++it) {
    bool known = false;
    for (const auto& k : kKnownKeywords) known = known || k == it.key();
    if (!known) ADD_FAILURE() << "schema keyword not handled by the test's validator: " << it.key();
  }
  if (s.contains("anyOf")) {
    for (const auto& alt : s["anyOf"])
      if (validate(v, alt, ptr).empty()) return "";
    return ptr + ": matches no alternative";
  }
  if (s.contains("const") && v != s["const"]) return ptr + ": not " + s["const"].dump();
  if (s.contains("type") && !type_ok(v, s["type"])) return ptr + ": not of type " + s["type"].get<std::string>();
  if (v.is_string() && s.contains("minLength") && v.get<std::string>().size() < s["minLength"].get<std::size_t>())
    return ptr + ": too short";
  if (v.is_number()) {
    const double x = v.get<double>();
    if (s.contains("minimum") && x < s["minimum"].get<double>()) return ptr + ": below minimum";
    if (s.contains("exclusiveMinimum") && x <= s["exclusiveMinimum"].get<double>()) return ptr + ": not above minimum";
    if (s.contains("maximum") && x > s["maximum"].get<double>()) return ptr + ": above maximum";
  }
  if (v.is_object()) {
    if (s.contains("required"))
      for (const auto& k : s["required"])
        if (!v.contains(k.get<std::string>())) return ptr + ": missing " + k.get<std::string>();
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string p = ptr + "/" + it.key();
      if (s.contains("properties") && s["properties"].contains(it.key())) {
        if (auto e = validate(it.value(), s["properties"][it.key()], p); !e.empty()) return e;
      } else if (s.contains("additionalProperties")) {
        const json& ap = s["additionalProperties"];
        if (ap.is_boolean() && !ap.get<bool>()) return p + ": unknown key";
        if (ap.is_object())
          if (auto e = validate(it.value(), ap, p); !e.empty()) return e;
      }
    }
  }
  return "";
}

json builtin_robot(const std::string& name) {
  return io::parse_json_text(builtin_file_or_throw("data/robots/" + name + ".json"), name);
}

bool loader_rejects(const json& doc, std::string& why) {
  try {
    (void)io::parse_robot(doc, "mutant.json");
  } catch (const InputError& e) {
    why = e.what();
    return true;
  }
  return false;
}

/// Every leaf (number, string) of the document, as JSON pointers.
void leaves(const json& v, const std::string& ptr, std::vector<std::string>& out) {
  if (v.is_object()) {
    if (v.contains("value") && v.contains("assumption")) {
      out.push_back(ptr + "/value");
      return;
    }
    for (auto it = v.begin(); it != v.end(); ++it) leaves(it.value(), ptr + "/" + it.key(), out);
  } else {
    out.push_back(ptr);
  }
}

}  // namespace

TEST(RobotSchema, EveryBuiltinRobotValidates) {
  for (const auto& name : io::builtin_robot_names()) {
    EXPECT_EQ(validate(builtin_robot(name), schema(), ""), "") << name;
  }
}

TEST(RobotSchema, LoaderRejectsWhatTheSchemaRejects) {
  std::size_t rejected_by_schema = 0;
  for (const auto& name : io::builtin_robot_names()) {
    const json base = builtin_robot(name);
    std::vector<std::string> ptrs;
    leaves(base, "", ptrs);
    std::vector<std::pair<std::string, json>> mutants;
    for (const auto& p : ptrs) {
      const json::json_pointer jp(p);
      const json& orig = base.at(jp);
      std::vector<json> values = {json::object(), json::array(), nullptr, true};
      if (orig.is_number()) {
        const double x = orig.get<double>();
        values.insert(values.end(), {json("12"), json(-x - 1), json(x * 1e9 + 1e9), json(-1e300), json(1e300)});
        if (orig.is_number_integer()) values.push_back(json(x + 0.5));
      } else {
        values.push_back(json(3));
      }
      for (auto& v : values) {
        json m = base;
        m[jp] = v;
        mutants.emplace_back(p + " = " + v.dump(), m);
      }
    }
    // Missing keys and unknown keys, at every object.
    std::vector<std::string> objs = {""};
    for (const auto& p : ptrs) {
      for (auto pos = p.find('/', 1); pos != std::string::npos; pos = p.find('/', pos + 1)) objs.push_back(p.substr(0, pos));
    }
    for (const auto& o : objs) {
      const json::json_pointer jp(o);
      const json& node = base.at(jp);
      if (!node.is_object()) continue;
      json extra = base;
      extra[jp]["no_such_key_mm"] = 1;
      mutants.emplace_back(o + "/no_such_key_mm added", extra);
      for (auto it = node.begin(); it != node.end(); ++it) {
        json m = base;
        m[jp].erase(it.key());
        mutants.emplace_back(o + "/" + it.key() + " removed", m);
      }
    }
    for (const auto& [label, doc] : mutants) {
      const std::string verdict = validate(doc, schema(), "");
      if (verdict.empty()) continue;  // the schema accepts it: nothing to check here
      ++rejected_by_schema;
      std::string why;
      EXPECT_TRUE(loader_rejects(doc, why)) << name << ": " << label << " (schema: " << verdict << ") loads";
    }
  }
  EXPECT_GT(rejected_by_schema, 500u);
}
