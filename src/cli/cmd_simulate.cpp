// wheelleg simulate --robot R --tread MM --riser MM [--steps N] [--extension MM] [--wheelbase MM]
//                   [--speed RAD_S] [--duration S] [--log FILE.csv] [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "progress_bar.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/sim/simulate.hpp"

namespace wheelleg::cli {

namespace {
struct SimulateOptions {
  std::string spoke_reading;
  std::string robot;
  double tread_mm = 0, riser_mm = 0;
  int steps = 6;
  std::optional<double> extension_mm, wheelbase_mm, speed_rad_s, duration_s;
  std::string log;
  bool json = false;
};

void run_simulate(const SimulateOptions& o) {
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  sim::SimRequest req;
  req.stair = {o.tread_mm, o.riser_mm, o.steps};
  req.extension_mm = o.extension_mm;
  req.wheelbase_mm = o.wheelbase_mm;
  req.speed_rad_s = o.speed_rad_s;
  req.duration_s = o.duration_s;
  req.progress = stderr_progress("simulate");
  const sim::SimResult r = sim::simulate(robot, req);
  if (!o.log.empty()) io::write_file_atomic(o.log, io::attitude_log_csv(r.attitude));
  nlohmann::json j = sim::simulation_summary_json(robot, r);
  j["log"] = o.log.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.log);
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << r.status << ": " << r.reason << "; " << r.steps_climbed << " of " << o.steps << " steps in "
            << io::format_number(r.time_s, 4) << " s";
  if (!j["smoothness"].is_null() && !j["smoothness"]["cycles"]["delta_J_bar_deg"].is_null())
    std::cout << "; D_bar " << io::format_number(j["smoothness"]["deviation"]["D_bar_deg"].get<double>(), 3)
              << " deg, DeltaJ_bar " << io::format_number(j["smoothness"]["cycles"]["delta_J_bar_deg"].get<double>(), 3) << " deg";
  std::cout << "\n";
}
}  // namespace

void setup_simulate(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Dynamic stair climb in MuJoCo at a constant commanded wheel speed");
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  sub->add_option("--tread", opt->tread_mm, "Tread (the paper's L), mm")->required()->check(stair_size_in("a stair tread", kMinStairTread_mm, sim::kMaxSceneTread_mm));
  sub->add_option("--riser", opt->riser_mm, "Riser (the paper's H), mm")->required()->check(kStairRiserMm);
  sub->add_option("--steps", opt->steps, "Stair steps (risers), 1 to 20")->check(whole_number_in(1, sim::kMaxStairSteps))->capture_default_str();
  add_extension_option(*sub, opt->extension_mm);
  sub->add_option("--wheelbase", opt->wheelbase_mm, "Front-rear hub distance, mm (default: hip_to_hip_mm)")->check(kWheelbaseMm);
  sub->add_option("--speed", opt->speed_rad_s, "Commanded wheel speed, rad/s (default: the robot file's; at most the motors' no-load speed, at least the "
                  "speed the stall rule can tell from a stall: 0.0303 rad/s for swhegpro3)")
      ->check(number_in("a wheel speed", 0, 1000, "rad/s"));
  sub->add_option("--duration", opt->duration_s, "Longest simulated time, s (default 60, at most 120); the run ends at its status")
      ->check(number_in("a duration", sim::kMinDuration_s, sim::kMaxDuration_s, "s", true, "one 100 Hz attitude sample at least"));
  add_output_file_option(*sub, "--log", opt->log, "Attitude log CSV cost,yaw,pitch,roll at 100 Hz");
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_simulate(*opt); });
}

}  // namespace wheelleg::cli
