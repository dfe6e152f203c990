// wheelleg gait --gait tripod|ripple|symmetric --mode rhex|swheg [--modules 4|6] --period-s T
//               --stance-s T --theta-s-deg A --theta-f-deg B [--rate-hz HZ] [--format F] [-o FILE] [--json]
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/models/gait.hpp"
#include "wheelleg/models/leg_clock.hpp"
#include "wheelleg/units.hpp"
#include "wheelleg/version.hpp"

namespace wheelleg::cli {

namespace {
struct GaitOptions {
  std::string robot;
  std::string gait = "tripod";
  std::string mode = "swheg";
  int modules = 6;
  double period_s = 0, stance_s = 0, theta_s_deg = 0, theta_f_deg = 0;
  double rate_hz = 100;
  std::string format = "csv";
  std::string output;
  bool json = false;
};

void write_table(const GaitOptions& o, const GaitSchedule& g, std::size_t samples, const Robot& robot) {
  io::TableMeta meta;
  meta.name = "wheelleg_gait_" + o.gait + "_" + o.mode + (o.modules == 6 ? "" : "_" + std::to_string(o.modules));
  meta.title = "SWhegPro " + o.gait + " gait, " + o.mode + " mode" + (o.modules == 6 ? "" : ", " + std::to_string(o.modules) + " modules") +
               ": leg angles over one period";
  meta.tool_version = kVersion;
  meta.robot_name = robot.name;
  meta.robot_sha256 = robot.sha256;
  meta.command_line = command_line();
  meta.axes = {{"t_s", 0.0, 1.0 / o.rate_hz, samples}};
  meta.row_count = samples;
  meta.facts = {{"period_s", o.period_s}, {"stance_s", o.stance_s}, {"theta_s_deg", o.theta_s_deg},
                {"theta_f_deg", o.theta_f_deg}};
  meta.usage = "Row i is time t = i / rate_hz within one period T_c; repeat with period T_c.\n"
               "Angles are wrapped to [0, 360) deg, 0 = leg pointing straight down; interpolate\n"
               "linearly in time, unwrapping across 360 deg.";
  std::vector<io::TableColumn> cols = {{"t_s", io::TableColumn::Type::Real, 4, {}}};
  const std::size_t n = g.legs.size();
  for (const auto& leg : g.legs) cols.push_back({leg + "_deg", io::TableColumn::Type::Real, 4, {}});
  for (const auto& leg : g.legs) cols.push_back({leg + "_contact", io::TableColumn::Type::Label, 0, {"flight", "stance"}});
  auto rows = [&](io::TableWriter& w) {
    std::vector<io::TableCell> row(cols.size());
    for (std::size_t i = 0; i < samples; ++i) {
      const double t = static_cast<double>(i) / o.rate_hz;
      row[0].number = t;
      for (std::size_t k = 0; k < n; ++k) {
        double a = std::fmod(rad_to_deg(g.angle_rad(k, t)), 360.0);
        row[1 + k].number = a < 0 ? a + 360.0 : a;
        row[1 + n + k].label = g.in_stance(k, t) ? 1 : 0;
      }
      w.row(row);
    }
  };
  io::write_table_output(o.output, io::parse_table_format("--format", o.format), meta, cols, rows,
                         std::cout, std::cerr);
}

void run_gait(const GaitOptions& o) {
  if (!o.json) io::check_table_output(o.output, io::parse_table_format("--format", o.format));  // the sidecar too
  const Robot robot = load_robot_option(o.robot);
  LegClock clock{o.mode == "rhex" ? LegMode::RHex : LegMode::SWheg, o.period_s, o.stance_s,
                 deg_to_rad(o.theta_s_deg), deg_to_rad(o.theta_f_deg)};
  if (const char* why = leg_clock_problem(clock)) {
    const std::string w = why;
    std::string flag = w.find("stance time") == 0 || w.find("flight time") == 0 ? "--stance-s" : "--theta-f-deg";
    throw InputError(flag + ": " + why);
  }
  const GaitSchedule g = make_gait_schedule(o.gait, clock, o.modules);
  const double n = std::round(o.period_s * o.rate_hz);
  if (n < 2 || n > static_cast<double>(kMaxGaitSamples))
    throw InputError("--rate-hz: one period must hold between 2 and " + std::to_string(kMaxGaitSamples) +
                     " samples (the limit), got " + io::format_number(n, 10));
  const auto samples = static_cast<std::size_t>(n);

  if (o.json) {
    std::size_t min_stance = g.legs.size(), max_stance = 0;
    for (std::size_t i = 0; i < samples; ++i) {
      const std::size_t down = g.legs_in_stance(static_cast<double>(i) / o.rate_hz);
      min_stance = std::min(min_stance, down), max_stance = std::max(max_stance, down);
    }
    nlohmann::json ph = nlohmann::json::object();
    for (std::size_t k = 0; k < g.legs.size(); ++k) ph[g.legs[k]] = g.phase_cycles[k];
    print_json({{"gait", o.gait}, {"mode", o.mode}, {"modules", o.modules}, {"period_s", o.period_s}, {"stance_s", o.stance_s},
                {"duty_factor", o.stance_s / o.period_s},
                {"stance_speed_deg_s", rad_to_deg(leg_clock_rate_rad_s(clock, 0.0))},
                {"flight_speed_deg_s", rad_to_deg(leg_clock_rate_rad_s(clock, o.stance_s))},
                {"phase_offsets_cycles", ph},
                {"legs_in_stance", {{"min", min_stance}, {"max", max_stance}, {"sampled_at_hz", o.rate_hz}}}});
    return;
  }
  write_table(o, g, samples, robot);
}
}  // namespace

void setup_gait(CLI::App& app) {
  auto opt = std::make_shared<GaitOptions>();
  auto* sub = app.add_subcommand("gait", "Clock-driven leg trajectories of a legged gait (table for firmware)");
  add_robot_option(*sub, opt->robot, "swhegpro");
  sub->add_option("--gait", opt->gait, "Gait: the paper's tripod or ripple, or symmetric (left and right in phase; the stair gait)")
      ->check(one_of(wave_gait_names()))->capture_default_str();
  sub->add_option("--mode", opt->mode, "Leg mode: rhex (one leg per turn) or swheg (two S-leg halves)")
      ->check(one_of({"rhex", "swheg"}))->capture_default_str();
  sub->add_option("--modules", opt->modules, "Modules: 6 (the robot) or 4 (a front and a rear pair)")
      ->check(one_of({"4", "6"}))->capture_default_str();
  sub->add_option("--period-s", opt->period_s, "Gait period T_c, s")->required()->check(number_in("a period", 2 * kMinLegPhase_s, 3600, "s", true, "stance and flight each last at least 1 ms, one period of the M3508 motor controller's 1 kHz loop"));
  sub->add_option("--stance-s", opt->stance_s, "Stance time t_s, s (stance t_s and flight T_c - t_s each at least 1 ms)")->required()->check(number_in("a stance time", kMinLegPhase_s, 3600, "s", true, "one period of the M3508 motor controller's 1 kHz loop"));
  sub->add_option("--theta-s-deg", opt->theta_s_deg, "Touchdown angle theta_s, deg (0 = straight down)")->required()->check(number_in("an angle", -360, 360, "deg", true));
  sub->add_option("--theta-f-deg", opt->theta_f_deg, "Lift-off angle theta_f, deg")->required()->check(number_in("an angle", -360, 360, "deg", true));
  sub->add_option("--rate-hz", opt->rate_hz, "Table sample rate, Hz (one period holds at most " + std::to_string(kMaxGaitSamples) + " samples)")
      ->check(number_in("a sample rate", 0, 100000, "Hz"))->capture_default_str();
  add_table_format_option(*sub, opt->format);
  add_output_file_option(*sub, "-o,--output", opt->output, "Output file (default: stdout)");
  sub->add_flag("--json", opt->json, "Print a JSON summary (duty factor, speeds, legs in stance) instead of the table");
  sub->callback([opt]() { run_gait(*opt); });
}

}  // namespace wheelleg::cli
