// wheelleg simulate --robot swhegpro3 --tread MM --riser MM [--steps N] [--extension MM] [--wheelbase MM]
//                   [--modules 4|6] [--speed RAD_S] [--duration S] [--log FILE.csv] [--html FILE] [--json]
// wheelleg simulate --robot swhegpro --mode wheel|rhex|swheg [--gait tripod|ripple|symmetric] [--modules 4|6]
//                   [--rod MM] [--terrain T] [--speed M_S] [--load-kg KG] [--duration S] [--log FILE.csv] [--json]
#include <iostream>
#include <memory>
#include <optional>
#include <utility>

#include "common.hpp"
#include "progress_bar.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/sim/simulate.hpp"
#include "wheelleg/studies/replays.hpp"
#include "wheelleg/sim/swhegpro_simulate.hpp"

namespace wheelleg::cli {

namespace {
struct SimulateOptions {
  std::string spoke_reading;
  std::string robot;
  std::optional<double> tread_mm, riser_mm;
  std::optional<int> steps, modules;
  std::optional<double> extension_mm, wheelbase_mm, speed, duration_s, rod_mm, load_kg;
  std::string mode, gait, terrain;
  std::string log, html;
  bool json = false;
};

/// Flags that belong to the other robot: exit 2 naming the first one given.
void refuse(const std::vector<std::pair<bool, const char*>>& flags, const std::string& why) {
  for (const auto& [given, flag] : flags)
    if (given) throw InputError(std::string(flag) + ": " + why);
}

void print_smoothness_text(const nlohmann::json& j) {
  const auto& s = j["smoothness"];
  if (s.is_null()) return;
  std::cout << "; J mean " << io::format_number(s["J"]["mean_deg"].get<double>(), 3) << " deg";
  if (!s["cycles"]["delta_J_bar_deg"].is_null())
    std::cout << ", DeltaJ_bar " << io::format_number(s["cycles"]["delta_J_bar_deg"].get<double>(), 3) << " deg";
}

// SWhegPro in wheel, RHex or SWheg mode on one terrain (issue 20).
void run_simulate_swhegpro(const Robot& robot, const SimulateOptions& o) {
  const std::string why = "robot \"" + robot.name + "\" has SWhegPro modules: give --mode, --terrain";
  refuse({{o.tread_mm.has_value(), "--tread"}, {o.riser_mm.has_value(), "--riser"}, {o.steps.has_value(), "--steps"},
          {o.extension_mm.has_value(), "--extension"}, {o.wheelbase_mm.has_value(), "--wheelbase"}}, why);
  if (!o.html.empty())
    throw InputError("--html: the 3-D replay records the SWhegPro3 stair climb; SWhegPro runs are not recorded (use --log and "
                     "`wheelleg smoothness`)");
  sim::SwhegproSimRequest req;
  req.mode = sim::parse_pro_mode(o.mode.empty() ? "swheg" : o.mode, "--mode");
  if (req.mode == sim::ProMode::Wheel && !o.gait.empty())
    throw InputError("--gait: wheel mode has no gait (it rolls on the differential drive)");
  if (!o.gait.empty()) req.gait = o.gait;
  req.modules = o.modules.value_or(robot.specs.drive_motor_count);
  req.rod_mm = o.rod_mm;
  if (!o.terrain.empty()) req.terrain = sim::parse_terrain(o.terrain, "--terrain");
  req.speed_m_s = o.speed;
  req.load_kg = o.load_kg.value_or(0.0);
  req.duration_s = o.duration_s;
  req.progress = stderr_progress("simulate");
  const sim::SwhegproSimResult r = sim::simulate_swhegpro(robot, req);
  if (!o.log.empty()) io::write_file_atomic(o.log, io::attitude_log_csv(r.attitude));
  nlohmann::json j = sim::swhegpro_summary_json(robot, r);
  j["log"] = o.log.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.log);
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << r.status << ": " << (r.reason.empty() ? std::string("-") : r.reason) << "; " << sim::pro_mode_name(req.mode)
            << " mode on " << sim::terrain_text(req.terrain) << ", " << io::format_number(j["travelled_mm"].get<double>() * 1e-3, 4)
            << " m in " << io::format_number(r.time_s, 4) << " s (" << io::format_number(r.mean_speed_m_s, 3) << " m/s)";
  print_smoothness_text(j);
  if (r.specific_resistance) std::cout << "; SR " << io::format_number(*r.specific_resistance, 3);
  std::cout << "\n";
}

void run_simulate(const SimulateOptions& o) {
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  if (robot.pro && !robot.pro3) {
    run_simulate_swhegpro(robot, o);
    return;
  }
  refuse({{!o.mode.empty(), "--mode"}, {!o.gait.empty(), "--gait"}, {!o.terrain.empty(), "--terrain"},
          {o.rod_mm.has_value(), "--rod"}, {o.load_kg.has_value(), "--load-kg"}},
         "only for a SWhegPro robot (modules with half-rims); robot \"" + robot.name + "\" has none");
  if (!o.tread_mm) throw InputError("--tread: required for the SWhegPro3 stair climb (the stair's tread, mm)");
  if (!o.riser_mm) throw InputError("--riser: required for the SWhegPro3 stair climb (the stair's riser, mm)");
  sim::SimRequest req;
  req.stair = {*o.tread_mm, *o.riser_mm, o.steps.value_or(6)};
  req.extension_mm = o.extension_mm;
  req.wheelbase_mm = o.wheelbase_mm;
  req.modules = o.modules;
  req.speed_rad_s = o.speed;
  req.duration_s = o.duration_s;
  req.progress = stderr_progress("simulate");
  req.record = !o.html.empty();
  // The page's target is checked (and its temporary file opened) before the simulation.
  std::optional<io::AtomicFile> html;
  if (!o.html.empty()) html.emplace(o.html);
  const sim::SimResult r = sim::simulate(robot, req);
  if (!o.log.empty()) io::write_file_atomic(o.log, io::attitude_log_csv(r.attitude));
  nlohmann::json j = sim::simulation_summary_json(robot, r);
  j["log"] = o.log.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.log);
  if (html) {
    const ReplayPage page = replay_page_of(sim_replay(robot, r));
    html->stream() << page.html;
    html->commit();
    j["html"] = replay_page_json(page, o.html);
  }
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << r.status << ": " << r.reason << "; " << r.steps_climbed << " of " << req.stair.steps << " steps in "
            << io::format_number(r.time_s, 4) << " s";
  if (!j["smoothness"].is_null() && !j["smoothness"]["cycles"]["delta_J_bar_deg"].is_null())
    std::cout << "; D_bar " << io::format_number(j["smoothness"]["deviation"]["D_bar_deg"].get<double>(), 3)
              << " deg, DeltaJ_bar " << io::format_number(j["smoothness"]["cycles"]["delta_J_bar_deg"].get<double>(), 3) << " deg";
  std::cout << "\n";
}
}  // namespace

void setup_simulate(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Dynamics in MuJoCo: the SWhegPro3 stair climb at a constant commanded wheel speed, or "
                                             "SWhegPro in wheel, RHex or SWheg mode on a terrain");
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  sub->add_option("--tread", opt->tread_mm, "SWhegPro3 (required): tread (the paper's L), mm")
      ->check(stair_size_in("a stair tread", kMinStairTread_mm, sim::kMaxSceneTread_mm));
  sub->add_option("--riser", opt->riser_mm, "SWhegPro3 (required): riser (the paper's H), mm")->check(kStairRiserMm);
  sub->add_option("--steps", opt->steps, "SWhegPro3: stair steps (risers), 1 to 20 (default 6)")->check(whole_number_in(1, sim::kMaxStairSteps));
  add_extension_option(*sub, opt->extension_mm);
  sub->add_option("--wheelbase", opt->wheelbase_mm, "SWhegPro3: front-rear hub distance, mm (default: hip_to_hip_mm between neighbouring axles)")
      ->check(kWheelbaseMm);
  sub->add_option("--modules", opt->modules, "Wheel-leg modules: 4 or 6 (default: the robot's)")->check(one_of({"4", "6"}));
  sub->add_option("--mode", opt->mode, "SWhegPro: wheel, rhex or swheg (default)")->check(one_of({"wheel", "rhex", "swheg"}));
  sub->add_option("--gait", opt->gait, "SWhegPro legged modes: tripod (default), ripple or symmetric (left and right in phase; the "
                                       "paper's stair gait), the tables of `wheelleg gait`")
      ->check(one_of({"tripod", "ripple", "symmetric"}));
  sub->add_option("--rod", opt->rod_mm, "SWhegPro legged modes: the opened half-rims' push-rod length, mm (default: the length reaching "
                                        "the table's 130 mm maximum radius)")
      ->check(number_in("a push-rod length", 0, 1000, "mm"));
  sub->add_option("--terrain", opt->terrain, "SWhegPro: flat (default), grass, pebbles[:SEED], uneven[:SEED], stair:TREAD:RISER:STEPS "
                                             "(1-20 steps) or step:HEIGHT (mm)");
  sub->add_option("--speed", opt->speed, "Commanded speed: SWhegPro3 wheel speed, rad/s (default: the robot file's; at most the motors' "
                                         "no-load speed, at least the speed the stall rule can tell from a stall: 0.0303 rad/s for swhegpro3); SWhegPro forward "
                                         "speed, m/s (default 0.25, at most 2, at least stall_min_progress_mm per stall_window_s: 0.00667 m/s)")
      ->check(number_in("a speed", 0, 1000, "rad/s or m/s"));
  sub->add_option("--load-kg", opt->load_kg, "SWhegPro: payload on the body, kg (a box of sand; at most 100)")
      ->check(number_in("a load", 0, 100, "kg", true));
  sub->add_option("--duration", opt->duration_s, "Longest simulated time, s: SWhegPro3 default 60, at most 120; SWhegPro default 5 "
                                                 "(30 on a stair or step), at most 60; the run ends at its status")
      ->check(number_in("a duration", sim::kMinDuration_s, sim::kMaxDuration_s, "s", true, "one 100 Hz attitude sample at least"));
  add_output_file_option(*sub, "--log", opt->log, "Attitude log CSV cost,yaw,pitch,roll at 100 Hz");
  add_output_file_option(*sub, "--html", opt->html,
                         "Also write a self-contained page replaying the run in 3-D (the simulated solids posed at 100 "
                         "Hz, orbit camera, pitch and J plotted; WebGL, no network)");
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_simulate(*opt); });
}

}  // namespace wheelleg::cli
