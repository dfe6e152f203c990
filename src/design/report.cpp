// Design studies in run / reproduce, their figures and report section (see design/report.hpp).
#include "wheelleg/design/report.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <thread>

#include "wheelleg/design/optimize.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/gnuplot.hpp"
#include "wheelleg/io/json_out.hpp"

namespace wheelleg::design {

namespace {
std::string gp_header(int w, int h) { return io::gnuplot_figure_head(w, h); }
std::string label_of(const std::string& metric) {
  std::string s = metric;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}
}  // namespace

std::string pareto_svg(const std::string& x_metric, const std::string& y_metric, const std::string& pareto_csv,
                       const std::string& marks_csv) {
  // pareto.csv: point,epsilon,<objective>,<second>,feasible,...; marks: label,<objective>,<second>.
  // Only feasible points form the front; a point whose epsilon the budget did not meet is drawn apart.
  return io::run_gnuplot(
      gp_header(760, 440) + "set xlabel '" + label_of(x_metric) + "'\nset ylabel '" + label_of(y_metric) +
          "'\nset key below\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
          "plot 'pareto.csv' skip 1 using 4:($5 > 0 ? $3 : NaN) with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'epsilon-constraint front (feasible points)', \\\n"
          "  'pareto.csv' skip 1 using 4:($5 > 0 ? NaN : $3) with points pt 2 ps 1.3 lc rgb '#7f7f7f' title 'best point found, epsilon not met', \\\n"
          "  'pareto_marks.csv' every ::1::1 using 3:2 with points pt 9 ps 2 lc rgb '#d62728' title 'paper design', \\\n"
          "  'pareto_marks.csv' every ::2::2 using 3:2 with points pt 5 ps 1.5 lc rgb '#2ca02c' title 'optimum'\n",
      {{"pareto.csv", pareto_csv}, {"pareto_marks.csv", marks_csv}});
}

StudyOutput run_design_study(const io::JsonNode& parameters, const StudyContext& ctx) {
  if (!ctx.robot) parameters.fail("a design study needs the problem's \"robot\"");
  LoadedProblem lp;
  std::error_code ec;
  if (std::filesystem::is_regular_file(ctx.problem_file, ec))
    lp.base_dir = std::filesystem::absolute(std::filesystem::path(ctx.problem_file)).parent_path().string();
  lp.file = ctx.problem_file;
  lp.document = {{"parameters", parameters.raw()}};
  lp.robot_doc = robot_document(*ctx.robot);
  lp.robot_label = ctx.robot->source;
  lp.problem = parse_design_problem(parameters, lp.robot_doc, lp.robot_label, lp.base_dir);
  RunOptions o;
  o.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const RunOutput run = run_all(lp, o);
  StudyOutput out;
  out.result = run.result;
  nlohmann::json data = nlohmann::json::object();
  for (const auto& [name, content] : run.files)
    if (name == "pareto.csv" || name == "pareto_marks.csv") data[name] = content;
  out.result["figure_data"] = data;
  if (!ctx.out_dir.empty()) {
    io::ensure_directory(ctx.out_dir);
    for (const auto& [name, content] : run.files) {
      io::write_file_atomic(ctx.out_dir + "/" + name, content);
      out.files_written.push_back(name);
    }
  }
  return out;
}

namespace {

std::string stem_of(const std::string& problem) {
  std::string s = std::filesystem::path(problem).stem().string();
  return s;
}

std::string num(const nlohmann::json& v) {
  if (v.is_null()) return "undefined";
  if (v.is_number()) return io::format_number(v.get<double>());
  return v.dump();
}

struct Row {
  std::string name, paper, optimum;
};

std::vector<Row> comparison_rows(const nlohmann::json& r) {
  std::vector<Row> rows;
  for (const auto& v : r.at("variables"))
    rows.push_back({"`" + v.at("pointer").get<std::string>() + "` (" + v.at("unit").get<std::string>() + ")",
                    num(v.at("paper_value")), num(v.at("optimum"))});
  const auto& pm = r.at("paper_design").at("metrics");
  for (const auto& [k, v] : r.at("optimum").at("metrics").items()) rows.push_back({k, num(pm.at(k)), num(v)});
  return rows;
}

std::string solver_line(const nlohmann::json& r) {
  const auto& s = r.at("solver");
  return "NLopt status " + s.at("status").get<std::string>() + (s.at("converged").get<bool>() ? " (converged)" : " (not converged)") +
         ", global phase " + s.at("global_status").get<std::string>() + ", " + std::to_string(s.at("evaluations").get<int>()) +
         " evaluations over " + std::to_string(s.at("seeds").size()) + " start(s); optimum " +
         (r.at("feasible").get<bool>() ? "feasible" : "INFEASIBLE") + ". " + s.at("method").get<std::string>() + ".";
}

template <typename F>
void for_design_studies(const nlohmann::json& results, F f) {
  for (const auto& s : results.at("studies"))
    if (s.at("study") == "design") f(s);
}

}  // namespace

std::vector<Figure> design_figures(const nlohmann::json& results) {
  std::vector<Figure> out;
  for_design_studies(results, [&out](const nlohmann::json& s) {
    const auto& r = s.at("result");
    const std::string stem = stem_of(s.at("problem").get<std::string>());
    const std::string metric = r.at("problem").at("objective").at("metric").get<std::string>();
    // Convergence history of the best start.
    std::string csv = "evaluation,best_feasible_" + metric + "\n";
    int k = 0;
    for (const auto& h : r.at("history")) {
      ++k;
      if (!h.is_null()) csv += std::to_string(k) + "," + io::format_number(h.get<double>(), 10) + "\n";
    }
    const auto& paper = r.at("paper_design").at("metrics").at(metric);
    Figure fig;
    fig.name = "design_" + stem + "_history";
    fig.title = "Design study " + stem + ": best feasible " + metric + " against evaluations";
    fig.caption = std::string("Best feasible objective of the winning start after each evaluation (global phase, then the "
                              "local polish); the dashed line is the paper's design evaluated the same way (") +
                  num(paper) + "). " + solver_line(r);
    fig.data = {{fig.name + ".csv", csv}};
    std::string script = gp_header(760, 380) + "set xlabel 'evaluation'\nset ylabel '" + label_of(metric) + "'\nset key below\n";
    script += "plot '" + fig.name + ".csv' skip 1 using 1:2 with steps lw 2 lc rgb '#1f77b4' title 'best feasible'";
    if (paper.is_number())
      script += ", " + io::format_number(paper.get<double>(), 10) + " with lines dt 2 lc rgb '#d62728' title 'paper design'";
    script += "\n";
    fig.svg = io::run_gnuplot(script, fig.data);
    out.push_back(std::move(fig));
    if (r.contains("pareto")) {
      const auto& d = r.at("figure_data");
      Figure pf;
      pf.name = "design_" + stem + "_pareto";
      const std::string m2 = r.at("pareto").at("method").get<std::string>();
      pf.title = "Design study " + stem + ": Pareto front (" + m2 + ")";
      pf.caption = "Each point is the best start of an epsilon-constraint optimisation of " + metric +
                   "; the paper's design and the unconstrained optimum are marked. Only feasible points form the front; "
                   "a point whose epsilon the evaluation budget did not meet is drawn as a grey cross. Each point's "
                   "NLopt status is in the CSV.";
      pf.data = {{pf.name + ".csv", d.at("pareto.csv").get<std::string>()},
                 {pf.name + "_marks.csv", d.at("pareto_marks.csv").get<std::string>()}};
      const std::string second = r.at("pareto").at("metric").get<std::string>();
      pf.svg = pareto_svg(second, metric, d.at("pareto.csv").get<std::string>(), d.at("pareto_marks.csv").get<std::string>());
      out.push_back(std::move(pf));
    }
  });
  return out;
}

std::string design_report_markdown(const nlohmann::json& results) {
  std::ostringstream md;
  bool any = false;
  for_design_studies(results, [&](const nlohmann::json& s) {
    if (!any) md << "## Design optimisation\n\nEach design study's optimum beside the paper's design, both evaluated the same way "
                    "(same population, per-stair push-rod rule and contact model).\n\n";
    any = true;
    const auto& r = s.at("result");
    md << "### `" << s.at("problem").get<std::string>() << "`\n\n" << s.at("description").get<std::string>() << "\n\n";
    md << "| variable / metric | paper design | optimum |\n|---|---|---|\n";
    for (const auto& row : comparison_rows(r)) md << "| " << row.name << " | " << row.paper << " | " << row.optimum << " |\n";
    md << "\n" << solver_line(r) << "\n\n";
  });
  return md.str();
}

std::string design_report_html(const nlohmann::json& results) {
  std::ostringstream h;
  bool any = false;
  auto esc = [](const std::string& s) {
    std::string o;
    for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '`' ? "" : std::string(1, c);
    return o;
  };
  for_design_studies(results, [&](const nlohmann::json& s) {
    if (!any) h << "<h2>Design optimisation</h2>\n<p>Each design study's optimum beside the paper's design, both evaluated "
                   "the same way.</p>\n";
    any = true;
    const auto& r = s.at("result");
    h << "<h3><code>" << esc(s.at("problem").get<std::string>()) << "</code></h3>\n<p>" << esc(s.at("description").get<std::string>())
      << "</p>\n<table>\n<tr><th>variable / metric</th><th>paper design</th><th>optimum</th></tr>\n";
    for (const auto& row : comparison_rows(r))
      h << "<tr><td>" << esc(row.name) << "</td><td>" << esc(row.paper) << "</td><td>" << esc(row.optimum) << "</td></tr>\n";
    h << "</table>\n<p>" << esc(solver_line(r)) << "</p>\n";
  });
  return h.str();
}

}  // namespace wheelleg::design
