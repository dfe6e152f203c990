// wheelleg export outline [--robot R] [--extension MM | --rod MM] --format svg|dxf|csv -o FILE [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/studies/outlines.hpp"

namespace wheelleg::cli {

namespace {
struct ExportOutlineOptions {
  std::string spoke_reading;
  std::string robot;
  std::optional<double> extension_mm, rod_mm;
  std::string format;
  std::string output;
  bool json = false;
};

void run_export_outline(const ExportOutlineOptions& o) {
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  const Outline outline = robot_outline(robot, o.extension_mm, o.rod_mm);
  io::write_file_atomic(o.output, render_outline(outline, o.format));
  nlohmann::json j = {{"file", o.output},
                      {"format", o.format},
                      {"robot", robot.name},
                      {"configuration", outline.configuration},
                      {"arcs", outline.arcs.size()},
                      {"segments", outline.segments.size()},
                      {"max_radius_mm", outline.max_radius_mm()}};
  if (robot.pro3) j["spoke_reading"] = robot.pro3->reading.name;
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << "wrote " << o.output << ": " << robot.name << " outline, " << outline.configuration << ", "
            << outline.arcs.size() << " arcs and " << outline.segments.size() << " segments, largest radius "
            << text_mm(outline.max_radius_mm()) << " mm\n";
}
}  // namespace

void setup_export_outline(CLI::App& export_app) {
  auto opt = std::make_shared<ExportOutlineOptions>();
  auto* sub = export_app.add_subcommand(
      "outline", "The exact wheel outline for CAD (arcs as arcs, mm, hub at the origin): SVG, DXF or CSV");
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_extension_option(*sub, opt->extension_mm);
  sub->add_option("--rod", opt->rod_mm, "SWhegPro push-rod length of both half-rims, mm (default: closed)")
      ->check(kLengthMm);
  sub->add_option("--format", opt->format, "svg, dxf or csv")
      ->required()
      ->check(one_of({"svg", "dxf", "csv"}));
  add_output_file_option(*sub, "-o,--output", opt->output, "File to write")->required();
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_export_outline(*opt); });
}

}  // namespace wheelleg::cli
