// wheelleg export outline [--robot R] [--extension MM | --rod MM] [--format svg|dxf|csv -o FILE] [--html FILE] [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/studies/outlines.hpp"
#include "wheelleg/studies/replays.hpp"

namespace wheelleg::cli {

namespace {
struct ExportOutlineOptions {
  std::string spoke_reading;
  std::string robot;
  std::optional<double> extension_mm, rod_mm;
  std::string format;
  std::string output, html;
  bool json = false;
};

void run_export_outline(const ExportOutlineOptions& o) {
  if (o.output.empty() && o.html.empty()) throw InputError("--output: give -o FILE (with --format), --html FILE, or both");
  if (!o.output.empty() && o.format.empty()) throw InputError("--format: required with -o (svg, dxf or csv)");
  if (o.output.empty() && !o.format.empty()) throw InputError("--output: --format needs -o FILE");
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  const Outline outline = robot_outline(robot, o.extension_mm, o.rod_mm);
  std::optional<io::AtomicFile> html;  // checked before the stroke is computed
  if (!o.html.empty()) html.emplace(o.html);
  if (!o.output.empty()) io::write_file_atomic(o.output, render_outline(outline, o.format));
  nlohmann::json j = {{"file", o.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.output)},
                      {"format", o.format.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.format)},
                      {"robot", robot.name},
                      {"configuration", outline.configuration},
                      {"arcs", outline.arcs.size()},
                      {"segments", outline.segments.size()},
                      {"max_radius_mm", outline.max_radius_mm()}};
  if (robot.pro3) j["spoke_reading"] = robot.pro3->reading.name;
  std::optional<ReplayPage> page;
  if (html) {
    page = replay_page_of(stroke_replay(robot, o.extension_mm, o.rod_mm));
    html->stream() << page->html;
    html->commit();
    j["html"] = replay_page_json(*page, o.html);
  }
  if (o.json) {
    print_json(j);
    return;
  }
  if (!o.output.empty())
    std::cout << "wrote " << o.output << ": " << robot.name << " outline, " << outline.configuration << ", "
              << outline.arcs.size() << " arcs and " << outline.segments.size() << " segments, largest radius "
              << text_mm(outline.max_radius_mm()) << " mm\n";
  if (page) std::cout << "wrote " << o.html << ": " << robot.name << " over its stroke, " << page->frames << " frames\n";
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
  sub->add_option("--format", opt->format, "svg, dxf or csv (with -o)")->check(one_of({"svg", "dxf", "csv"}));
  add_output_file_option(*sub, "-o,--output", opt->output, "File to write; -o or --html is required");
  add_output_file_option(*sub, "--html", opt->html,
                         "Also (or only) write a self-contained page of the wheel opening and closing over its stroke "
                         "(SWhegPro3) or the S-leg opening (SWhegPro), with a slider on the push-rod length");
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_export_outline(*opt); });
}

}  // namespace wheelleg::cli
