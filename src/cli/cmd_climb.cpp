// wheelleg climb --tread MM --riser MM [--extension MM] [--wheelbase MM] [--steps N]
//                [--robot R] [--csv FILE] [--html FILE] [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/replays.hpp"

namespace wheelleg::cli {

namespace {
struct ClimbOptionsCli {
  std::string robot;
  std::string spoke_reading;
  double tread_mm = 0, riser_mm = 0;
  std::optional<double> extension_mm, wheelbase_mm;
  std::optional<int> steps;
  std::string contact = "friction";
  std::optional<double> friction;
  std::string csv, html;
  bool json = false;
};

void run_climb(const ClimbOptionsCli& o) {
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  const Pro3Wheel wheel = pro3_wheel_for(robot, o.extension_mm);
  if (o.wheelbase_mm && *o.wheelbase_mm < wheelbase_lower_bound_mm(wheel) - 1e-9)
    throw InputError("--wheelbase: " + io::format_number(*o.wheelbase_mm) +
                     " mm is below two maximum wheel radii (" +
                     io::format_number(wheelbase_lower_bound_mm(wheel)) + " mm)");
  const ContactModel model = parse_contact_model("--contact", o.contact);
  StairProfile st;
  st.tread_mm = o.tread_mm;
  st.riser_mm = o.riser_mm;
  st.steps = o.steps.value_or(kClimbStepCap);
  const ClimbOptions copt = pro3_climb_options(robot, o.tread_mm, o.riser_mm, model, o.friction, !o.steps);
  // The page's target is checked (and its temporary file opened) before the climb.
  std::optional<io::AtomicFile> html;
  if (!o.html.empty()) html.emplace(o.html);
  const ClimbResult c = simulate_climb(wheel, st, copt);
  if (!o.csv.empty()) io::write_file_atomic(o.csv, climb_csv(c, o.wheelbase_mm));
  nlohmann::json j = climb_summary_json(c);
  j["robot"] = robot.name;
  if (!o.csv.empty()) j["csv"] = o.csv;
  if (o.wheelbase_mm) j["wheelbase_mm"] = *o.wheelbase_mm;
  std::optional<ReplayPage> page;
  if (html) {
    ClimbReplayOptions ro;
    ro.robot = robot.name;
    ro.wheelbase_mm = o.wheelbase_mm;
    if (robot.dynamics) ro.wheel_speed_rad_s = robot.dynamics->default_wheel_speed_rad_s;
    page = replay_page_of(climb_replay(c, ro));
    html->stream() << page->html;
    html->commit();
    j["html"] = replay_page_json(*page, o.html);
  }
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << c.verdict();
  if (c.status != "ok") std::cout << ": " << c.reason;
  else if (!c.steady) std::cout << ": " << no_steady_state_reason(c);
  else if (c.orbit.analysed && c.orbit.decides)
    std::cout << ": periodic orbit " << io::format_number(c.orbit.fixed_point_mm, 4) << " mm from the nosing, multiplier "
              << io::format_number(c.orbit.multiplier, 4) << ", within " << io::format_number(kSteadyTolerance_mm)
              << " mm of it from step " << c.orbit.steps_to_settle;
  if (!o.csv.empty()) std::cout << "; " << c.samples.size() << " rows written to " << o.csv;
  if (page) std::cout << "; replay of " << page->frames << " frames written to " << o.html;
  std::cout << "\n";
}
}  // namespace

void setup_climb(CLI::App& app) {
  auto opt = std::make_shared<ClimbOptionsCli>();
  auto* sub = app.add_subcommand("climb", "SWhegPro3 wheel climbing a stair without slip: trajectory CSV");
  sub->add_option("--tread", opt->tread_mm, "Tread (the paper's L), mm")->required()->check(kStairTreadMm);
  sub->add_option("--riser", opt->riser_mm, "Riser (the paper's H), mm")->required()->check(kStairRiserMm);
  add_extension_option(*sub, opt->extension_mm);
  sub->add_option("--wheelbase", opt->wheelbase_mm, "Also place a rear wheel this far behind, mm")->check(kWheelbaseMm);
  sub->add_option("--steps", opt->steps, "Simulate exactly this many steps and the landing, the verdict from that simulation (default: the approach simulated, the verdict from the climb's periodic orbit, and the climb simulated on until it repeats, at most 150 steps)")
      ->check(whole_number_in(1, kMaxClimbSteps));
  add_contact_option(*sub, opt->contact, "Contact model");
  sub->add_option("--friction", opt->friction, "Friction coefficient mu (default: the robot file's)")->check(kFrictionCoefficient);
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_output_file_option(*sub, "--csv", opt->csv, "Also write the trajectory CSV to this file");
  add_output_file_option(*sub, "--html", opt->html,
                         "Also write a self-contained page replaying the climb (2-D: stair, exact wheel outline at every "
                         "output step, hubs, body with --wheelbase, contacts by phase; no network)");
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_climb(*opt); });
}

}  // namespace wheelleg::cli
