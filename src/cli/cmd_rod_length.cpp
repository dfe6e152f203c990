// wheelleg rod-length --tread MM --riser MM [--objective t-aim|clearance|pitch]
//                     [--contact rigid|friction] [--friction MU] [--robot R] [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/rod_length_study.hpp"

namespace wheelleg::cli {

namespace {
struct RodLengthOptions {
  std::string spoke_reading;
  double tread_mm = 0;
  double riser_mm = 0;
  std::string robot;
  std::string objective = "t-aim";
  std::string contact = "friction";
  std::optional<double> friction;
  bool json = false;
};

void run_rod_length(const RodLengthOptions& o) {
  const RodObjective objective = parse_rod_objective("--objective", o.objective);
  const ContactModel model = parse_contact_model("--contact", o.contact);
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  const Pro3Interval iv = robot_pro3_interval(robot, "--robot");
  const RodLengthResult r = solve_rod_length(*robot.pro3, iv, o.tread_mm, o.riser_mm);
  const ExtensionChoice ch = choose_extension(robot, o.tread_mm, o.riser_mm, objective, model, o.friction);
  if (o.json) {
    nlohmann::json j = objective == RodObjective::TAim ? rod_length_to_json(r) : nlohmann::json::object();
    if (objective != RodObjective::TAim) {
      j = extension_choice_json(ch);
      j["tread_mm"] = o.tread_mm;
      j["riser_mm"] = o.riser_mm;
      j["valid_extension_mm"] = {iv.lo_mm, iv.hi_mm};
      j["t_aim"] = {{"extension_mm", r.extension_mm}, {"status", to_string(r.status)}};
    } else {
      j["objective"] = "t-aim";
      j["pitch"] = pitch_metrics_json(ch.pitch);
    }
    j["climb"] = climb_verdict_json(ch.climb);
    j["contact_model"] = to_string(model);
    print_json(j);
    return;
  }
  std::cout << "stair " << text_mm(o.tread_mm) << " x " << text_mm(o.riser_mm) << " mm, objective "
            << to_string(objective) << ": extension " << text_mm(ch.extension_mm) << " mm, status "
            << ch.status << "; climb " << ch.climb.status;
  if (!ch.climb.reason.empty()) std::cout << " (" << ch.climb.reason << ")";
  std::cout << ", riser contacts " << ch.climb.riser_contacts << ", slip " << text_mm(ch.climb.slip_mm)
            << " mm, least riser clearance " << text_mm(ch.climb.least_clearance_mm) << " mm\n";
  if (objective == RodObjective::TAim)
    std::cout << "  T_Aim " << text_mm(r.target_span_mm) << " mm, rod " << text_mm(r.rod_length_mm)
              << " mm, residual " << text_mm(r.residual_mm) << " mm; dx/dtread "
              << text_number(r.d_extension_d_tread) << ", dx/driser " << text_number(r.d_extension_d_riser)
              << " mm/mm; valid extension " << extension_range_text(robot) << "; ";
  else
    std::cout << "  ";
  std::cout << ch.solver.algorithm << ": " << ch.solver.evaluations << " evaluations, "
            << (ch.solver.converged ? "converged" : "NOT converged") << "\n";
}
}  // namespace

void setup_rod_length(CLI::App& app) {
  auto opt = std::make_shared<RodLengthOptions>();
  auto* sub = app.add_subcommand("rod-length", "SWhegPro3 push-rod extension for one stair, and whether the wheel climbs there");
  sub->footer([] { return extension_range_note(); });
  sub->add_option("--tread", opt->tread_mm, "Tread (the paper's L_s), mm")->required()->check(kStairTreadMm);
  sub->add_option("--riser", opt->riser_mm, "Riser (the paper's H_s), mm")->required()->check(kStairRiserMm);
  sub->add_option("--objective", opt->objective,
                  "t-aim (the paper's T(x) = T_Aim), clearance (largest least spoke-riser clearance among the "
                  "extensions that climb) or pitch (smallest body-pitch RMSE over a steady cycle)")
      ->check(one_of({"t-aim", "clearance", "pitch"}))
      ->capture_default_str();
  add_contact_option(*sub, opt->contact, "Contact model of the climb check");
  sub->add_option("--friction", opt->friction, "Friction coefficient mu (default: the robot file's)")->check(kFrictionCoefficient);
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_rod_length(*opt); });
}

}  // namespace wheelleg::cli
