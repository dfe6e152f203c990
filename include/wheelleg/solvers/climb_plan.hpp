#pragma once
/// @file climb_plan.hpp
/// Per-stair decisions for SWhegPro3: the push-rod extension under an objective, with the
/// climb verdict at that extension (models/stair_climb.hpp, friction model by default).
///
/// Objectives (`rod-length --objective`):
///   - t-aim     : the paper's rule T(x) = T_Aim (section "Wheel Module Control"), clamped to
///                 the stroke (solvers/rod_length.hpp);
///   - clearance : the extension that maximises the least spoke-riser clearance among the
///                 extensions that climb (status "ok");
///   - pitch     : the extension that minimises the body-pitch RMSE about the stair slope over
///                 one steady cycle, with the robot's wheelbase (solvers/wheelbase.hpp).
/// clearance and pitch are solved by NLopt LN_BOBYQA, bounded to the climbable stroke,
/// from kPlanStarts evenly spaced seeds (multistart); an extension that does not climb scores
/// a penalty. Every solve reports algorithm, evaluations and status. Lengths mm, angles deg
/// only in *_deg fields.
#include <map>
#include <optional>
#include <string>

#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/solvers/wheelbase.hpp"

namespace wheelleg {

enum class RodObjective { TAim, Clearance, Pitch };
/// "t-aim", "clearance", "pitch".
std::string to_string(RodObjective o);
/// Parses the names above; anything else throws InputError naming `flag`.
RodObjective parse_rod_objective(const std::string& flag, const std::string& text);

/// Seeds of the multistart, evenly spaced over the climbable stroke.
inline constexpr int kPlanStarts = 8;

/// The climb verdict at one extension, as rod-length, rod-table and plan report it.
struct ClimbVerdict {
  std::string status;            ///< "ok", "no_steady_state", "cannot_climb"
  std::string reason;            ///< cannot_climb / no_steady_state: why
  int riser_contacts = 0;
  double slip_mm = 0;
  double least_clearance_mm = 0;
  double max_friction_ratio = 0;
  double max_torque_nm = 0;
};
ClimbVerdict verdict_of(const ClimbResult& climb);

/// How much of a climb to compute. The verdict is the periodic orbit's in every case
/// (ClimbOptions::until_steady, docs/paper-notes.md §19), so it is the same at every detail.
enum class ClimbDetail {
  Verdict,  ///< the approach and the return map only: no clearance, coarse samples
  Steady,   ///< the approach and the orbit's cycle: the verdict, the least clearance (approach and
            ///< steady cycle) and the steady cycle for the pitch metrics (tables, designs, objectives)
  Full,     ///< also the simulated transient until the climb repeats (at most kClimbStepCap steps):
            ///< the whole trajectory and its statistics (climb, plan's reported climbs, studies)
  SteadyWhereOk,  ///< Steady where the verdict is "ok"; a climb already known not to be ok (a fast
                  ///< drift) stops there, its verdict only "not ok" (ClimbOptions::stop_when_not_ok:
                  ///< the rod-length objectives, which score every such climb alike)
  VerdictOk,      ///< Verdict, stopping as SteadyWhereOk does: only whether the verdict is "ok"
                  ///< (the verdict maps of the studies)
};

/// The climb of the robot's wheel at extension `x` on a stair of kClimbStepCap steps, its
/// verdict from the periodic orbit. Throws InputError when x lies outside the wheel's
/// buildable stroke.
ClimbResult climb_at(const Robot& robot, double tread_mm, double riser_mm, double extension_mm,
                     ContactModel model = ContactModel::Friction, std::optional<double> mu = std::nullopt,
                     ClimbDetail detail = ClimbDetail::Full);

/// Body pitch over one steady cycle with wheelbase W (the robot's hip_to_hip_mm by default).
struct PitchMetrics {
  bool available = false;        ///< false when the climb has no steady cycle
  double wheelbase_mm = 0;
  double pitch_rmse_deg = 0;
  double delta_J_deg = 0;        ///< the paper's Delta-J (max J - min J) over the cycle
  double D_bar_deg = 0;          ///< the paper's D-bar (mean J - S)
  double centre_rmse_mm = 0;
};
PitchMetrics pitch_metrics(const ClimbResult& climb, double wheelbase_mm);

/// The lowest extension at which the wheel can be built (make_pro3_wheel: chain reading L5 >= 1
/// mm, pivoted reading the stroke's bottom), and the stroke top.
struct ClimbableStroke {
  double lo_mm = 0, hi_mm = 0;
};
ClimbableStroke climbable_stroke(const Robot& robot);

/// One objective's choice for one stair.
struct ExtensionChoice {
  RodObjective objective = RodObjective::TAim;
  std::string status;            ///< "ok"; t-aim: the rod status ("beyond_max_extension", ...);
                                 ///< clearance/pitch: "no_climbing_extension" when none climbs
  double extension_mm = 0;
  double objective_value = 0;    ///< clearance mm (max) or pitch RMSE deg (min); t-aim: T - T_Aim
  ClimbVerdict climb;
  PitchMetrics pitch;
  SolverReport solver;
};

/// The objective values of the climbs of one stair by extension (ClimbDetail::Steady), shared by
/// the clearance and pitch objectives of one plan: their multistarts evaluate the same seeds and
/// initial steps, and a climb is a function of the extension, so each is computed once. Valid
/// for one robot, stair, contact model, friction and wheelbase: choose_extension throws
/// std::invalid_argument when a memo filled for other ones is passed.
struct ExtensionClimbMemo {
  struct Values {
    bool ok = false;               ///< verdict "ok"
    double clearance_mm = 0;
    bool pitch_available = false;
    double pitch_rmse_deg = 0;
  };
  std::map<double, Values> by_extension_mm;
  const Robot* robot = nullptr;
  double tread_mm = 0, riser_mm = 0, wheelbase_mm = 0;
  ContactModel model = ContactModel::Friction;
  std::optional<double> mu;
};

/// Chooses the extension for `objective` and climbs there. `wheelbase_mm` <= 0 uses the
/// robot's hip_to_hip_mm.
/// The clearance and pitch objectives climb at ClimbDetail::Steady (through `memo` when given);
/// the climb reported at the chosen extension at `detail`. The multistart's starts run on
/// `threads` (1: one at a time; 0: up to two, parallel.hpp); the choice, the solver's
/// report and every value are the same at any thread count.
ExtensionChoice choose_extension(const Robot& robot, double tread_mm, double riser_mm, RodObjective objective,
                                 ContactModel model = ContactModel::Friction, std::optional<double> mu = std::nullopt,
                                 double wheelbase_mm = 0, ClimbDetail detail = ClimbDetail::Full,
                                 ExtensionClimbMemo* memo = nullptr, unsigned threads = 1);

}  // namespace wheelleg
