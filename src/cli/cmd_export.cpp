// wheelleg export mjcf --robot swhegpro3 [--extension MM] [--wheelbase MM] [--modules 4|6]
//                      [--stair TREAD:RISER:STEPS] -o FILE.xml [--json]
// wheelleg export mjcf --robot swhegpro [--mode wheel|rhex|swheg] [--modules 4|6] [--rod MM]
//                      [--terrain T] [--load-kg KG] -o FILE.xml [--json]
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/sim/mjcf_export.hpp"
#include "wheelleg/sim/swhegpro_mjcf.hpp"

namespace wheelleg::cli {

namespace {
struct ExportMjcfOptions {
  std::string spoke_reading;
  std::string robot;
  std::optional<double> extension_mm, wheelbase_mm, rod_mm, load_kg;
  std::optional<int> modules;
  std::string stair, mode, terrain;
  std::string output;
  bool json = false;
};

/// TREAD:RISER:STEPS, e.g. 300:160:6.
sim::StairScene parse_stair(const std::string& text) {
  const auto p1 = text.find(':');
  const auto p2 = p1 == std::string::npos ? p1 : text.find(':', p1 + 1);
  if (p1 == std::string::npos || p2 == std::string::npos)
    throw InputError("--stair: expected TREAD:RISER:STEPS (mm, mm, count), got \"" + text + "\"");
  sim::StairScene s;
  try {
    std::size_t used = 0;
    const std::string t = text.substr(0, p1), r = text.substr(p1 + 1, p2 - p1 - 1), n = text.substr(p2 + 1);
    s.tread_mm = std::stod(t, &used);
    if (used != t.size()) throw std::invalid_argument(t);
    s.riser_mm = std::stod(r, &used);
    if (used != r.size()) throw std::invalid_argument(r);
    s.steps = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument(n);
  } catch (const std::logic_error&) {
    throw InputError("--stair: expected TREAD:RISER:STEPS (mm, mm, count), got \"" + text + "\"");
  }
  return s;
}

// SWhegPro: the six (or four) S-leg modules in one mode on one terrain (issue 20).
void run_export_swhegpro(const Robot& robot, const ExportMjcfOptions& o) {
  for (const auto& [given, flag] : {std::pair<bool, const char*>{o.extension_mm.has_value(), "--extension"},
                                    {o.wheelbase_mm.has_value(), "--wheelbase"}, {!o.stair.empty(), "--stair"}})
    if (given) throw InputError(std::string(flag) + ": robot \"" + robot.name + "\" has SWhegPro modules; give --rod, --terrain");
  sim::SwhegproMjcfRequest req;
  req.mode = sim::parse_pro_mode(o.mode.empty() ? "swheg" : o.mode, "--mode");
  req.modules = o.modules.value_or(robot.specs.drive_motor_count);
  req.rod_mm = o.rod_mm;
  if (!o.terrain.empty()) req.terrain = sim::parse_terrain(o.terrain, "--terrain");
  req.load_kg = o.load_kg.value_or(0.0);
  // A rough field's elevations go beside the MJCF, which names them relative to itself: the
  // MJCF must then be a regular file, and the elevations' file a writable one (before work).
  const std::filesystem::path out(o.output);
  req.field_file = out.stem().string() + ".field.bin";
  if (sim::is_rough(req.terrain)) {
    if (io::check_output_file(o.output).kind != io::OutputKind::Replace)
      throw InputError("-o: " + o.output + ": a rough field's MJCF names its elevations' file beside it; give a regular file");
    (void)io::check_output_file((out.parent_path() / req.field_file).string());
  }
  const sim::SwhegproModel model = sim::export_swhegpro_mjcf(robot, req);
  // Every file is written to its temporary first and renamed only once all are written, so a
  // failure leaves neither the MJCF nor an elevations' file behind.
  nlohmann::json written = nlohmann::json::array();
  std::vector<std::unique_ptr<io::AtomicFile>> files;
  for (const auto& [name, bytes] : model.files) {
    const std::string path = (out.parent_path() / name).string();
    files.push_back(std::make_unique<io::AtomicFile>(path));
    files.back()->stream() << bytes;
    written.push_back(path);
  }
  files.push_back(std::make_unique<io::AtomicFile>(o.output));
  files.back()->stream() << model.xml;
  for (auto& f : files)
    if (!f->stream().flush()) throw InputError(f->path() + ": write failed");
  std::vector<io::AtomicFile*> all;
  for (auto& f : files) all.push_back(f.get());
  io::commit_together(all);
  nlohmann::json j = sim::swhegpro_mjcf_summary_json(robot, model.layout);
  j["file"] = o.output;
  j["files"] = written;
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << "wrote " << o.output << ": " << robot.name << ", " << sim::pro_mode_name(model.layout.mode) << " mode, "
            << model.layout.modules << " modules, push rods " << text_mm(model.layout.rod_mm[0]) << " / "
            << text_mm(model.layout.rod_mm[1]) << " mm, terrain " << sim::terrain_text(req.terrain) << ", rim outline within "
            << text_mm(model.layout.chain.max_deviation_mm) << " mm";
  for (const auto& f : written) std::cout << "; wrote " << f.get<std::string>() << " (the field's elevations)";
  std::cout << "\n";
}

void run_export_mjcf(const ExportMjcfOptions& o) {
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  if (robot.pro && !robot.pro3) {
    run_export_swhegpro(robot, o);
    return;
  }
  for (const auto& [given, flag] : {std::pair<bool, const char*>{!o.mode.empty(), "--mode"}, {o.rod_mm.has_value(), "--rod"},
                                    {!o.terrain.empty(), "--terrain"}, {o.load_kg.has_value(), "--load-kg"}})
    if (given) throw InputError(std::string(flag) + ": only for a SWhegPro robot (modules with half-rims); robot \"" + robot.name +
                                "\" has none");
  sim::MjcfRequest req;
  req.extension_mm = o.extension_mm;
  req.wheelbase_mm = o.wheelbase_mm;
  req.modules = o.modules;
  if (!o.stair.empty()) req.stair = parse_stair(o.stair);
  const sim::MjcfModel model = sim::export_mjcf(robot, req);
  io::write_file_atomic(o.output, model.xml);
  nlohmann::json j = sim::mjcf_summary_json(robot, model.layout);
  j["file"] = o.output;
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << "wrote " << o.output << ": " << robot.name << ", wheelbase " << text_mm(model.layout.wheelbase_mm)
            << " mm, extension " << text_mm(model.layout.extension_mm) << " mm, spoke outline within "
            << text_mm(model.layout.chain.max_deviation_mm) << " mm\n";
}
}  // namespace

void setup_export(CLI::App& app) {
  auto* ex = app.add_subcommand("export", "Export a robot model for other tools (mjcf: MuJoCo; outline: CAD)");
  ex->require_subcommand(1);
  auto opt = std::make_shared<ExportMjcfOptions>();
  auto* sub = ex->add_subcommand("mjcf", "One self-contained MuJoCo MJCF file of the robot and its scene (SWhegPro3: an optional "
                                         "staircase; SWhegPro: a mode and a terrain)");
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_extension_option(*sub, opt->extension_mm);
  sub->add_option("--wheelbase", opt->wheelbase_mm, "SWhegPro3: front-rear hub distance, mm (default: the robot's hip_to_hip_mm "
                                                     "between neighbouring axles)")
      ->check(kWheelbaseMm);
  sub->add_option("--stair", opt->stair, "SWhegPro3: staircase TREAD:RISER:STEPS (tread 10-10000 mm, riser 10-1000 mm, 0-20 steps; "
                                         "sizes " + std::string(kStairLimitsReason) + ")");
  sub->add_option("--modules", opt->modules, "Wheel-leg modules: 4 or 6 (default: the robot's; SWhegPro3 with 6 is the paper's "
                                             "six-wheeled comparison)")
      ->check(one_of({"4", "6"}));
  sub->add_option("--mode", opt->mode, "SWhegPro: wheel (both half-rims closed), rhex (one opened) or swheg (both opened; default)")
      ->check(one_of({"wheel", "rhex", "swheg"}));
  sub->add_option("--rod", opt->rod_mm, "SWhegPro legged modes: the opened half-rims' push-rod length, mm, inside the stroke "
                                        "(default: the length reaching the table's 130 mm maximum radius)")
      ->check(number_in("a push-rod length", 0, 1000, "mm"));
  sub->add_option("--terrain", opt->terrain, "SWhegPro scene: flat (default), grass, pebbles[:SEED], uneven[:SEED], "
                                             "stair:TREAD:RISER:STEPS (1-20 steps) or step:HEIGHT (mm)");
  sub->add_option("--load-kg", opt->load_kg, "SWhegPro: payload on the body, kg (a box of sand on its top face; at most 100)")
      ->check(number_in("a load", 0, 100, "kg", true));
  add_output_file_option(*sub, "-o,--output", opt->output, "MJCF file to write (SWhegPro on a rough field: a regular file, "
                                                          "the field's elevations go beside it)")->required();
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_export_mjcf(*opt); });
  setup_export_outline(*ex);
}

}  // namespace wheelleg::cli
