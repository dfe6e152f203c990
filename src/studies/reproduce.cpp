#include "wheelleg/studies/reproduce.hpp"

#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "wheelleg/errors.hpp"
#include "wheelleg/design/report.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/replay_writer.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/studies/study.hpp"
#include "wheelleg/version.hpp"

namespace wheelleg {

namespace {
// data/paper/documented_disagreements.json: id -> entry.
std::map<std::string, nlohmann::json> documented_disagreements() {
  std::map<std::string, nlohmann::json> m;
  for (const auto& e : paper_data("documented_disagreements").at("disagreements")) m[e.at("id").get<std::string>()] = e;
  return m;
}
}  // namespace

std::string markdown_anchor(const std::string& heading) {
  std::string out;
  for (char ch : heading) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '_' || c == '-') out += static_cast<char>(std::tolower(c));
    else if (c == ' ') out += '-';
    else if (c >= 0x80) out += static_cast<char>(c);  // GitHub keeps non-ASCII letters
  }
  return out;
}

nlohmann::json reproduce_results(const ProgressFn& progress) {
  nlohmann::json doc;
  doc["tool"] = "wheelleg";
  doc["version"] = kVersion;
  doc["robots"] = nlohmann::json::array();
  for (const auto& name : io::builtin_robot_names()) {
    auto r = io::load_robot(name);
    doc["robots"].push_back({{"name", r.name}, {"source", r.source}, {"sha256", r.sha256}});
  }
  doc["studies"] = nlohmann::json::array();
  doc["claims"] = nlohmann::json::array();
  const auto documented = documented_disagreements();
  int passed = 0, total = 0, rep_total = 0, rep_passed = 0, con_total = 0, con_passed = 0, doc_fail = 0;
  std::vector<std::string> unexpected, documented_passing;
  std::set<std::string> seen;
  const auto problems = builtin_files_under("problems/");
  for (std::size_t pi = 0; pi < problems.size(); ++pi) {
    const auto& path = problems[pi];
    report_progress(progress, pi, problems.size(), path);
    auto doc_problem = io::parse_json_text(builtin_file_or_throw(path), path);
    StudyOutput out = run_problem(doc_problem, path, "", "");
    int study_passed = 0;
    for (const auto& c : out.claims) {
      auto j = claim_to_json(c);
      j["problem"] = path;
      const auto it = documented.find(c.id);
      j["documented"] = it != documented.end();
      if (it != documented.end()) {
        j["paper_notes_section"] = it->second.at("section");
        j["why"] = it->second.at("why");
      }
      doc["claims"].push_back(j);
      seen.insert(c.id);
      ++total;
      const bool rep = c.kind == ClaimKind::Reproduction;
      (rep ? rep_total : con_total) += 1;
      if (c.pass) {
        ++passed, ++study_passed;
        (rep ? rep_passed : con_passed) += 1;
        if (it != documented.end()) documented_passing.push_back(c.id);
      } else if (it != documented.end()) {
        ++doc_fail;
      } else {
        unexpected.push_back(c.id);
      }
    }
    doc["studies"].push_back({{"problem", path},
                              {"study", doc_problem.at("study")},
                              {"description", doc_problem.value("description", "")},
                              {"claims", out.claims.size()},
                              {"passed", study_passed},
                              {"result", out.result}});
  }
  std::vector<std::string> documented_missing;
  for (const auto& [id, e] : documented)
    if (!seen.count(id)) documented_missing.push_back(id);
  report_progress(progress, problems.size(), problems.size(), "");
  doc["summary"] = {{"total", total},
                    {"passed", passed},
                    {"failed", total - passed},
                    {"reproductions", {{"total", rep_total}, {"passed", rep_passed}}},
                    {"consistency_checks", {{"total", con_total}, {"passed", con_passed}}},
                    {"documented_disagreements", doc_fail},
                    {"unexpected_disagreements", unexpected.size()},
                    {"unexpected", unexpected},
                    {"documented_but_passing", documented_passing},
                    {"documented_but_missing", documented_missing}};
  return doc;
}

std::string reproduce_verdict_line(const nlohmann::json& results) {
  const auto& s = results.at("summary");
  const auto& con = s.at("consistency_checks");
  return std::to_string(s.at("reproductions").at("passed").get<int>()) + " claims reproduce, " +
         std::to_string(s.at("documented_disagreements").get<int>()) +
         " disagree as documented in docs/paper-notes.md (" +
         std::to_string(s.at("unexpected_disagreements").get<int>()) + " disagree unexpectedly; " +
         std::to_string(con.at("passed").get<int>()) + " of " + std::to_string(con.at("total").get<int>()) +
         " consistency checks pass)";
}

namespace {
std::string cell(const nlohmann::json& v) {
  if (v.is_number_float()) return io::format_number(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "none";
  std::string s = v.dump();
  return s;
}
std::string escape_md(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}
constexpr const char* kPaperNotes = "../docs/paper-notes.md";
// "section 11" linked to its heading in docs/paper-notes.md (Markdown).
std::string section_link_md(const std::string& section) {
  const std::string num = section.substr(0, section.find('.'));
  return "[paper-notes section " + num + "](" + kPaperNotes + "#" + markdown_anchor(section) + ")";
}
bool is_consistency(const nlohmann::json& c) { return c.at("kind") == "consistency"; }
bool any_failing(const nlohmann::json& results) {
  for (const auto& c : results.at("claims"))
    if (!c.at("pass").get<bool>()) return true;
  return false;
}
// Section introductions (Markdown; the HTML page renders them with html_inline).
constexpr const char* kConsistencyIntro =
    "These claims restate an input (a table read off the paper, a boundary rule chosen to keep the paper's "
    "labels, a solver meeting its own equation). They check the code's internal consistency, not the paper.";
constexpr const char* kReplaysIntro =
    "Each paper stair's kinematic climb beside its MuJoCo run, and the wheels over their push-rod strokes, as "
    "animations to scrub through: the exact wheel outline at every frame, the contacts by phase, pitch and J under the "
    "3-D view.";
constexpr const char* kFailingIntro =
    "A failing claim is a place where our models disagree with the paper. The documented ones are listed in "
    "`data/paper/documented_disagreements.json`.";

struct Summary {
  int total = 0, passed = 0, failed = 0, studies = 0, studies_all_pass = 0;
  std::vector<std::string> failing;  ///< ids
};
Summary summarise(const nlohmann::json& results) {
  Summary s;
  const auto& sum = results.at("summary");
  s.total = sum.at("total").get<int>();
  s.passed = sum.at("passed").get<int>();
  s.failed = sum.at("failed").get<int>();
  for (const auto& st : results.at("studies")) {
    ++s.studies;
    if (st.at("passed") == st.at("claims")) ++s.studies_all_pass;
  }
  for (const auto& c : results.at("claims"))
    if (!c.at("pass").get<bool>()) s.failing.push_back(c.at("id").get<std::string>());
  return s;
}
const nlohmann::json* claim_by_id(const nlohmann::json& results, const std::string& id) {
  for (const auto& c : results.at("claims"))
    if (c.at("id") == id) return &c;
  return nullptr;
}
// The 30-second summary, as Markdown list items (also rendered into the HTML page).
std::vector<std::string> summary_lines(const nlohmann::json& results, const FigureSet* figures) {
  const Summary s = summarise(results);
  const auto& sum = results.at("summary");
  std::vector<std::string> out;
  out.push_back(reproduce_verdict_line(results) + ".");
  const auto& rep = sum.at("reproductions");
  out.push_back("Reproductions: " + std::to_string(rep.at("passed").get<int>()) + " of " +
                std::to_string(rep.at("total").get<int>()) + " paper claims agree with our models. Consistency checks "
                "(claims that restate an input, listed apart below): " +
                std::to_string(sum.at("consistency_checks").at("passed").get<int>()) + " of " +
                std::to_string(sum.at("consistency_checks").at("total").get<int>()) + " pass.");
  out.push_back(std::to_string(s.studies_all_pass) + " of " + std::to_string(s.studies) +
                " studies reproduce every one of their claims.");
  if (!s.failing.empty()) {
    std::string ids;
    for (std::size_t i = 0; i < s.failing.size() && i < 8; ++i) ids += (i ? ", " : "") + ("`" + s.failing[i] + "`");
    if (s.failing.size() > 8) ids += ", ... (" + std::to_string(s.failing.size() - 8) + " more)";
    out.push_back("What does not reproduce: " + ids + "; each is explained under \"Claims that fail\" below.");
  }
  if (figures) {
    out.push_back(std::to_string(figures->figures.size()) + " figures, each with its data as CSV in `figures/`.");
    if (!figures->replays.empty()) {
      std::size_t n = 0;
      for (const auto& sec : figures->replays) n += sec.replays.size();
      out.push_back(std::to_string(n) + " replays (animations in `report.html`), each with its data as CSV in `replays/`.");
    }
    for (const auto& n : figures->notes) out.push_back(n);
  }
  return out;
}
// The three findings of data/paper/documented_disagreements.json ("findings"), each followed
// by the computed state of the claims it rests on.
std::vector<std::string> finding_lines(const nlohmann::json& results) {
  std::vector<std::string> out;
  const auto& f = paper_data("documented_disagreements");
  if (!f.contains("findings")) return out;
  for (const auto& e : f.at("findings")) {
    std::string l = e.at("text").get<std::string>() + " (";
    bool first = true;
    for (const auto& id : e.at("claims")) {
      const auto* c = claim_by_id(results, id.get<std::string>());
      l += (first ? "" : "; ") + ("`" + id.get<std::string>() + "` ") +
           (c ? (c->at("pass").get<bool>() ? "passes" : "fails") : std::string("missing"));
      first = false;
    }
    l += "; " + section_link_md(e.at("section").get<std::string>()) + ")";
    out.push_back(l);
  }
  return out;
}
std::string comparison_text(const nlohmann::json& c) { return c.at("decided_by").at("text").get<std::string>(); }
std::string computed_text(const nlohmann::json& c) {
  const auto& v = c.at("computed_value");
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return cell(v);
}
// One paragraph per failing claim: what we compute, why it differs, the paper-notes section.
std::string failing_paragraph_md(const nlohmann::json& c) {
  std::string p = "**`" + c.at("id").get<std::string>() + "`** (`" + c.at("problem").get<std::string>() + "`). We compute " +
                  c.at("description").get<std::string>() + ": " + comparison_text(c) + ". The paper: " +
                  cell(c.at("paper_value")) + ". ";
  if (c.at("documented").get<bool>())
    p += c.at("why").get<std::string>() + " See " + section_link_md(c.at("paper_notes_section").get<std::string>()) + ".";
  else
    p += "**Not documented**: this disagreement is new (a regression or a finding); it is not listed in "
         "`data/paper/documented_disagreements.json`.";
  return p;
}
void claims_table_md(std::ostringstream& md, const nlohmann::json& results, bool consistency) {
  md << "| id | claim | paper | computed | unit | comparison | why this tolerance | result | where in the paper |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : results.at("claims")) {
    if (is_consistency(c) != consistency) continue;
    md << "| `" << c.at("id").get<std::string>() << "` | " << escape_md(c.at("description").get<std::string>()) << " | "
       << escape_md(cell(c.at("paper_value"))) << " | " << escape_md(computed_text(c)) << " | "
       << c.at("unit").get<std::string>() << " | " << escape_md(comparison_text(c)) << " | "
       << escape_md(c.at("tolerance_reason").get<std::string>()) << " | "
       << (c.at("pass").get<bool>() ? "pass" : "**FAIL**") << " | " << escape_md(c.at("source").get<std::string>())
       << " |\n";
  }
}
}  // namespace

std::string render_report(const nlohmann::json& results, const FigureSet* figures) {
  std::ostringstream md;
  md << "# wheelleg reproduction report\n\n";
  md << "## Summary\n\n";
  for (const auto& l : summary_lines(results, figures)) md << "- " << l << "\n";
  md << "\nThe three most important findings:\n\n";
  int k = 0;
  for (const auto& l : finding_lines(results)) md << ++k << ". " << l << "\n";
  md << "\n";
  md << "Generated by `wheelleg reproduce` (wheelleg " << results.at("version").get<std::string>()
     << "). Every computed value comes from the models; the paper's values are read from "
        "`data/paper/` only to be compared. Each claim states the computed quantity that decides it, "
        "the comparison (within +- tolerance, >=, <=, >, <, in [lo, hi), equals), its unit and why "
        "that tolerance or bound.\n\n";
  if (figures && !figures->figures.empty()) {
    md << "## Figures\n\n";
    for (const auto& f : figures->figures) {
      md << "### " << f.title << "\n\n![" << f.title << "](figures/" << f.name << ".svg)\n\n" << f.caption
         << " Data: ";
      for (std::size_t i = 0; i < f.data.size(); ++i)
        md << (i ? ", " : "") << "[`" << f.data[i].first << "`](figures/" << f.data[i].first << ")";
      md << ".\n\n";
    }
  }
  if (figures && !figures->replays.empty()) {
    md << "## Replays\n\n" << kReplaysIntro << " They play in `report.html` (JavaScript, no network); each one's data "
          "is beside it in `replays/`.\n\n";
    for (const auto& sec : figures->replays) {
      md << "- [" << sec.heading << "](report.html#" << sec.id << "): ";
      for (std::size_t i = 0; i < sec.replays.size(); ++i)
        md << (i ? ", " : "") << sec.replays[i].title << " ([`" << sec.replays[i].id << ".csv`](replays/" << sec.replays[i].id << ".csv))";
      md << ".\n";
    }
    md << "\n";
  }
  md << "## Robots\n\n| robot | source | sha256 of robot file |\n|---|---|---|\n";
  for (const auto& r : results.at("robots")) {
    md << "| " << r.at("name").get<std::string>() << " | " << r.at("source").get<std::string>()
       << " | `" << r.at("sha256").get<std::string>() << "` |\n";
  }
  md << "\n## Studies\n\n| problem | study | claims | passed |\n|---|---|---|---|\n";
  for (const auto& s : results.at("studies")) {
    md << "| `" << s.at("problem").get<std::string>() << "` | " << s.at("study").get<std::string>()
       << " | " << s.at("claims") << " | " << s.at("passed") << " |\n";
  }
  md << "\n" << design::design_report_markdown(results);
  md << "\n## Claims: reproductions of the paper\n\n";
  claims_table_md(md, results, false);
  md << "\n## Consistency checks\n\n" << kConsistencyIntro << "\n\n";
  claims_table_md(md, results, true);
  if (any_failing(results)) {
    md << "\n## Claims that fail\n\n" << kFailingIntro << "\n\n";
    for (const auto& c : results.at("claims"))
      if (!c.at("pass").get<bool>()) md << failing_paragraph_md(c) << "\n\n";
  }
  md << "\nSee `docs/paper-notes.md` for every place where the code departs from the paper's "
        "printed formulas, and why.\n";
  return md.str();
}

namespace {
using io::html_escape;
// The Markdown of the summary and paragraphs as HTML: `code`, **bold** and [text](url).
std::string html_inline(const std::string& s) {
  std::string out;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && c == '*' && i + 1 < s.size() && s[i + 1] == '*') {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else if (!code && c == '[') {
      const auto close = s.find("](", i), end = close == std::string::npos ? close : s.find(')', close);
      if (end == std::string::npos) {
        out += '[';
        continue;
      }
      out += "<a href=\"" + html_escape(s.substr(close + 2, end - close - 2)) + "\">" +
             html_escape(s.substr(i + 1, close - i - 1)) + "</a>";
      i = end;
    } else {
      out += html_escape(std::string(1, c));
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  return out;
}
// An SVG document as an inline element: without the XML prolog and doctype.
std::string inline_svg(const std::string& svg) {
  const auto p = svg.find("<svg");
  return p == std::string::npos ? html_escape(svg) : svg.substr(p);
}
void claims_table_html(std::ostringstream& h, const nlohmann::json& results, bool consistency) {
  h << "<table>\n<tr><th>id</th><th>claim</th><th>paper</th><th>computed</th><th>unit</th><th>comparison</th>"
       "<th>why this tolerance</th><th>result</th><th>where in the paper</th></tr>\n";
  for (const auto& c : results.at("claims")) {
    if (is_consistency(c) != consistency) continue;
    const bool pass = c.at("pass").get<bool>();
    h << "<tr><td><code>" << html_escape(c.at("id").get<std::string>()) << "</code></td><td>"
      << html_escape(c.at("description").get<std::string>()) << "</td><td>" << html_escape(cell(c.at("paper_value")))
      << "</td><td>" << html_escape(computed_text(c)) << "</td><td>" << html_escape(c.at("unit").get<std::string>())
      << "</td><td>" << html_escape(comparison_text(c)) << "</td><td>"
      << html_escape(c.at("tolerance_reason").get<std::string>()) << "</td><td"
      << (pass ? ">pass" : " class=\"fail\">FAIL") << "</td><td>" << html_escape(c.at("source").get<std::string>())
      << "</td></tr>\n";
  }
  h << "</table>\n";
}
}  // namespace

std::string render_report_html(const nlohmann::json& results, const FigureSet& figures) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n" << io::replay_csp_meta()
    << "<title>wheelleg reproduction report</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\n"
       "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #ccc;padding:2px 6px;vertical-align:top}\n"
       "figure{margin:1.5em 0}figure svg{max-width:100%;height:auto}figcaption{font-size:0.9em;color:#444}\n"
       ".fail{color:#b00;font-weight:bold}\n</style>\n</head>\n<body>\n<h1>wheelleg reproduction report</h1>\n"
       "<h2>Summary</h2>\n<ul>\n";
  for (const auto& l : summary_lines(results, &figures)) h << "<li>" << html_inline(l) << "</li>\n";
  h << "</ul>\n<p>The three most important findings:</p>\n<ol>\n";
  for (const auto& l : finding_lines(results)) h << "<li>" << html_inline(l) << "</li>\n";
  h << "</ol>\n<p>Generated by <code>wheelleg reproduce</code> (wheelleg "
    << html_escape(results.at("version").get<std::string>())
    << "). Every computed value comes from the models; the paper's values are read from <code>data/paper/</code> "
       "only to be compared. Each claim states the computed quantity that decides it, the comparison, its unit "
       "and why that tolerance or bound.</p>\n<h2>Figures</h2>\n";
  for (const auto& f : figures.figures) {
    h << "<figure id=\"fig-" << f.name << "\">\n<h3>" << html_escape(f.title) << "</h3>\n" << inline_svg(f.svg)
      << "<figcaption>" << html_escape(f.caption) << " Data: ";
    for (std::size_t i = 0; i < f.data.size(); ++i)
      h << (i ? ", " : "") << "<a href=\"figures/" << f.data[i].first << "\">" << f.data[i].first << "</a>";
    h << ".</figcaption>\n</figure>\n";
  }
  if (!figures.replays.empty()) {
    h << "<h2 id=\"replays\">Replays</h2>\n<p>" << html_inline(kReplaysIntro)
      << " Click a replay, then space plays and pauses and the arrow keys step; the data of each is in "
         "<code>replays/</code>.</p>\n";
    for (const auto& sec : figures.replays) {
      h << "<section class=\"wl-section\" id=\"" << sec.id << "\">\n<h3>" << html_escape(sec.heading) << "</h3>\n<p>"
        << html_inline(sec.caption) << " Data: ";
      for (std::size_t i = 0; i < sec.replays.size(); ++i)
        h << (i ? ", " : "") << "<a href=\"replays/" << sec.replays[i].id << ".csv\">" << sec.replays[i].id << ".csv</a>";
      h << ".</p>\n<div class=\"wl-pair\">\n";
      for (const auto& r : sec.replays) h << io::replay_element(r);
      h << "</div>\n</section>\n";
    }
  }
  h << design::design_report_html(results);
  h << "<h2>Claims: reproductions of the paper</h2>\n";
  claims_table_html(h, results, false);
  h << "<h2>Consistency checks</h2>\n<p>" << html_inline(kConsistencyIntro) << "</p>\n";
  claims_table_html(h, results, true);
  if (any_failing(results)) {
    h << "<h2>Claims that fail</h2>\n<p>" << html_inline(kFailingIntro) << "</p>\n";
    for (const auto& c : results.at("claims"))
      if (!c.at("pass").get<bool>()) h << "<p>" << html_inline(failing_paragraph_md(c)) << "</p>\n";
  }
  h << "<p>See <code>docs/paper-notes.md</code> for every place where the code departs from the paper's "
       "printed formulas, and why.</p>\n";
  if (!figures.replays.empty()) h << io::replay_assets(true, true);
  h << "</body>\n</html>\n";
  return h.str();
}

nlohmann::json reproduce_to(const std::string& out_dir, const std::string& swheg_logs_dir, const ProgressFn& progress) {
  io::StagedFolder::check_target(out_dir);  // a bad folder fails now, not after minutes of work
  // Figures count as one more unit of work after the problems.
  const std::size_t problems = builtin_files_under("problems/").size();
  auto results = reproduce_results([&](std::size_t done, std::size_t, const std::string& label) {
    report_progress(progress, done, problems + 1, label);
  });
  report_progress(progress, problems, problems + 1, "figures");
  const FigureSet figures = make_figures(results, swheg_logs_dir);
  // Staged beside out_dir and moved into place at the end: a failure leaves nothing.
  io::StagedFolder stage(out_dir);
  write_figures(figures, stage.path() + "/figures");
  write_replay_data(figures, stage.path() + "/replays");
  io::write_file_atomic(stage.path() + "/results.json", io::dump_json(results));
  io::write_file_atomic(stage.path() + "/report.md", render_report(results, &figures));
  io::write_file_atomic(stage.path() + "/report.html", render_report_html(results, figures));
  stage.commit();
  report_progress(progress, problems + 1, problems + 1, "");
  return results;
}

}  // namespace wheelleg
