#pragma once
/// @file report.hpp
/// Design studies in `wheelleg run` / `reproduce` (study type "design"), their figures and the
/// report section that sets each optimum beside the paper's design.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/studies/figures.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg::design {

/// The Pareto figure: the front (x = second metric, y = objective) from pareto.csv and the
/// paper's design and the optimum from pareto_marks.csv (both as written by optimize).
/// Throws std::runtime_error when gnuplot fails.
std::string pareto_svg(const std::string& x_metric, const std::string& y_metric, const std::string& pareto_csv,
                       const std::string& marks_csv);

/// Study runner of type "design": every task of the problem (the Pareto front with the
/// problem's own "pareto.points"), on all hardware threads (the result does not depend on
/// them). Result: the `optimize` result document plus "files" (name -> content) for figures.
StudyOutput run_design_study(const io::JsonNode& parameters, const StudyContext& ctx);

/// Figures of the design studies in a reproduce results document: the convergence history of
/// each (best feasible objective against evaluations, the paper's design as a line), and the
/// Pareto front where the study has one.
std::vector<Figure> design_figures(const nlohmann::json& results);

/// Markdown section "Design optimisation": per design study, each variable and metric of the
/// optimum beside the paper's design, with the solver status. "" when there is none.
std::string design_report_markdown(const nlohmann::json& results);
/// The same section as HTML.
std::string design_report_html(const nlohmann::json& results);

}  // namespace wheelleg::design
