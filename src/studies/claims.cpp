#include "wheelleg/studies/claims.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/json_reader.hpp"

namespace wheelleg {

std::string to_string(Comparator c) {
  switch (c) {
    case Comparator::Within: return "within";
    case Comparator::AtLeast: return ">=";
    case Comparator::AtMost: return "<=";
    case Comparator::Above: return ">";
    case Comparator::Below: return "<";
    case Comparator::InRange: return "in";
    case Comparator::Equals: return "equals";
  }
  return "?";
}

std::string to_string(ClaimKind k) { return k == ClaimKind::Consistency ? "consistency" : "reproduction"; }

namespace {
std::string num4(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "none" : (v > 0 ? "inf" : "-inf");
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace

bool Decision::holds() const {
  if (std::isnan(value)) return false;
  switch (comparator) {
    case Comparator::Within: return std::fabs(value - bound) <= bound_hi;
    case Comparator::AtLeast: return value >= bound;
    case Comparator::AtMost: return value <= bound;
    case Comparator::Above: return value > bound;
    case Comparator::Below: return value < bound;
    case Comparator::InRange: return value >= bound && value < bound_hi;
    case Comparator::Equals: return value == bound;
  }
  return false;
}

std::string Decision::text() const {
  if (flag) return quantity + " = " + (value == 1.0 ? "yes" : "no") + (note.empty() ? "" : "; " + note);
  const std::string u = unit.empty() ? "" : " " + unit;
  std::string rule;
  switch (comparator) {
    case Comparator::Within: rule = "within " + num4(bound) + " +- " + num4(bound_hi) + u; break;
    case Comparator::AtLeast: rule = ">= " + num4(bound) + u; break;
    case Comparator::AtMost: rule = "<= " + num4(bound) + u; break;
    case Comparator::Above: rule = "> " + num4(bound) + u; break;
    case Comparator::Below: rule = "< " + num4(bound) + u; break;
    case Comparator::InRange: rule = "in [" + num4(bound) + ", " + num4(bound_hi) + ")" + u; break;
    case Comparator::Equals: rule = "= " + num4(bound) + u + " required"; break;
  }
  std::string s = quantity + " = " + num4(value) + (comparator == Comparator::Equals ? u + ", " : ", ") + rule + ": " +
                  (holds() ? "holds" : "does not hold");
  if (!note.empty()) s += "; " + note;
  return s;
}

nlohmann::json Decision::to_json() const {
  nlohmann::json j = {{"quantity", quantity}, {"value", io::number_or_null(value)}, {"comparator", to_string(comparator)},
                      {"bound", bound},       {"unit", unit},                {"holds", holds()},
                      {"text", text()}};
  if (comparator == Comparator::Within) j["tolerance"] = bound_hi;
  if (comparator == Comparator::InRange) j["bound_hi"] = bound_hi;
  return j;
}

Decision flag_decision(std::string quantity, bool value, std::string note) {
  Decision d;
  d.quantity = std::move(quantity);
  d.value = value ? 1.0 : 0.0;
  d.comparator = Comparator::Equals;
  d.bound = 1.0;
  d.note = std::move(note);
  d.flag = true;
  return d;
}

Claim numeric_claim(std::string id, std::string description, double paper, double computed, double tolerance,
                    std::string unit, std::string tolerance_reason, std::string source) {
  Claim c;
  c.id = std::move(id);
  c.description = std::move(description);
  c.paper_value = paper;
  c.computed_value = io::number_or_null(computed);
  c.unit = unit;
  c.comparator = Comparator::Within;
  c.tolerance = tolerance;
  c.tolerance_reason = std::move(tolerance_reason);
  c.decided_by = Decision{"computed_" + (unit.empty() ? std::string("value") : unit), computed, Comparator::Within,
                          paper, tolerance, unit, ""};
  c.pass = c.decided_by.holds();
  c.source = std::move(source);
  return c;
}

Claim bound_claim(std::string id, std::string description, std::string paper_statement, Decision d,
                  std::string bound_reason, std::string source, nlohmann::json details) {
  Claim c;
  c.id = std::move(id);
  c.description = std::move(description);
  c.paper_value = std::move(paper_statement);
  c.computed_value = io::number_or_null(d.value);
  c.unit = d.unit;
  c.comparator = d.comparator;
  c.tolerance = d.comparator == Comparator::Within ? d.bound_hi : 0.0;
  c.tolerance_reason = std::move(bound_reason);
  c.pass = d.holds();
  c.decided_by = std::move(d);
  c.details = std::move(details);
  c.source = std::move(source);
  return c;
}

Claim boolean_claim(std::string id, std::string description, std::string paper_statement, bool expected, Decision d,
                    std::string bound_reason, std::string source, nlohmann::json details) {
  Claim c;
  c.id = std::move(id);
  c.description = std::move(description);
  c.paper_value = std::move(paper_statement);
  c.computed_value = d.holds();
  c.comparator = Comparator::Equals;
  c.tolerance_reason = std::move(bound_reason);
  c.pass = d.holds() == expected;
  c.details = std::move(details);
  c.details["expected"] = expected;
  c.decided_by = std::move(d);
  c.source = std::move(source);
  return c;
}

Claim consistency(Claim c) {
  c.kind = ClaimKind::Consistency;
  return c;
}

nlohmann::json claim_to_json(const Claim& c) {
  return {{"id", c.id},
          {"description", c.description},
          {"kind", to_string(c.kind)},
          {"paper_value", c.paper_value},
          {"computed_value", c.computed_value},
          {"unit", c.unit},
          {"comparator", to_string(c.comparator)},
          {"tolerance", c.tolerance},
          {"tolerance_reason", c.tolerance_reason},
          {"decided_by", c.decided_by.to_json()},
          {"details", c.details},
          {"pass", c.pass},
          {"source", c.source}};
}

const nlohmann::json& paper_data(const std::string& name) {
  static std::mutex mu;
  static std::map<std::string, nlohmann::json> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  std::string path = "data/paper/" + name + ".json";
  auto doc = io::parse_json_text(builtin_file_or_throw(path), path);
  return cache.emplace(name, std::move(doc)).first->second;
}

}  // namespace wheelleg
