#pragma once
/// @file wheelbase.hpp
/// SWhegPro3 wheelbase identification (paper, section "Wheelbase Identification"):
/// both wheels follow the same ideal trajectory; the body rides on the two hubs; the
/// wheelbase that minimises the RMSE of the body centre's motion is the optimum.
///
/// Definitions (docs/paper-notes.md, "SWhegPro3 wheel shape, climbing and wheelbase"):
///   - the trajectory is the steady-state periodic hub path of models/stair_climb.hpp,
///     extended exactly periodically: hub(phi + 120 deg) = hub(phi) + (L, H);
///   - for wheelbase W, with the front hub at wheel angle phi_f, the rear hub is the point of
///     the same trajectory at straight-line distance W behind (phi_r < phi_f), tracked
///     continuously over the cycle;
///   - body centre = midpoint of the hubs; body pitch = angle of the hub line;
///   - time is proportional to the front wheel angle (constant front-wheel speed: the front
///     wheels are the main driving wheels, section "Motor Control System");
///   - RMSE = root mean square of the body centre's perpendicular deviation from a straight
///     line at the stair slope atan(H/L), with the offset that fits best (the mean removed),
///     over exactly one whole steady-state cycle of the front wheel (120 deg), sampled
///     uniformly; by periodicity any whole number of cycles gives the same value;
///   - pitch RMSE is taken about the stair slope; the paper's cost J = sqrt(phi^2 + theta^2 +
///     psi^2) reduces to |pitch| (roll = yaw = 0 on parallel stairs).
/// Lengths mm, angles rad (degrees only in fields named *_deg). Failures throw
/// std::invalid_argument (callers validate user input first).
#include <optional>
#include <string>
#include <vector>

#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/progress.hpp"

namespace wheelleg {

/// The steady-state cycle of a climb, extended periodically. Keeps a pointer to `climb`,
/// which must outlive it.
class PeriodicTrajectory {
 public:
  /// Throws std::invalid_argument when `climb` has no steady state.
  explicit PeriodicTrajectory(const ClimbResult& climb);
  planar::Vec2 hub(double phi_rad) const;
  double phi_base_rad() const { return phi_base_; }
  double period_rad() const { return period_; }
  double tread_mm() const { return L_; }
  double riser_mm() const { return H_; }
  double slope_rad() const;

 private:
  const ClimbResult* climb_;
  double phi_base_ = 0, period_ = 0, L_ = 0, H_ = 0;
};

/// One time sample of the two-wheel body.
struct BodySample {
  double front_phi_rad = 0, rear_phi_rad = 0;
  planar::Vec2 front_hub, rear_hub, centre;
  double pitch_rad = 0;
  double deviation_mm = 0;   ///< centre's perpendicular deviation from the best-fit line
};

struct WheelbaseEval {
  double wheelbase_mm = 0;
  double rmse_mm = 0;
  double pitch_rmse_deg = 0;
  double cost_mean_deviation_deg = 0;  ///< paper's D-bar: mean(J) - S over the cycle
  double cost_gap_deg = 0;             ///< paper's Delta-J: max(J) - min(J) over the cycle
  double phase_mean_deg = 0;           ///< mean front - rear wheel angle
  double phase_min_deg = 0, phase_max_deg = 0;
};

/// Evaluates wheelbase W over one cycle with `samples` uniform front-wheel angles. Throws
/// std::invalid_argument for W <= 0 or samples < 8. Fills `series` if given.
WheelbaseEval evaluate_wheelbase(const PeriodicTrajectory& traj, double wheelbase_mm,
                                 int samples = 360, std::vector<BodySample>* series = nullptr);

struct WheelbaseSweepOptions {
  double min_mm = 0;     ///< 0 = two maximum wheel radii (wheels do not interfere)
  double max_mm = 0;     ///< 0 = min + one stair period sqrt(L^2 + H^2)
  double step_mm = 1;
  int samples = 360;     ///< front-wheel samples per cycle
  int starts = 12;       ///< NLopt COBYLA runs from evenly spaced seeds over the range
  ProgressFn progress;   ///< told after each sweep point and each NLopt start (empty = silent)
};

struct SolverReport {
  std::string algorithm;
  int evaluations = 0;
  std::string status;    ///< NLopt result name of the best run, e.g. "XTOL_REACHED"
  bool converged = false;///< false for MAXEVAL_REACHED / MAXTIME_REACHED / failures
};

struct WheelbaseStudy {
  double lo_mm = 0, hi_mm = 0, step_mm = 0;
  std::vector<WheelbaseEval> sweep;
  WheelbaseEval sweep_best;   ///< lowest RMSE of the sweep
  WheelbaseEval optimum;      ///< NLopt multistart optimum (independent of the sweep)
  SolverReport solver;
};

/// Default lower bound: two maximum wheel radii.
double wheelbase_lower_bound_mm(const Pro3Wheel& wheel);

/// Default upper bound for a lower bound `lo`: lo + sqrt(L^2 + H^2).
double wheelbase_default_upper_mm(double lo_mm, double tread_mm, double riser_mm);

/// Sweeps and refines. Throws std::invalid_argument on an empty or inverted range, a
/// non-positive step, fewer than 2 points, or a lower bound below 2 max radius.
WheelbaseStudy solve_wheelbase(const PeriodicTrajectory& traj, const Pro3Wheel& wheel,
                               const WheelbaseSweepOptions& options = {});

/// Two wheels on the actual (not periodic) trajectory of `climb`: for every output sample
/// of the front wheel, the rear hub at straight-line distance W behind. Empty entries where
/// the trajectory does not yet reach W behind the front hub. `deviation_mm` is left 0.
std::vector<std::optional<BodySample>> climb_two_wheel(const ClimbResult& climb, double wheelbase_mm);

/// Name of an NLopt result code ("XTOL_REACHED", ...).
std::string nlopt_result_name(int code);

}  // namespace wheelleg
