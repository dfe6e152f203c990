#pragma once
/// @file pro3_climb_studies.hpp
/// SWhegPro3 climbing studies: the wheelbase RMSE sweep (paper, "Wheelbase
/// Identification"), the dynamic phase difference (paper, "Motor Control System") and the
/// spoke-riser check (paper, "Parameters of the Wheels"). Shared by `wheelleg wheelbase`,
/// `wheelleg climb` and the problem-file study "pro3_wheelbase".
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/solvers/wheelbase.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg {


/// The robot's SWhegPro3 linkage; InputError when the robot file has none.
const Pro3Linkage& require_pro3(const Robot& robot);

/// The valid push-rod extension range of the robot's wheel, mm: the assembled interval of the
/// linkage (robot_pro3_interval) without its singular end, where the spoke roots meet at the
/// hub and the shape is no wheel (make_pro3_wheel refuses it); that end is found by bisection
/// and rounded up to 0.001 mm. The one range every command states and checks (--extension).
struct ExtensionRange {
  double lo_mm = 0, hi_mm = 0;
};
ExtensionRange valid_extension_range(const Robot& robot);
/// "[lo, hi] mm" with 0.001 mm, as every command prints the range.
std::string extension_range_text(const ExtensionRange& r);

/// The opened wheel at `extension_mm` (default: fully opened, stroke_max_mm). InputError
/// naming `flag` and the valid extension range when the extension lies outside it.
Pro3Wheel pro3_wheel_for(const Robot& robot, std::optional<double> extension_mm,
                         const std::string& flag = "--extension");

/// The toolkit's climb options for a robot on a stair: contact model (default friction),
/// friction coefficient (default the robot file's; `mu` overrides it when given), the load
/// cases of pro3_wheel_loads() on the stair's slope with the robot's wheelbase
/// (hip_to_hip_mm), and `until_steady` (simulate until the climb settles, at most
/// kClimbStepCap steps) unless `steps` is given. InputError naming `--friction` for a
/// coefficient outside (0, 10].
ClimbOptions pro3_climb_options(const Robot& robot, double tread_mm, double riser_mm,
                                ContactModel model = ContactModel::Friction,
                                std::optional<double> mu = std::nullopt, bool until_steady = true);

/// Parses "rigid" / "friction"; anything else throws InputError naming `flag`.
ContactModel parse_contact_model(const std::string& flag, const std::string& text);

struct WheelbaseRequest {
  double tread_mm = 300, riser_mm = 160;
  std::optional<double> extension_mm;   ///< default fully opened
  double min_mm = 0, max_mm = 0;        ///< 0 = the study's defaults (see wheelbase.hpp)
  double step_mm = 1;
  std::optional<int> steps;             ///< exactly this many steps; default: until steady (kClimbStepCap)
  ContactModel contact = ContactModel::Friction;
  std::optional<double> friction;       ///< mu override
  int samples = 360;
};

/// Runs climb + sweep + refinement. The JSON has "status": "ok", "cannot_climb" (with
/// "reason" and "where_x_mm") or "no_steady_state" (it climbs but never settles into a
/// periodic cycle, so there is nothing to measure; with "reason"), "optimum", "sweep", "bounds_mm", "solver", and context. When `study` is given
/// and the status is ok it receives the full sweep. Range errors throw std::invalid_argument.
nlohmann::json wheelbase_report(const Robot& robot, const WheelbaseRequest& req,
                                WheelbaseStudy* study = nullptr, ClimbResult* climb = nullptr);

/// Trajectory CSV, one row per output step; with a wheelbase also the rear hub, the body
/// pitch, the phase difference and the cost J.
std::string climb_csv(const ClimbResult& climb, std::optional<double> wheelbase_mm);

/// Sweep CSV: wheelbase_mm, rmse_mm, pitch_rmse_deg, cost_mean_deviation_deg, cost_gap_deg.
std::string sweep_csv(const WheelbaseStudy& study);

/// Summary of a climb as JSON (status, reason, steady state, spoke-riser check).
nlohmann::json climb_summary_json(const ClimbResult& climb);

/// "pro3_wheelbase": parameters {"tread_mm", "riser_mm", "extension_mm"?, "steps"?,
/// "step_mm"?, "samples_per_cycle"?, "clearly_worse_ratio", "phase_series_points"?,
/// "check_stairs"?: [{"id", "tread_mm", "riser_mm"}]}.
StudyOutput run_pro3_wheelbase_study(const io::JsonNode& parameters, const StudyContext& ctx);

/// "pro3_max_step": parameters {"extension_mm"?, "landing_mm", "scan_step_mm",
/// "resolution_mm"}. The geometric highest single step of the wheel, beside the paper's
/// 20 cm step.
StudyOutput run_pro3_max_step_study(const io::JsonNode& parameters, const StudyContext& ctx);

}  // namespace wheelleg
