// wheelleg export mjcf --robot R [--extension MM] [--wheelbase MM] [--stair TREAD:RISER:STEPS]
//                      -o FILE.xml [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/sim/mjcf_export.hpp"

namespace wheelleg::cli {

namespace {
struct ExportMjcfOptions {
  std::string spoke_reading;
  std::string robot;
  std::optional<double> extension_mm, wheelbase_mm;
  std::string stair;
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

void run_export_mjcf(const ExportMjcfOptions& o) {
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  sim::MjcfRequest req;
  req.extension_mm = o.extension_mm;
  req.wheelbase_mm = o.wheelbase_mm;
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
  auto* sub = ex->add_subcommand("mjcf", "One self-contained MuJoCo MJCF file of the robot, optionally with a staircase");
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_extension_option(*sub, opt->extension_mm);
  sub->add_option("--wheelbase", opt->wheelbase_mm, "Front-rear hub distance, mm (default: the robot's hip_to_hip_mm)")
      ->check(kWheelbaseMm);
  sub->add_option("--stair", opt->stair, "Staircase TREAD:RISER:STEPS (tread 10-10000 mm, riser 10-1000 mm, 0-20 steps; sizes " +
                                             std::string(kStairLimitsReason) + ")");
  add_output_file_option(*sub, "-o,--output", opt->output, "MJCF file to write")->required();
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_export_mjcf(*opt); });
  setup_export_outline(*ex);
}

}  // namespace wheelleg::cli
