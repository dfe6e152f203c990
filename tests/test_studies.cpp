#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/studies/reproduce.hpp"
#include "wheelleg/studies/study.hpp"

using namespace wheelleg;

namespace {
// Values agree: numbers within a relative 1e-9, everything else exactly; recursive.
bool same_value(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) {
    double x = a.get<double>(), y = b.get<double>();
    return std::fabs(x - y) <= 1e-9 * std::max(1.0, std::fabs(x));
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!same_value(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}
}  // namespace

TEST(Studies, EveryBuiltinProblemRunsAndRoundTrips) {
  auto problems = builtin_files_under("problems/");
  ASSERT_FALSE(problems.empty());
  for (const auto& path : problems) {
    auto doc = io::parse_json_text(builtin_file_or_throw(path), path);
    // JSON round trip: dump and re-parse gives the same document and the same result.
    auto again = nlohmann::json::parse(doc.dump());
    EXPECT_EQ(doc, again) << path;
    auto a = run_problem(doc, path, "", "");
    auto b = run_problem(again, path, "", "");
    EXPECT_EQ(a.result.dump(), b.result.dump()) << path << ": not deterministic";
    ASSERT_EQ(a.claims.size(), b.claims.size());
  }
}

TEST(Studies, ProblemValidationNamesPaths) {
  auto doc = nlohmann::json::parse(
      R"({"schema": "wheelleg.problem/1", "study": "specific_resistance", "robot": "swhegpro",
          "parameters": {"runs": [{"id": "x", "power_w": 1, "velocity_m_s": -1}]}})");
  try {
    run_problem(doc, "p.json", "", "");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "p.json: /parameters/runs/0/velocity_m_s: expected a positive number, got -1");
  }
  doc["robot"] = "missing-robot.json";
  EXPECT_THROW(run_problem(doc, "p.json", "/nonexistent", ""), InputError);
}

// Every claim passes except the documented disagreements between the paper and our models
// (docs/paper-notes.md), which must keep failing: a change in either direction is news.
TEST(Studies, ReproduceClaimsMatchExpectations) {
  const std::set<std::string> known_disagreements = {
      "rodlength.little_adjustment.type_ranges",  // paper-notes §11: 8 mm at the 240 x 135 corner
      "rim.spec.max_radius",                      // paper-notes §13: 162.7 mm at the assumed 30 mm stroke
      "rim.module_centre.max",                    // paper-notes §13: 14.1 cm exceeds the 13 cm max radius
      // paper-notes §14: the MuJoCo model (assumed contact, inertia, servo) does not reproduce
      // the paper's Webots numbers; one set of assumptions, nothing tuned per claim.
      "sim.wheelbase.460",                        // 460 mm shakes less than 510 mm in MuJoCo
      "sim.wheelbase.560",                        // 560 mm shakes less than 510 mm in MuJoCo
      "sim.wheelbase.most_stable",                // 460 mm has the lowest DeltaJ_bar of the three
      "sim.stair.A1.D_bar",                       // A1 tips over (pitch beyond 60 deg) on the first step
      "sim.stair.A1.delta_J_bar",
      "sim.stair.A2.D_bar",                       // -5.7 deg against the paper's 0.22 deg
      "sim.stair.A2.delta_J_bar",                 // 3.3 deg against the paper's 6.39 deg
      // paper-notes §15: the friction climb model.
      "climb.t_aim.C2",                           // the contact creeps along the treads and wedges at step 36
      "climb.shrink.C1",                          // Delta-J at T_Aim is larger than fully opened (ratio 0.82)
      "climb.shrink.C2",                          // C2 does not climb fully opened nor at T_Aim
  };
  auto results = reproduce_results();
  ASSERT_GT(results.at("summary").at("total").get<int>(), 0);
  std::set<std::string> seen;
  for (const auto& c : results.at("claims")) {
    const std::string id = c.at("id").get<std::string>();
    EXPECT_TRUE(seen.insert(id).second) << "duplicate claim id " << id;
    EXPECT_EQ(c.at("pass").get<bool>(), known_disagreements.count(id) == 0) << c.dump();
  }
  for (const auto& id : known_disagreements) EXPECT_EQ(seen.count(id), 1u) << id;
  std::string md = render_report(results);
  EXPECT_NE(md.find("stair.slope.A1"), std::string::npos);
}

// reports/ is committed so readers see current results; it must match a fresh computation.
TEST(Studies, CommittedReportMatchesFreshComputation) {
  std::ifstream in(std::string(WHEELLEG_SOURCE_DIR) + "/reports/results.json");
  ASSERT_TRUE(in) << "reports/results.json is missing: run `make reproduce` and commit reports/";
  std::stringstream ss;
  ss << in.rdbuf();
  auto committed = nlohmann::json::parse(ss.str());
  auto fresh = reproduce_results();
  ASSERT_EQ(committed.at("claims").size(), fresh.at("claims").size())
      << "claim set changed: run `make reproduce` and commit reports/";
  for (std::size_t i = 0; i < fresh.at("claims").size(); ++i) {
    const auto& f = fresh.at("claims")[i];
    const auto& c = committed.at("claims")[i];
    EXPECT_EQ(f.at("id"), c.at("id"));
    EXPECT_TRUE(same_value(f.at("computed_value"), c.at("computed_value")))
        << f.at("id") << ": fresh " << f.at("computed_value") << " vs committed " << c.at("computed_value");
    EXPECT_EQ(f.at("pass"), c.at("pass")) << f.at("id");
  }
  EXPECT_EQ(committed.at("robots"), fresh.at("robots"));

  // Figures (issue 12): every committed figure and its CSV byte-identical to a fresh one, and
  // the reports that embed them. The SWheg J(t) figures need the shared logs folder.
  const std::string logs = std::string(WHEELLEG_SHARED_DIR) + "/data/swheg-logs";
  const bool have_logs = std::filesystem::is_directory(logs);
  const FigureSet figures = make_figures(fresh, have_logs ? logs : "");
  const std::string dir = std::string(WHEELLEG_SOURCE_DIR) + "/reports/";
  auto slurp = [](const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream b;
    b << f.rdbuf();
    return f ? b.str() : std::string("<missing " + path + ">");
  };
  ASSERT_GE(figures.figures.size(), 8u);
  for (const auto& f : figures.figures) {
    EXPECT_EQ(slurp(dir + "figures/" + f.name + ".svg"), f.svg)
        << "figures/" << f.name << ".svg differs: run `make reproduce` and commit reports/";
    for (const auto& [name, content] : f.data)
      EXPECT_EQ(slurp(dir + "figures/" + name), content) << "figures/" << name << " differs";
  }
  if (have_logs) {
    EXPECT_EQ(slurp(dir + "report.md"), render_report(fresh, &figures)) << "report.md differs";
    EXPECT_EQ(slurp(dir + "report.html"), render_report_html(fresh, figures)) << "report.html differs";
  }
}

TEST(Studies, FiguresAreDeterministicAndDrawn) {
  const auto results = reproduce_results();
  const FigureSet a = make_figures(results, "");
  const FigureSet b = make_figures(results, "");
  ASSERT_EQ(a.figures.size(), b.figures.size());
  ASSERT_EQ(a.notes.size(), 1u);  // the SWheg logs were not asked for: a stated line instead
  for (std::size_t i = 0; i < a.figures.size(); ++i) {
    EXPECT_EQ(a.figures[i].svg, b.figures[i].svg) << a.figures[i].name;
    EXPECT_NE(a.figures[i].svg.find("<path"), std::string::npos) << a.figures[i].name;
    EXPECT_FALSE(a.figures[i].data.empty()) << a.figures[i].name;
    // No time stamps: gnuplot's SVG terminal writes none, and neither do the drawings.
    EXPECT_EQ(a.figures[i].svg.find("Date"), std::string::npos) << a.figures[i].name;
  }
  const std::string md = render_report(results, &a);
  EXPECT_EQ(md.rfind("# wheelleg reproduction report\n\n## Summary\n", 0), 0u);
  EXPECT_NE(md.find("](figures/pro3_outline.svg)"), std::string::npos);
  const std::string html = render_report_html(results, a);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://www.w3.org/1999/xlink\" href"), std::string::npos);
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
    EXPECT_TRUE(p.compare_with_paper) << p.name << ": every built-in problem is a paper problem";
    EXPECT_FALSE(p.description.empty()) << p.name;
  }
}
