// Tests of `wheelleg reproduce`'s output. They read the one reproduce run of this ctest
// invocation (test `reproduce_fixture`, FIXTURES_SETUP reproduce, written to
// WHEELLEG_REPRODUCE_DIR) instead of each computing it again (issue 12: one ~65 s run, not
// five). Determinism is checked against a second computation: the committed reports/ (another
// run, in another process) must equal the fixture byte for byte, results.json included. The
// problems are not re-run here: that was a second full reproduce (a quarter of the suite's CPU
// time, and most of the sanitizer build's) that checked what the byte comparison checks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/io/replay_writer.hpp"
#include "wheelleg/studies/reproduce.hpp"
#include "wheelleg/studies/study.hpp"

using namespace wheelleg;

namespace {
const std::string kFixture = WHEELLEG_REPRODUCE_DIR;
const std::string kSource = WHEELLEG_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream b;
  b << f.rdbuf();
  return f ? b.str() : std::string("<missing " + path + ">");
}

// The fixture's results.json, parsed once per test process.
const nlohmann::json& fixture_results() {
  static const nlohmann::json doc = [] {
    const std::string path = kFixture + "/results.json";
    if (!std::filesystem::exists(path))
      throw std::runtime_error(path + " is missing: run the tests through ctest (fixture reproduce_fixture) or "
                               "`wheelleg reproduce --out " + kFixture + "` from the source folder");
    return nlohmann::json::parse(slurp(path));
  }();
  return doc;
}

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

const nlohmann::json& study_of(const nlohmann::json& results, const std::string& study) {
  for (const auto& s : results.at("studies"))
    if (s.at("study") == study) return s.at("result");
  throw std::runtime_error("no study " + study);
}

std::set<std::string> documented_ids() {
  std::set<std::string> ids;
  for (const auto& e : paper_data("documented_disagreements").at("disagreements")) ids.insert(e.at("id").get<std::string>());
  return ids;
}
}  // namespace

// Every claim passes except the documented disagreements between the paper and our models
// (data/paper/documented_disagreements.json, explained in docs/paper-notes.md), which must
// keep failing: a change in either direction is news.
TEST(Report, ClaimsMatchDocumentedDisagreements) {
  const auto& results = fixture_results();
  const std::set<std::string> documented = documented_ids();
  ASSERT_FALSE(documented.empty());
  ASSERT_GT(results.at("summary").at("total").get<int>(), 0);
  std::set<std::string> seen, failing;
  for (const auto& c : results.at("claims")) {
    const std::string id = c.at("id").get<std::string>();
    EXPECT_TRUE(seen.insert(id).second) << "duplicate claim id " << id;
    if (!c.at("pass").get<bool>()) failing.insert(id);
    EXPECT_EQ(c.at("documented").get<bool>(), documented.count(id) == 1) << id;
  }
  EXPECT_EQ(failing, documented) << "the set of failing claims changed: fix the regression, or update "
                                    "data/paper/documented_disagreements.json and docs/paper-notes.md";
  const auto& s = results.at("summary");
  EXPECT_EQ(s.at("unexpected_disagreements").get<int>(), 0) << s.dump();
  EXPECT_TRUE(s.at("documented_but_passing").empty()) << s.dump();
  EXPECT_TRUE(s.at("documented_but_missing").empty()) << s.dump();
  EXPECT_EQ(s.at("documented_disagreements").get<std::size_t>(), documented.size());
  // The verdict line of `make reproduce` (issue 10).
  const std::string line = reproduce_verdict_line(results);
  EXPECT_NE(line.find(std::to_string(documented.size()) + " disagree as documented in docs/paper-notes.md"),
            std::string::npos) << line;
  EXPECT_NE(line.find("(0 disagree unexpectedly;"), std::string::npos) << line;
}

// Issue 12: every claim states a number (or a boolean), its unit, the comparison, why that
// tolerance, and for qualitative claims the quantity that decided it.
TEST(Report, EveryClaimStatesItsComparison) {
  const std::set<std::string> comparators = {"within", ">=", "<=", ">", "<", "in", "equals"};
  int consistency = 0, reproduction = 0;
  for (const auto& c : fixture_results().at("claims")) {
    const std::string id = c.at("id").get<std::string>();
    const auto& v = c.at("computed_value");
    EXPECT_TRUE(v.is_number() || v.is_boolean() || (v.is_null() && !c.at("pass").get<bool>()))
        << id << ": computed_value " << v.dump();
    const std::string cmp = c.at("comparator").get<std::string>();
    EXPECT_TRUE(comparators.count(cmp)) << id << ": comparator " << cmp;
    EXPECT_FALSE(c.at("tolerance_reason").get<std::string>().empty()) << id << ": no reason for the tolerance";
    if (cmp == "within") {
      EXPECT_TRUE(c.at("paper_value").is_number()) << id;
      EXPECT_GT(c.at("tolerance").get<double>(), 0.0) << id;
    } else {
      EXPECT_EQ(c.at("tolerance").get<double>(), 0.0) << id << ": a tolerance only for 'within'";
    }
    if (v.is_boolean()) {
      EXPECT_TRUE(c.at("unit").get<std::string>().empty()) << id << ": a unit on a yes/no value";
    }
    const auto& d = c.at("decided_by");
    EXPECT_FALSE(d.at("quantity").get<std::string>().empty()) << id;
    EXPECT_FALSE(d.at("text").get<std::string>().empty()) << id;
    EXPECT_TRUE(d.at("value").is_number() || d.at("value").is_null()) << id;
    // The decision is the claim's: a numeric claim passes exactly when its rule holds.
    if (!v.is_boolean()) {
      EXPECT_EQ(d.at("holds").get<bool>(), c.at("pass").get<bool>()) << id;
    }
    (c.at("kind") == "consistency" ? consistency : reproduction) += 1;
  }
  EXPECT_GT(consistency, 0);
  EXPECT_GT(reproduction, consistency);
  // The issue's examples of consistency checks: the gait table and the stair labels.
  for (const auto& c : fixture_results().at("claims")) {
    const std::string id = c.at("id").get<std::string>();
    if (id.rfind("gait.", 0) == 0 || id.rfind("stair.type.", 0) == 0) {
      EXPECT_EQ(c.at("kind"), "consistency") << id;
    }
  }
}

// Each documented disagreement names a section that exists in docs/paper-notes.md, and the
// report links to it by GitHub's anchor.
TEST(Report, FailingClaimsLinkTheirPaperNotesSection) {
  std::set<std::string> headings;
  std::istringstream notes(slurp(kSource + "/docs/paper-notes.md"));
  for (std::string l; std::getline(notes, l);)
    if (l.rfind("## ", 0) == 0) headings.insert(l.substr(3));
  const std::string md = slurp(kFixture + "/report.md");
  const auto& doc = paper_data("documented_disagreements");
  for (const auto& e : doc.at("disagreements")) {
    const std::string sec = e.at("section").get<std::string>();
    EXPECT_EQ(headings.count(sec), 1u) << e.at("id") << ": no heading '## " << sec << "' in docs/paper-notes.md";
    EXPECT_FALSE(e.at("why").get<std::string>().empty());
    const std::string para = "**`" + e.at("id").get<std::string>() + "`**";
    const auto at = md.find(para);
    ASSERT_NE(at, std::string::npos) << e.at("id") << ": no paragraph in report.md";
    const auto end = md.find("\n\n", at);
    EXPECT_NE(md.substr(at, end - at).find("(../docs/paper-notes.md#" + markdown_anchor(sec) + ")"), std::string::npos)
        << md.substr(at, end - at);
  }
  for (const auto& f : doc.at("findings")) EXPECT_EQ(headings.count(f.at("section").get<std::string>()), 1u);
  EXPECT_EQ(doc.at("findings").size(), 3u);
  EXPECT_EQ(markdown_anchor("11. SWhegPro3 push-rod extension: T(x), T_Aim and the solver"),
            "11-swhegpro3-push-rod-extension-tx-t_aim-and-the-solver");
}

// reports/ is committed so readers see current results; it must match a fresh computation
// (the fixture): every claim's value (relative 1e-9) and verdict, and byte for byte the figures
// with their CSV, report.md and report.html.
TEST(Report, CommittedReportMatchesFreshComputation) {
  const std::string committed_dir = kSource + "/reports/";
  const std::string fresh_dir = kFixture + "/";
  const auto committed = nlohmann::json::parse(slurp(committed_dir + "results.json"));
  const auto& fresh = fixture_results();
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
  // The same input gives the same bytes on every run: the whole results document, every
  // study's full result included, as the committed run wrote it.
  EXPECT_TRUE(slurp(committed_dir + "results.json") == slurp(fresh_dir + "results.json"))
      << "results.json differs from the committed one: run `make reproduce` and commit reports/";
  // The J(t) figures need the shared logs folder; without it the fixture leaves them out and
  // says so in the report, so the report and the figure list can only be compared with it.
  const bool have_logs = std::filesystem::is_directory(std::string(WHEELLEG_SHARED_DIR) + "/data/swheg-logs");
  std::set<std::string> fresh_files;
  for (const auto& e : std::filesystem::directory_iterator(fresh_dir + "figures"))
    fresh_files.insert(e.path().filename().string());
  ASSERT_GE(fresh_files.size(), 16u);
  for (const auto& name : fresh_files)
    EXPECT_EQ(slurp(committed_dir + "figures/" + name), slurp(fresh_dir + "figures/" + name))
        << "figures/" << name << " differs: run `make reproduce` and commit reports/";
  // The replays' data (issue 23), byte for byte and file for file.
  std::set<std::string> fresh_replays, committed_replays;
  for (const auto& e : std::filesystem::directory_iterator(fresh_dir + "replays")) fresh_replays.insert(e.path().filename().string());
  if (std::filesystem::is_directory(committed_dir + "replays"))
    for (const auto& e : std::filesystem::directory_iterator(committed_dir + "replays"))
      committed_replays.insert(e.path().filename().string());
  EXPECT_EQ(committed_replays, fresh_replays) << "replay set changed: run `make reproduce` and commit reports/";
  for (const auto& name : fresh_replays)
    EXPECT_EQ(slurp(committed_dir + "replays/" + name), slurp(fresh_dir + "replays/" + name))
        << "replays/" << name << " differs: run `make reproduce` and commit reports/";
  if (have_logs) {
    std::set<std::string> committed_files;
    for (const auto& e : std::filesystem::directory_iterator(committed_dir + "figures"))
      committed_files.insert(e.path().filename().string());
    EXPECT_EQ(committed_files, fresh_files) << "figure set changed: run `make reproduce` and commit reports/";
    EXPECT_EQ(slurp(committed_dir + "report.md"), slurp(fresh_dir + "report.md")) << "report.md differs";
    EXPECT_EQ(slurp(committed_dir + "report.html"), slurp(fresh_dir + "report.html")) << "report.html differs";
  }
  // What the fixture wrote is what the renderers make of its results.
  EXPECT_EQ(slurp(fresh_dir + "report.md").rfind("# wheelleg reproduction report\n\n## Summary\n", 0), 0u);
}

// The figures of one results document are the same bytes twice, drawn, and without stamps.
TEST(Report, FiguresAreDeterministicAndDrawn) {
  const auto& results = fixture_results();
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
    // The same figure as the fixture's (made from the same results in another process).
    EXPECT_EQ(a.figures[i].svg, slurp(kFixture + "/figures/" + a.figures[i].name + ".svg")) << a.figures[i].name;
  }
  const std::string md = render_report(results, &a);
  EXPECT_EQ(md.rfind("# wheelleg reproduction report\n\n## Summary\n", 0), 0u);
  EXPECT_NE(md.find("](figures/pro3_outline.svg)"), std::string::npos);
  EXPECT_NE(md.find("\n## Consistency checks\n"), std::string::npos);
  EXPECT_NE(md.find("The three most important findings:\n\n1. "), std::string::npos);
  const std::string html = render_report_html(results, a);
  // The figures need no script: the only scripts are the replays' data and their player, after
  // the figures (issue 23), and the page may load nothing.
  const auto replays_at = html.find("<h2 id=\"replays\">");
  ASSERT_NE(replays_at, std::string::npos);
  EXPECT_GT(html.find("<script"), replays_at);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
  EXPECT_EQ(html.find("http://www.w3.org/1999/xlink\" href"), std::string::npos);
  EXPECT_NE(html.find("<h2>Consistency checks</h2>"), std::string::npos);
  // Each paper stair of the MuJoCo study: its kinematic climb beside its run; then the strokes.
  ASSERT_EQ(a.replays.size(), b.replays.size());
  std::size_t stairs = 0;
  for (const auto& st : study_of(results, "sim_stairs").at("stairs")) {
    const std::string id = st.at("id").get<std::string>();
    ASSERT_LT(stairs, a.replays.size());
    EXPECT_EQ(a.replays[stairs].id, "replays-" + id);
    ASSERT_EQ(a.replays[stairs].replays.size(), 2u);
    EXPECT_TRUE(a.replays[stairs].replays[0].scene2d.has_value()) << id;
    EXPECT_TRUE(a.replays[stairs].replays[1].scene3d.has_value()) << id;
    ++stairs;
  }
  EXPECT_EQ(stairs, 5u);
  EXPECT_EQ(a.replays.back().id, "replays-stroke");
  for (std::size_t i = 0; i < a.replays.size(); ++i)
    for (std::size_t k = 0; k < a.replays[i].replays.size(); ++k) {
      const auto& r = a.replays[i].replays[k];
      EXPECT_EQ(io::replay_element(r), io::replay_element(b.replays[i].replays[k])) << r.id;
      EXPECT_NE(html.find(io::replay_element(r)), std::string::npos) << r.id;
      // The CSV beside the report is the replay's own table.
      EXPECT_EQ(slurp(kFixture + "/replays/" + r.id + ".csv"), io::replay_table_csv(r.table)) << r.id;
      EXPECT_NE(md.find("(replays/" + r.id + ".csv)"), std::string::npos) << r.id;
    }
}

// Every built-in problem round-trips through JSON unchanged and is in the fixture's results
// with its claims. One ctest test per problem.
class ProblemRun : public ::testing::TestWithParam<std::string> {};

TEST_P(ProblemRun, RoundTripsAndIsInTheFixture) {
  const std::string path = GetParam();
  auto doc = io::parse_json_text(builtin_file_or_throw(path), path);
  auto again = nlohmann::json::parse(doc.dump());
  ASSERT_EQ(doc, again) << path;
  const nlohmann::json* fixture = nullptr;
  for (const auto& s : fixture_results().at("studies"))
    if (s.at("problem") == path) fixture = &s;
  ASSERT_NE(fixture, nullptr) << path << " is not in the fixture's results";
  EXPECT_EQ(fixture->at("study"), doc.at("study")) << path;
  std::size_t claims = 0;
  for (const auto& c : fixture_results().at("claims")) claims += c.at("problem") == path ? 1 : 0;
  EXPECT_EQ(claims, fixture->at("claims").get<std::size_t>()) << path;
  EXPECT_FALSE(fixture->at("result").empty()) << path;
}

INSTANTIATE_TEST_SUITE_P(Builtin, ProblemRun, ::testing::ValuesIn(builtin_files_under("problems/")),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string n = std::filesystem::path(param_info.param).stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
