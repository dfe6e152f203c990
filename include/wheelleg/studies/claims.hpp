#pragma once
/// @file claims.hpp
/// A claim sets one statement of the paper beside the number our models compute, with the
/// comparison that decides it.
///
/// Every claim has
/// - `computed_value`: a number (with `unit`) or a boolean; null only when the computation
///   gave no value (then the claim fails and `details` says why);
/// - a comparator: "within" (|computed - paper| <= tolerance), ">=", "<=", ">", "<", "in"
///   ([bound, bound_hi)) or "equals";
/// - `tolerance_reason`: why this tolerance or bound (the paper's rounding, a model limit,
///   a problem-file assumption);
/// - `decided_by`: the computed quantity and the rule, e.g. `retraction_from_full_mm = 0.87 <= 5 mm`;
/// - `kind`: "reproduction" (a number or statement of the paper we compute independently) or
///   "consistency" (a check that merely restates an input: a table read off the paper, a
///   boundary rule chosen to keep the paper's labels, a solver meeting its own target);
/// - `details`: supporting values, never used to decide the claim.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wheelleg {

enum class Comparator { Within, AtLeast, AtMost, Above, Below, InRange, Equals };
/// "within", ">=", "<=", ">", "<", "in", "equals" (the results.json spelling).
std::string to_string(Comparator c);

enum class ClaimKind { Reproduction, Consistency };
std::string to_string(ClaimKind k);  ///< "reproduction" or "consistency"

/// The computed quantity that decides a claim and the rule it must meet.
struct Decision {
  std::string quantity;           ///< named with its unit: "retraction_from_full_mm"
  double value = 0;               ///< NaN when the computation gave no value (never holds)
  Comparator comparator = Comparator::AtMost;
  double bound = 0;               ///< the threshold; Within: the reference; InRange: lower end
  double bound_hi = 0;            ///< Within: the tolerance; InRange: upper end (exclusive)
  std::string unit;               ///< "mm", "deg", "" for ratios and counts
  std::string note;               ///< optional context appended to the text ("" = none)
  bool flag = false;              ///< a yes/no fact: value 1 or 0, rule "equals 1"

  /// Whether value meets the rule (false for a NaN value).
  bool holds() const;
  /// "retraction_from_full_mm = 0.8716, <= 5 mm: holds" (4 significant digits), then
  /// "; note". A flag reads "climbs_and_settles = yes; note".
  std::string text() const;
  nlohmann::json to_json() const;
};

/// A yes/no fact as a quantity: value 1 (true) or 0 (false), rule "equals 1".
Decision flag_decision(std::string quantity, bool value, std::string note = "");

struct Claim {
  std::string id;                 ///< dotted, readable: "stair.slope.A1", "sr.wheeled.flat"
  std::string description;        ///< what we compute
  ClaimKind kind = ClaimKind::Reproduction;
  nlohmann::json paper_value;     ///< the paper's number, or its statement (string)
  nlohmann::json computed_value;  ///< number or boolean; null when no value was computed
  std::string unit;               ///< of computed_value: "deg", "mm", "kg", "" (dimensionless)
  Comparator comparator = Comparator::Within;
  double tolerance = 0;           ///< Within: absolute tolerance in `unit`; otherwise 0
  std::string tolerance_reason;   ///< why this tolerance or bound
  Decision decided_by;
  nlohmann::json details = nlohmann::json::object();
  bool pass = false;
  std::string source;             ///< where in the paper: "Table 'Selected Stair Cases'"
};

/// pass = |computed - paper| <= tolerance (computed finite). A NaN computed value is
/// written as null.
Claim numeric_claim(std::string id, std::string description, double paper, double computed, double tolerance,
                    std::string unit, std::string tolerance_reason, std::string source);

/// A statement of the paper decided by one computed number against a bound: computed_value
/// = d.value (unit d.unit), pass = d.holds().
Claim bound_claim(std::string id, std::string description, std::string paper_statement, Decision d,
                  std::string bound_reason, std::string source, nlohmann::json details = nlohmann::json::object());

/// A yes/no statement of the paper: computed_value = d.holds(), pass = (d.holds() == expected).
/// `d` is the quantity that decides the fact, e.g. a climb's steady residual.
Claim boolean_claim(std::string id, std::string description, std::string paper_statement, bool expected, Decision d,
                    std::string bound_reason, std::string source, nlohmann::json details = nlohmann::json::object());

/// Marks a claim as an internal consistency check (restates an input) rather than a
/// reproduction of the paper.
Claim consistency(Claim c);

nlohmann::json claim_to_json(const Claim& c);

/// Paper reference data (data/paper/<name>.json, embedded). For comparison only: no model
/// reads it to produce a result.
const nlohmann::json& paper_data(const std::string& name);

}  // namespace wheelleg
