#pragma once
/// @file pro3_climb_studies.hpp
/// SWhegPro3 climbing studies: the wheelbase RMSE sweep (paper, "Wheelbase
/// Identification"), the dynamic phase difference (paper, "Motor Control System") and the
/// spoke-riser check (paper, "Parameters of the Wheels"). Shared by `wheelleg wheelbase`,
/// `wheelleg climb` and the problem-file study "pro3_wheelbase".
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "wheelleg/io/replay_writer.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/progress.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/solvers/wheelbase.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg {


struct WheelbaseRequest {
  double tread_mm = 300, riser_mm = 160;
  std::optional<double> extension_mm;   ///< default fully opened
  double min_mm = 0, max_mm = 0;        ///< 0 = the study's defaults (see wheelbase.hpp)
  double step_mm = 1;
  std::optional<int> steps;             ///< exactly this many steps; default: until steady (kClimbStepCap)
  ContactModel contact = ContactModel::Friction;
  std::optional<double> friction;       ///< mu override
  int samples = 360;
  ProgressFn progress;                  ///< the climb, then each sweep point and NLopt start
};

/// Runs climb + sweep + refinement. The JSON has "status": "ok", "cannot_climb" (with
/// "reason" and "where_x_mm") or "no_steady_state" (it climbs but never settles into a
/// periodic cycle, so there is nothing to measure; with "reason"), "optimum", "sweep", "bounds_mm", "solver", and context. When `study` is given
/// and the status is ok it receives the full sweep. Range errors throw std::invalid_argument.
nlohmann::json wheelbase_report(const Robot& robot, const WheelbaseRequest& req,
                                WheelbaseStudy* study = nullptr, ClimbResult* climb = nullptr);

/// The trajectory table, one row per output step (the columns of `climb --csv`,
/// docs/formats.md), at the CSV's precision (6 decimals); with a wheelbase also the rear
/// hub, the body pitch, the phase difference and the cost J (empty before the rear wheel has
/// a sample). The one home of these columns: climb_csv() prints it, the climb replay
/// (studies/replays.hpp) shows it.
io::ReplayTable climb_table(const ClimbResult& climb, std::optional<double> wheelbase_mm);

/// Trajectory CSV: climb_table() as CSV.
std::string climb_csv(const ClimbResult& climb, std::optional<double> wheelbase_mm);

/// A sample's contact phase for people, figures and replays: "riser contact" (the contact
/// is on a riser face), else by the motion: "stick" (pivot or roll), "slide" (double
/// slide) or "drop".
enum class ContactPhase { Stick, Slide, Drop, RiserContact };
ContactPhase contact_phase(const ClimbSample& s);
std::string to_string(ContactPhase p);
/// The colour of each phase in figures and replays ("#2ca02c" stick, "#ff7f0e" slide,
/// "#d62728" drop, "#1f77b4" riser contact).
const char* contact_phase_colour(ContactPhase p);

/// Sweep CSV: wheelbase_mm, rmse_mm, pitch_rmse_deg, cost_mean_deviation_deg, cost_gap_deg.
std::string sweep_csv(const WheelbaseStudy& study);

/// The wheel's reading and sizes as JSON: spoke_reading, kind, max_radius_mm, tip_radius_mm,
/// L0_mm, L5_mm, alpha6_deg, and for the pivoted reading alpha2_deg and hub_radius_mm.
nlohmann::json pro3_wheel_json(const Pro3Wheel& wheel);

/// Summary of a climb as JSON (status, reason, steady state, spoke-riser check, and with the
/// orbit analysed `periodic_orbit`, periodic_orbit_json).
nlohmann::json climb_summary_json(const ClimbResult& climb);
/// The climb's periodic orbit (docs/formats.md, `periodic_orbit`): found, stable, marginal,
/// multiplier, fixed_point {state_mm, contact, contact_from_nosing_mm}, steps_to_settle,
/// method, fate, drift_per_step_mm, evaluations, section, and fixed_points when scanned.
nlohmann::json periodic_orbit_json(const ClimbResult& climb);

/// "pro3_wheelbase": parameters {"tread_mm", "riser_mm", "extension_mm"?, "steps"?,
/// "step_mm"?, "samples_per_cycle"?, "clearly_worse_ratio", "phase_series_points"?,
/// "check_stairs"?: [{"id", "tread_mm", "riser_mm"}]}.
StudyOutput run_pro3_wheelbase_study(const io::JsonNode& parameters, const StudyContext& ctx);

/// "pro3_max_step": parameters {"extension_mm"?, "landing_mm", "scan_step_mm",
/// "resolution_mm"}. The geometric highest single step of the wheel, beside the paper's
/// 20 cm step.
StudyOutput run_pro3_max_step_study(const io::JsonNode& parameters, const StudyContext& ctx);

}  // namespace wheelleg
