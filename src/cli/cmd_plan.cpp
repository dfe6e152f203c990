// wheelleg plan --tread MM --riser MM [--contact rigid|friction] [--friction MU] [--robot R] [--json]
//
// What to set on the robot for one stair: the stair type, the push-rod extension under each
// objective with its climb verdict and body pitch, and the wheelbase optimum for the stair.
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/rod_length_study.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::cli {

namespace {
struct PlanOptions {
  double tread_mm = 0, riser_mm = 0;
  std::string robot;
  std::string spoke_reading;
  std::string contact = "friction";
  std::optional<double> friction;
  bool json = false;
};

void run_plan(const PlanOptions& o) {
  const ContactModel model = parse_contact_model("--contact", o.contact);
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  (void)require_pro3(robot);
  const Stair stair{o.tread_mm, o.riser_mm};
  nlohmann::json j = {{"robot", robot.name},
                      {"tread_mm", o.tread_mm},
                      {"riser_mm", o.riser_mm},
                      {"slope_deg", rad_to_deg(stair_slope_rad(stair))},
                      {"type", to_string(classify_stair(stair))},
                      {"contact_model", to_string(model)},
                      {"wheelbase_for_pitch_mm", robot.specs.hip_to_hip_mm}};
  j["extensions"] = nlohmann::json::array();
  std::optional<double> t_aim_x;
  ExtensionClimbMemo memo;  // the clearance and pitch multistarts share their climbs
  for (RodObjective ob : {RodObjective::TAim, RodObjective::Clearance, RodObjective::Pitch}) {
    const ExtensionChoice ch =
        choose_extension(robot, o.tread_mm, o.riser_mm, ob, model, o.friction, 0, ClimbDetail::Full, &memo, 0);
    if (ob == RodObjective::TAim) t_aim_x = ch.extension_mm;
    j["extensions"].push_back(extension_choice_json(ch));
  }
  // The wheelbase optimum for this stair, at the paper's T_Aim extension.
  WheelbaseRequest req;
  req.tread_mm = o.tread_mm;
  req.riser_mm = o.riser_mm;
  req.extension_mm = t_aim_x;
  req.contact = model;
  req.friction = o.friction;
  const nlohmann::json wb = wheelbase_report(robot, req);
  nlohmann::json wj = {{"status", wb.at("status")}, {"extension_mm", *t_aim_x}};
  if (wb.at("status") == "ok") {
    wj["optimum"] = wb.at("optimum");
    wj["bounds_mm"] = wb.at("bounds_mm");
    wj["solver"] = wb.at("solver");
  } else {
    wj["reason"] = wb.at("reason");
  }
  j["wheelbase"] = wj;
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << "stair " << text_mm(o.tread_mm) << " x " << text_mm(o.riser_mm) << " mm: type "
            << j.at("type").get<std::string>() << ", slope " << text_deg(j.at("slope_deg").get<double>())
            << " deg\n";
  for (const auto& e : j.at("extensions")) {
    std::cout << "  " << e.at("objective").get<std::string>() << ": extension "
              << text_mm(e.at("extension_mm").get<double>()) << " mm (" << e.at("status").get<std::string>()
              << "), climb " << e.at("climb").at("status").get<std::string>();
    if (e.at("pitch").at("available").get<bool>())
      std::cout << ", pitch RMSE " << text_deg(e.at("pitch").at("pitch_rmse_deg").get<double>())
                << " deg, Delta-J " << text_deg(e.at("pitch").at("delta_J_deg").get<double>()) << " deg";
    std::cout << "\n";
  }
  if (wj.at("status") == "ok")
    std::cout << "  wheelbase optimum " << text_mm(wj.at("optimum").at("wheelbase_mm").get<double>())
              << " mm at the t-aim extension\n";
  else
    std::cout << "  wheelbase: " << wj.at("status").get<std::string>() << "\n";
}
}  // namespace

void setup_plan(CLI::App& app) {
  auto opt = std::make_shared<PlanOptions>();
  auto* sub = app.add_subcommand(
      "plan", "SWhegPro3 settings for one stair: extension per objective with its climb verdict and pitch, and the wheelbase optimum");
  sub->add_option("--tread", opt->tread_mm, "Tread (the paper's L), mm, at most 2000")->required()->check(kStairTreadMm);
  sub->add_option("--riser", opt->riser_mm, "Riser (the paper's H), mm")->required()->check(kStairRiserMm);
  add_contact_option(*sub, opt->contact, "Contact model");
  sub->add_option("--friction", opt->friction, "Friction coefficient mu (default: the robot file's)")->check(kFrictionCoefficient);
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_plan(*opt); });
}

}  // namespace wheelleg::cli
