#include <cmath>

#include <gtest/gtest.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/studies/claims.hpp"
#include "wheelleg/studies/study.hpp"

using namespace wheelleg;

TEST(Studies, ProblemValidationNamesPaths) {
  auto doc = nlohmann::json::parse(
      R"({"schema": "wheelleg.problem/1", "study": "specific_resistance", "robot": "swhegpro",
          "parameters": {"runs": [{"id": "x", "power_w": 1, "velocity_m_s": -1}]}})");
  try {
    run_problem(doc, "p.json", "", "");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "p.json: /parameters/runs/0/velocity_m_s: expected a number in [1e-06, 100], got -1");
  }
  doc["robot"] = "missing-robot.json";
  EXPECT_THROW(run_problem(doc, "p.json", "/nonexistent", ""), InputError);
}


// Claims (issue 12): the comparison decides pass, the JSON carries a number or a boolean.
TEST(Claims, ComparatorsDecideAndAreStated) {
  const Claim n = numeric_claim("x.n", "d", 510, 508.08, 5, "mm", "rounding", "src");
  EXPECT_TRUE(n.pass);
  EXPECT_FALSE(numeric_claim("x.n", "d", 510, 504.9, 5, "mm", "rounding", "src").pass);
  EXPECT_FALSE(numeric_claim("x.n", "d", 510, std::nan(""), 5, "mm", "rounding", "src").pass);
  const auto nj = claim_to_json(n);
  EXPECT_EQ(nj.at("comparator"), "within");
  EXPECT_DOUBLE_EQ(nj.at("computed_value").get<double>(), 508.08);
  EXPECT_EQ(nj.at("decided_by").at("text"), "computed_mm = 508.1, within 510 +- 5 mm: holds");
  EXPECT_TRUE(claim_to_json(numeric_claim("x.n", "d", 1, std::nan(""), 5, "mm", "r", "s")).at("computed_value").is_null());

  const Decision d{"retraction_from_full_mm", 0.8716, Comparator::AtMost, 5, 0, "mm", ""};
  EXPECT_TRUE(d.holds());
  EXPECT_EQ(d.text(), "retraction_from_full_mm = 0.8716, <= 5 mm: holds");
  Decision r{"max_riser_mm", 220, Comparator::InRange, 200, 220, "mm", ""};
  EXPECT_FALSE(r.holds());  // the upper end is exclusive
  r.value = 200;
  EXPECT_TRUE(r.holds());
  EXPECT_FALSE((Decision{"q", std::nan(""), Comparator::AtLeast, 0, 0, "", ""}.holds()));
  EXPECT_FALSE((Decision{"q", 1, Comparator::Above, 1, 0, "", ""}.holds()));
  EXPECT_TRUE((Decision{"q", 1, Comparator::Below, 2, 0, "", ""}.holds()));

  const Claim b = bound_claim("x.b", "d", "statement", d, "why", "src", {{"extra", 1}});
  EXPECT_TRUE(b.pass);
  const auto bj = claim_to_json(b);
  EXPECT_EQ(bj.at("comparator"), "<=");
  EXPECT_EQ(bj.at("unit"), "mm");
  EXPECT_DOUBLE_EQ(bj.at("tolerance").get<double>(), 0.0);
  EXPECT_EQ(bj.at("details").at("extra"), 1);
  EXPECT_EQ(bj.at("kind"), "reproduction");

  // A yes/no claim: computed is the fact, pass compares it with the expectation.
  const Claim u = boolean_claim("x.u", "d", "B1 is unstable", false, flag_decision("climbs_and_settles", false, "wedged"),
                                "why", "src");
  EXPECT_TRUE(u.pass);
  EXPECT_EQ(claim_to_json(u).at("computed_value"), false);
  EXPECT_EQ(u.decided_by.text(), "climbs_and_settles = no; wedged");
  EXPECT_EQ(claim_to_json(consistency(u)).at("kind"), "consistency");
}

TEST(Studies, PaperVerdictsOnlyForThePapersOwnInputs) {
  const std::string path = "problems/stair_taxonomy.json";
  auto doc = io::parse_json_text(builtin_file_or_throw(path), path);
  // The built-in problem asks, and its inputs are the paper's: graded.
  const StudyOutput builtin = run_problem(doc, path, "", "");
  EXPECT_TRUE(builtin.compared_with_paper);
  EXPECT_FALSE(builtin.claims.empty());
  EXPECT_EQ(paper_problem_like(doc), "stair_taxonomy");
  // A user's copy with another stair keeps asking, but the paper's numbers are not its own.
  auto mine = doc;
  mine["parameters"]["stairs"][0]["tread_mm"] = 280;
  mine["parameters"]["stairs"][0]["riser_mm"] = 170;
  const StudyOutput copy = run_problem(mine, "mine.json", "", "");
  EXPECT_FALSE(copy.compared_with_paper);
  EXPECT_TRUE(copy.claims.empty());
  EXPECT_NE(copy.paper_comparison.find("not applicable"), std::string::npos) << copy.paper_comparison;
  EXPECT_FALSE(copy.result.empty());
  // The same inputs without the request: results, no verdicts.
  auto unasked = doc;
  unasked.erase("compare_with_paper");
  const StudyOutput quiet = run_problem(unasked, "mine.json", "", "");
  EXPECT_TRUE(quiet.claims.empty());
  EXPECT_NE(quiet.paper_comparison.find("not requested"), std::string::npos);
  EXPECT_EQ(quiet.result.dump(), builtin.result.dump());
}

TEST(Studies, BuiltinProblemsListed) {
  const auto list = builtin_problems();
  EXPECT_EQ(list.size(), builtin_files_under("problems/").size());
  for (const auto& p : list) {
    EXPECT_FALSE(p.name.empty());
    EXPECT_EQ(p.name.find('/'), std::string::npos) << p.name;
    // The paper problems are compared with the paper; the design examples (issue 13) are the
    // toolkit's own questions and only set their optimum beside the paper's design.
    if (p.study != "design") {
      EXPECT_TRUE(p.compare_with_paper) << p.name << ": every built-in study problem is a paper problem";
    }
    EXPECT_FALSE(p.description.empty()) << p.name;
  }
}
