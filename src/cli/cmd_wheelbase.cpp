// wheelleg wheelbase --tread MM --riser MM [--extension MM] [--min MM --max MM --step MM]
//                    [--steps N] [--robot R] [--json] [--csv FILE]
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "progress_bar.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"

namespace wheelleg::cli {

namespace {
struct WheelbaseOptions {
  std::string spoke_reading;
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

void run_wheelbase(const WheelbaseOptions& o) {
  Robot robot = load_robot_option(o.robot);
  apply_spoke_reading(robot, o.spoke_reading);
  const Pro3Wheel wheel = pro3_wheel_for(robot, o.extension_mm);
  if (o.min_mm && o.max_mm && !(*o.max_mm > *o.min_mm))
    throw InputError("--max: " + text_mm(*o.max_mm) + " mm must be above --min " + text_mm(*o.min_mm) + " mm");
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
  // Fewer than 50 points is the user's choice when they set the step: a warning, not a refusal.
  if (n < static_cast<double>(kMinSweepPoints))
    std::cerr << "wheelleg: warning: --step: " << text_mm(step) << " mm gives " << io::format_number(n)
              << " sweep points over [" << text_mm(lo) << ", " << text_mm(hi)
              << "] mm (fewer than 50: the optimum is located more coarsely)\n";
  if (n > static_cast<double>(kMaxSweepPoints))
    throw InputError(std::string(o.step_mm ? "--step" : "--max") + ": " + io::format_number(n) + " sweep points over [" +
                     text_mm(lo) + ", " + text_mm(hi) + "] mm, more than the limit of " +
                     std::to_string(kMaxSweepPoints) + " (a larger --step or a shorter --min/--max range)");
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
  req.progress = stderr_progress("wheelbase");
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
  std::cout << "optimum wheelbase " << text_mm(study.optimum.wheelbase_mm)
            << " mm: RMSE " << text_mm(study.optimum.rmse_mm) << " mm, pitch RMSE "
            << text_deg(study.optimum.pitch_rmse_deg) << " deg (" << study.sweep.size()
            << " sweep points over [" << text_mm(study.lo_mm) << ", "
            << text_mm(study.hi_mm) << "] mm; " << study.solver.status << ", "
            << study.solver.evaluations << " evaluations)\n";
}
}  // namespace

void setup_wheelbase(CLI::App& app) {
  auto opt = std::make_shared<WheelbaseOptions>();
  auto* sub = app.add_subcommand("wheelbase",
                                 "SWhegPro3 wheelbase minimising the body-centre RMSE while climbing a stair");
  sub->add_option("--tread", opt->tread_mm, "Tread (the paper's L), mm")->required()->check(kStairTreadMm);
  sub->add_option("--riser", opt->riser_mm, "Riser (the paper's H), mm")->required()->check(kStairRiserMm);
  add_extension_option(*sub, opt->extension_mm);
  sub->add_option("--min", opt->min_mm, "Smallest wheelbase, mm (default: two maximum wheel radii)")->check(kWheelbaseMm);
  sub->add_option("--max", opt->max_mm, "Largest wheelbase, mm (default: min + sqrt(L^2 + H^2))")->check(kWheelbaseMm);
  sub->add_option("--step", opt->step_mm,
                  "Sweep step, mm (default: 1, finer when the range holds fewer than 50 points; at most " +
                      std::to_string(kMaxSweepPoints) + " points)")
      ->check(number_in("a sweep step", 0, 1000, "mm"));
  sub->add_option("--steps", opt->steps, "Simulate exactly this many steps (default: until the climb is steady, at most 150)")
      ->check(whole_number_in(1, kMaxClimbSteps));
  add_contact_option(*sub, opt->contact, "Contact model");
  sub->add_option("--friction", opt->friction, "Friction coefficient mu (default: the robot file's)")->check(kFrictionCoefficient);
  add_robot_option(*sub, opt->robot, "swhegpro3");
  add_spoke_reading_option(*sub, opt->spoke_reading);
  add_json_flag(*sub, opt->json);
  add_output_file_option(*sub, "--csv", opt->csv, "Write the sweep as CSV to FILE");
  sub->callback([opt]() { run_wheelbase(*opt); });
}

}  // namespace wheelleg::cli
