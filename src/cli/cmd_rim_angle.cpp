// wheelleg rim-angle --rod MM | --angle DEG | --table --rod LO:HI:STEP --format F [-o FILE]
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/models/pro_rim.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/units.hpp"
#include "wheelleg/version.hpp"

namespace wheelleg::cli {

namespace {
struct RimAngleOptions {
  std::string robot;
  std::string rod;
  double angle_deg = 0;
  bool has_angle = false;
  bool table = false;
  std::string format = "csv";
  std::string out;
  bool json = false;
};

double parse_rod(const std::string& text) {
  std::istringstream is(text);
  double v = 0;
  is >> v;
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) || is.fail() || !is.eof() ||
      !std::isfinite(v) || v <= 0 || v > kMaxLength_mm)
    throw InputError("--rod: expected a finite positive push-rod length in mm, got " + text);
  return v;
}

void print_point(const nlohmann::json& j, bool json) {
  if (json) {
    print_json(j);
    return;
  }
  std::cout << "rod " << text_mm(j["rod_mm"].get<double>()) << " mm: theta_trans "
            << text_deg(j["theta_trans_deg"].get<double>()) << " deg, joint A ("
            << text_mm(j["joint_mm"][0].get<double>()) << ", "
            << text_mm(j["joint_mm"][1].get<double>()) << ") mm, "
            << j["status"].get<std::string>() << "\n";
}

/// Most rows a rim-angle table may have (a 1e-4 mm step over a 100 mm rod range).
constexpr std::size_t kMaxRimAngleRows = 1'000'000;

void write_table(const RimAngleOptions& o, const Robot& robot) {
  const auto fmt = io::parse_table_format("--format", o.format);
  io::check_table_output(o.out, fmt);  // the sidecar too, before any work
  const GridRange g = parse_grid_range("--rod", o.rod, kMaxRimTableRows);
  const RimTriangle t = rim_triangle(robot);
  const auto range = assemblable_range(t);
  if (g.lo <= 0) throw InputError("--rod: expected positive push-rod lengths, got " + o.rod);
  // Checked before any row is computed (each row costs an interpolation check of 10 points).
  if (g.count > kMaxRimAngleRows)
    throw InputError("--rod: " + std::to_string(g.count) + " rows, more than the limit of " +
                     std::to_string(kMaxRimAngleRows) + " for a table");
  const double last = g.at(g.count - 1);
  if (g.lo < range.min_mm - 1e-9 || last > range.max_mm + 1e-9)
    throw InputError("--rod: the range " + o.rod + " leaves the rod lengths the triangle can assemble (" +
                     io::format_number(range.min_mm) + " to " + io::format_number(range.max_mm) + " mm)");
  const MappingSummary m = summarize_mapping(t, 0.5);
  // Largest error of linear interpolation between neighbouring rows (10 points per interval).
  double interp_err = 0;
  for (std::size_t i = 0; i + 1 < g.count; ++i) {
    const double l0 = g.at(i), l1 = std::min(g.at(i + 1), range.max_mm);
    const double t0 = *theta_trans_rad(t, l0), t1 = *theta_trans_rad(t, l1);
    for (int k = 1; k < 10; ++k) {
      const double l = l0 + (l1 - l0) * k / 10.0;
      interp_err = std::max(interp_err, std::abs(*theta_trans_rad(t, l) - (t0 + (t1 - t0) * k / 10.0)));
    }
  }
  io::TableMeta meta;
  meta.name = "wheelleg_rim_angle_table";
  meta.title = "SWhegPro push-rod length -> rim opening angle theta_trans (continuous branch)";
  meta.tool_version = kVersion;
  meta.robot_name = robot.name;
  meta.robot_sha256 = robot.sha256;
  meta.command_line = command_line();
  meta.axes = {{"rod_mm", g.lo, g.step, g.count}};
  meta.row_count = g.count;
  meta.facts = {{"theta_fix_deg", rad_to_deg(m.theta_fix_rad)},
                {"closed_rod_mm", t.closed_rod_mm},
                {"open_rod_mm", t.open_rod_mm},
                {"linear_fit_slope_deg_per_mm", rad_to_deg(m.slope_rad_per_mm)},
                {"linear_fit_intercept_deg", rad_to_deg(m.intercept_rad)},
                {"linear_fit_max_deviation_deg", rad_to_deg(m.max_dev_rad)},
                {"max_interpolation_error_deg", rad_to_deg(interp_err)}};
  meta.usage = "row i holds rod_mm = origin + i * step; interpolate theta_trans_deg linearly between rows; "
               "status outside_stroke marks rod lengths beyond the actuator's stroke";
  std::vector<io::TableColumn> cols = {
      {"rod_mm", io::TableColumn::Type::Real, 4, {}},
      {"theta_trans_deg", io::TableColumn::Type::Real, 6, {}},
      {"joint_x_mm", io::TableColumn::Type::Real, 6, {}},
      {"joint_y_mm", io::TableColumn::Type::Real, 6, {}},
      {"status", io::TableColumn::Type::Label, 0, {"ok", "outside_stroke"}}};
  io::write_table_output(
      o.out, fmt, meta, cols,
      [&](io::TableWriter& w) {
        for (std::size_t i = 0; i < g.count; ++i) {
          const double l = std::min(g.at(i), range.max_mm);
          const auto j = rim_angle_at_rod(robot, std::max(l, range.min_mm), "--rod");
          w.row({{j["rod_mm"].get<double>(), 0},
                 {j["theta_trans_deg"].get<double>(), 0},
                 {j["joint_mm"][0].get<double>(), 0},
                 {j["joint_mm"][1].get<double>(), 0},
                 {0, j["status"] == "ok" ? std::size_t{0} : std::size_t{1}}});
        }
      },
      std::cout, std::cerr);
}

void run_rim_angle(const RimAngleOptions& o) {
  const Robot robot = load_robot_option(o.robot);
  if (o.table) {
    if (o.has_angle) throw InputError("--angle: cannot be combined with --table");
    if (o.rod.empty()) throw InputError("--rod: --table needs --rod LO:HI:STEP");
    write_table(o, robot);
    return;
  }
  if (!o.out.empty()) throw InputError("-o: only valid with --table");
  (void)io::parse_table_format("--format", o.format);  // junk is refused even where unused
  if (o.has_angle == !o.rod.empty()) throw InputError("--rod: give exactly one of --rod MM or --angle DEG");
  if (o.has_angle) {
    print_point(rod_for_rim_angle(robot, o.angle_deg, "--angle"), o.json);
  } else {
    print_point(rim_angle_at_rod(robot, parse_rod(o.rod), "--rod"), o.json);
  }
}
}  // namespace

void setup_rim_angle(CLI::App& app) {
  auto opt = std::make_shared<RimAngleOptions>();
  auto* sub = app.add_subcommand("rim-angle", "SWhegPro push-rod length <-> rim opening angle theta_trans");
  add_robot_option(*sub, opt->robot, "swhegpro");
  sub->add_option("--rod", opt->rod, "Push-rod length, mm (with --table: LO:HI:STEP, at most 1000000 rows)");
  sub->add_option("--angle", opt->angle_deg, "Target opening theta_trans, deg: prints the rod length")
      ->check(number_in("an angle", -360, 360, "deg", true))
      ->each([opt](const std::string&) { opt->has_angle = true; });
  sub->add_flag("--table", opt->table, "Write a table over --rod LO:HI:STEP");
  add_table_format_option(*sub, opt->format);
  sub->footer("Limits: at most " + std::to_string(kMaxRimTableRows) + " table rows (docs/formats.md, \"Limits\").");
  add_output_file_option(*sub, "-o,--output", opt->out, "Table output file (CSV into a regular file also writes FILE.meta.json)");
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_rim_angle(*opt); });
}

}  // namespace wheelleg::cli
