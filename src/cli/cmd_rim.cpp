// wheelleg rim optimize [--problem FILE] | evaluate --design FILE | tradeoff [--csv FILE]
#include <iostream>
#include <memory>
#include <sstream>

#include "common.hpp"
#include "progress_bar.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"

namespace wheelleg::cli {

namespace {
struct RimOptions {
  std::string problem;
  std::string design;
  std::string csv;
  bool json = false;
};

void print_constraints(const nlohmann::json& cs) {
  for (const auto& c : cs) {
    std::cout << "  " << c["name"].get<std::string>() << " = " << text_number(c["value"].get<double>())
              << " (" << c["sense"].get<std::string>() << " " << text_number(c["limit"].get<double>()) << ")"
              << (c["satisfied"].get<bool>() ? "" : " VIOLATED") << (c["active"].get<bool>() ? " active" : "") << "\n";
  }
}

void run_optimize(const RimOptions& o) {
  const RimSetup s = load_rim_setup(o.problem);
  const nlohmann::json j = rim_optimize_json(s);
  if (o.json) return print_json(j);
  std::cout << "optimum: compliant arc AC " << text_mm(j["objective_mm"].get<double>()) << " mm, "
            << (j["feasible"].get<bool>() ? "feasible" : "INFEASIBLE") << "\n  design " << j["design"].dump() << "\n";
  print_constraints(j["constraints"]);
  const auto& p = j["paper_design_evaluation"];
  std::cout << "paper design: compliant arc AC "
            << (p["objective_mm"].is_number() ? text_mm(p["objective_mm"].get<double>()) : "n/a") << " mm, "
            << (p["feasible"].get<bool>() ? "feasible" : "infeasible") << "\n";
  print_constraints(p["constraints"]);
  const auto& sv = j["solver"];
  std::cout << "solver: " << sv["algorithm"].get<std::string>() << ", " << sv["evaluations"].get<int>()
            << " evaluations, status " << sv["status"].get<std::string>() << ", " << sv["starts"].size() << " starts\n";
}

void run_evaluate(const RimOptions& o) {
  const RimSetup s = load_rim_setup(o.problem);
  const std::string text = io::read_text_file(o.design);
  const nlohmann::json doc = io::parse_json_text(text, o.design);
  io::JsonNode root(doc, o.design);
  const RimDesign d = parse_rim_design(root);
  const nlohmann::json j = rim_evaluate_json(s, d, o.design);
  if (o.json) return print_json(j);
  std::cout << "compliant arc AC " << text_mm(j["objective_mm"].get<double>()) << " mm, "
            << (j["feasible"].get<bool>() ? "feasible" : "infeasible") << "\n";
  print_constraints(j["constraints"]);
}

void run_tradeoff(const RimOptions& o) {
  const RimSetup s = load_rim_setup(o.problem);
  const nlohmann::json j = rim_tradeoff_json(s, stderr_progress("rim tradeoff"));
  if (!o.csv.empty()) {
    std::ostringstream os;
    os << "max_radius_limit_mm,objective_mm,feasible,centre_rod_mm,rod_base_x_mm,rod_base_y_mm,open_angle_deg,status\r\n";
    for (const auto& p : j["points"]) {
      const auto& d = p["design"];
      os << io::format_number(p["max_radius_limit_mm"].get<double>(), 10) << ','
         << io::format_number(p["objective_mm"].get<double>(), 10) << ',' << (p["feasible"].get<bool>() ? "true" : "false")
         << ',' << io::format_number(d["centre_rod_mm"].get<double>(), 10) << ','
         << io::format_number(d["rod_base_x_mm"].get<double>(), 10) << ','
         << io::format_number(d["rod_base_y_mm"].get<double>(), 10) << ','
         << io::format_number(d["open_angle_deg"].get<double>(), 10) << ',' << p["status"].get<std::string>() << "\r\n";
    }
    io::write_file_atomic(o.csv, os.str());
  }
  if (o.json) return print_json(j);
  for (const auto& p : j["points"]) {
    std::cout << "max radius " << text_mm(p["max_radius_limit_mm"].get<double>()) << " mm: compliant arc "
              << text_mm(p["objective_mm"].get<double>()) << " mm, "
              << (p["feasible"].get<bool>() ? "feasible" : "infeasible") << ", " << p["status"].get<std::string>() << "\n";
  }
}
}  // namespace

void setup_rim(CLI::App& app) {
  auto opt = std::make_shared<RimOptions>();
  auto* rim = app.add_subcommand("rim", "SWhegPro rim-compliance maximisation (optimize, evaluate, tradeoff)");
  rim->require_subcommand(1);
  auto* o = rim->add_subcommand("optimize", "Maximise the compliant rim AC under the problem's constraints");
  o->add_option("--problem", opt->problem, "rim_compliance problem file (default: built-in swhegpro_rim)");
  add_json_flag(*o, opt->json);
  o->callback([opt]() { run_optimize(*opt); });
  auto* e = rim->add_subcommand("evaluate", "Objective, feasibility and constraints of one design");
  e->add_option("--design", opt->design, "Design JSON file {centre_rod_mm, rod_base_x_mm, rod_base_y_mm, open_angle_deg}")
      ->required();
  e->add_option("--problem", opt->problem, "rim_compliance problem file (default: built-in swhegpro_rim)");
  add_json_flag(*e, opt->json);
  e->callback([opt]() { run_evaluate(*opt); });
  auto* t = rim->add_subcommand("tradeoff", "Best compliant arc as the maximum-radius limit sweeps");
  t->add_option("--problem", opt->problem, "rim_compliance problem file (default: built-in swhegpro_rim)");
  add_output_file_option(*t, "--csv", opt->csv, "Also write the curve as CSV");
  add_json_flag(*t, opt->json);
  t->callback([opt]() { run_tradeoff(*opt); });
}

}  // namespace wheelleg::cli
