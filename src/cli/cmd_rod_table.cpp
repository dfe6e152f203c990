// wheelleg rod-table --tread LO:HI:STEP --riser LO:HI:STEP [--format csv|json|c-header|ros2-yaml]
//                    [--robot R] [-o FILE]
//
// Writes the per-stair push-rod extension table to stdout, or atomically to FILE with -o.
// Every format states the maximum bilinear interpolation error: JSON in "meta.facts", the
// C header in its comment and a macro, the ROS 2 YAML as a parameter. CSV stays pure RFC 4180
// data: with -o the metadata (incl. the error) goes to the sidecar FILE.meta.json, written
// atomically next to FILE; on stdout the error is reported on stderr (one line).
#include <iostream>
#include <memory>

#include "common.hpp"
#include "progress_bar.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/solvers/climb_table.hpp"
#include "wheelleg/solvers/rod_table.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include <algorithm>
#include <optional>
#include <thread>
#include "wheelleg/version.hpp"

namespace wheelleg::cli {

namespace {
struct RodTableOptions {
  std::string spoke_reading;
  std::string tread;
  std::string riser;
  std::string format = "csv";
  std::string robot;
  std::string output;
  bool no_climb = false;
  std::string contact = "friction";
  std::optional<double> friction;
};

RodTableAxis to_axis(const std::string& flag, const std::string& text, double min_mm, double max_mm) {
  const GridRange g = parse_grid_range(flag, text, kMaxRodTableCells);
  if (!(g.lo >= min_mm))
    throw InputError(flag + ": every value must be at least " + io::format_number(min_mm) + " mm, got LO = " +
                     text.substr(0, text.find(':')) + " (" + kStairLimitsReason + ")");
  if (g.hi > max_mm)
    throw InputError(flag + ": every value must be at most " + io::format_number(max_mm) + " mm, got HI = " + io::format_number(g.hi));
  return {g.lo, g.step, g.count};
}

void run_rod_table(const RodTableOptions& o) {
  RodTableSpec spec;
  spec.tread = to_axis("--tread", o.tread, kMinStairTread_mm, kMaxStairTread_mm);
  spec.riser = to_axis("--riser", o.riser, kMinStairRiser_mm, kMaxStairRiser_mm);
  validate_rod_table_spec(spec);
  // Bounded before any work: the cells of the table, and of the climb verdicts.
  const double cells = static_cast<double>(spec.tread.count) * static_cast<double>(spec.riser.count);
  if (cells > static_cast<double>(kMaxRodTableCells))
    throw InputError("--tread/--riser: the grid has " + std::to_string(spec.tread.count) + " x " +
                     std::to_string(spec.riser.count) + " cells, more than the limit of 1e8");
  if (!o.no_climb && cells > kClimbTableMaxCells)
    throw InputError("--tread/--riser: climb verdicts are limited to " + std::to_string(static_cast<long>(kClimbTableMaxCells)) +
                     " cells; this grid has " + std::to_string(spec.tread.count * spec.riser.count) +
                     "; use --no-climb for larger tables");
  const io::TableFormat format = io::parse_table_format("--format", o.format);
  io::check_table_output(o.output, format);  // the sidecar too, before any work
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  const SpanInverse inv(*robot.pro3, robot_pro3_interval(robot, "--robot"));

  const ContactModel model = parse_contact_model("--contact", o.contact);
  const BilinearError err = rod_table_bilinear_error(inv, spec);
  io::TableMeta meta = rod_table_meta(spec, inv, err, kVersion, robot, command_line());
  std::optional<ClimbTable> climb;
  if (!o.no_climb) {
    climb = build_climb_table(robot, inv, spec, model, o.friction, std::max(1u, std::thread::hardware_concurrency()),
                              kClimbTableStride, stderr_progress("rod-table"));
    meta.facts.push_back({"climb_contact_model", to_string(model)});
    meta.facts.push_back({"climb_full_climbs", climb->climbs});
    meta.facts.push_back({"climb_verdicts_exact", climb->exact});
    meta.facts.push_back({"verdict_check_cells", climb->check_cells});
    meta.facts.push_back({"verdict_check_mismatches", climb->check_mismatches});
    meta.facts.push_back({"clearance_check_max_error_mm", climb->clearance_check_max_error_mm});
    meta.facts.push_back({"climb_ok_cells", climb->counts[0]});
    meta.facts.push_back({"climb_no_steady_state_cells", climb->counts[1]});
    meta.facts.push_back({"climb_cannot_climb_cells", climb->counts[2]});
    meta.usage += "\nclimb_status is the climb verdict of the wheel at extension_mm (friction contact model unless\n"
                  "stated), decided for every cell by its own climb: the approach simulated, then the periodic orbit of\n"
                  "the step-to-step map (ok: the approach settles on a stable orbit; no_steady_state: it drifts;\n"
                  "cannot_climb: it jams). least_clearance_mm is the least spoke-riser clearance over the approach and\n"
                  "the orbit's steady cycle (0 with riser contacts).";
  }
  const auto columns = rod_table_columns(spec, climb.has_value());

  io::write_table_output(
      o.output, format, meta, columns,
      [&](io::TableWriter& w) { write_rod_table_rows(inv, spec, w, climb ? &*climb : nullptr); }, std::cout, std::cerr);
}
}  // namespace

void setup_rod_table(CLI::App& app) {
  auto opt = std::make_shared<RodTableOptions>();
  auto* sub = app.add_subcommand("rod-table", "SWhegPro3 push-rod extension table over a (tread, riser) grid, for firmware");
  sub->add_option("--tread", opt->tread, "Tread grid LO:HI:STEP, mm; values in [10, 2000], HI on the grid; " + std::string(kStairLimitsReason))->required();
  sub->add_option("--riser", opt->riser, "Riser grid LO:HI:STEP, mm; values in [10, 1000], HI on the grid; " + std::string(kStairLimitsReason))->required();
  sub->footer("Limits: at most 1e8 cells with --no-climb, 1e6 with the climb verdicts (docs/formats.md, \"Limits\").");
  add_table_format_option(*sub, opt->format);
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_output_file_option(*sub, "-o,--output", opt->output, "Output file (stdout when absent; CSV into a regular file also writes FILE.meta.json)");
  sub->add_flag("--no-climb", opt->no_climb, "Leave out the climb_status and least_clearance_mm columns (fast: no climbs; needed above 1e6 cells)");
  add_contact_option(*sub, opt->contact, "Contact model of the climb verdicts");
  sub->add_option("--friction", opt->friction, "Friction coefficient mu (default: the robot file's)")->check(kFrictionCoefficient);
  sub->callback([opt]() { run_rod_table(*opt); });
}

}  // namespace wheelleg::cli
