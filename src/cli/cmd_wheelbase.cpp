// wheelleg wheelbase --tread MM --riser MM [--extension MM] [--min MM --max MM --step MM]
//                    [--steps N] [--robot R] [--json] [--csv FILE]
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"

namespace wheelleg::cli {

namespace {
struct WheelbaseOptions {
  std::string robot;
  double tread_mm = 0, riser_mm = 0;
  std::optional<double> extension_mm, min_mm, max_mm;
  std::optional<double> step_mm;  // default: 1 mm, finer when the range is short
  std::optional<int> steps;
  std::string contact = "friction";
  std::optional<double> friction;
  bool json = false;
  std::string csv;
};

constexpr std::size_t kMinSweepPoints = 50;
// Each sweep point is a full climb (milliseconds each): 5000 points is about a minute.
constexpr double kMaxSweepPoints = 5000;

void run_wheelbase(const WheelbaseOptions& o) {
  const Robot robot = load_robot_option(o.robot);
  const Pro3Wheel wheel = pro3_wheel_for(robot, o.extension_mm);
  // Range checks, naming the flags (the library's defaults fill what is not given).
  const double bound = wheelbase_lower_bound_mm(wheel);
  const double lo = o.min_mm.value_or(bound);
  const double hi = o.max_mm.value_or(wheelbase_default_upper_mm(lo, o.tread_mm, o.riser_mm));
  if (o.min_mm && *o.min_mm < bound - 1e-9)
    throw InputError("--min: " + io::format_number(*o.min_mm) +
                     " mm is below two maximum wheel radii (" + io::format_number(bound) +
                     " mm): the wheels would interfere");
  if (!(hi > lo))
    throw InputError("--min/--max: empty or inverted range [" + io::format_number(lo) + ", " +
                     io::format_number(hi) + "] mm");
  // The study's own step is 1 mm; a range too short for 50 points at 1 mm gets a finer one.
  const double step = o.step_mm.value_or(std::min(1.0, (hi - lo) / static_cast<double>(kMinSweepPoints - 1)));
  const double n = std::floor((hi - lo) / step + 1e-9) + 1;
  if (n < static_cast<double>(kMinSweepPoints))
    throw InputError("--step: " + io::format_number(step) + " mm gives " +
                     io::format_number(n) + " sweep points over [" + io::format_number(lo) +
                     ", " + io::format_number(hi) + "] mm; at least 50 are needed");
  if (n > kMaxSweepPoints)
    throw InputError(std::string(o.step_mm ? "--step" : "--max") + ": too many sweep points (" + io::format_number(n) +
                     " over [" + io::format_number(lo) + ", " + io::format_number(hi) + "] mm; at most " +
                     io::format_number(kMaxSweepPoints) + ")");
  WheelbaseRequest req;
  req.tread_mm = o.tread_mm;
  req.riser_mm = o.riser_mm;
  req.extension_mm = o.extension_mm;
  req.min_mm = lo;
  req.max_mm = hi;
  req.step_mm = step;
  req.steps = o.steps;
  req.contact = parse_contact_model("--contact", o.contact);
  req.friction = o.friction;
  WheelbaseStudy study;
  nlohmann::json j = wheelbase_report(robot, req, &study);
  const bool ok = j.at("status") == "ok";
  if (!o.csv.empty() && ok) io::write_file_atomic(o.csv, sweep_csv(study));
  if (o.json) {
    print_json(j);
    return;
  }
  if (!ok) {
    std::cout << j.at("status").get<std::string>() << ": " << j.at("reason").get<std::string>() << "\n";
    return;
  }
  std::cout << "optimum wheelbase " << io::format_number(study.optimum.wheelbase_mm, 6)
            << " mm: RMSE " << io::format_number(study.optimum.rmse_mm, 4) << " mm, pitch RMSE "
            << io::format_number(study.optimum.pitch_rmse_deg, 4) << " deg (" << study.sweep.size()
            << " sweep points over [" << io::format_number(study.lo_mm) << ", "
            << io::format_number(study.hi_mm) << "] mm; " << study.solver.status << ", "
            << study.solver.evaluations << " evaluations)\n";
}
}  // namespace

void setup_wheelbase(CLI::App& app) {
  auto opt = std::make_shared<WheelbaseOptions>();
  auto* sub = app.add_subcommand("wheelbase",
                                 "SWhegPro3 wheelbase minimising the body-centre RMSE while climbing a stair");
  sub->add_option("--tread", opt->tread_mm, "Tread (the paper's L), mm, at most 2000")->required()->check(kStairTreadMm);
  sub->add_option("--riser", opt->riser_mm, "Riser (the paper's H), mm")->required()->check(kLengthMm);
  sub->add_option("--extension", opt->extension_mm, "Push-rod extension x, mm (default: fully opened)")->check(kFinite);
  sub->add_option("--min", opt->min_mm, "Smallest wheelbase, mm (default: two maximum wheel radii)")->check(kPositiveFinite);
  sub->add_option("--max", opt->max_mm, "Largest wheelbase, mm (default: min + sqrt(L^2 + H^2)); at most 5000 sweep points")->check(kPositiveFinite);
  sub->add_option("--step", opt->step_mm, "Sweep step, mm (default: 1, finer when the range holds fewer than 50 points)")->check(kPositiveFinite);
  sub->add_option("--steps", opt->steps, "Simulate exactly this many steps (default: until the climb is steady, at most 150)")->check(CLI::Range(1, 1000));
  sub->add_option("--contact", opt->contact, "Contact model: friction (default) or rigid")->capture_default_str();
  sub->add_option("--friction", opt->friction, "Friction coefficient mu (default: the robot file's)")->check(kFrictionCoefficient);
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_json_flag(*sub, opt->json);
  sub->add_option("--csv", opt->csv, "Write the sweep as CSV to FILE (atomically)");
  sub->callback([opt]() { run_wheelbase(*opt); });
}

}  // namespace wheelleg::cli
