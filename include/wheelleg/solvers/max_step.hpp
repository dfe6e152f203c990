#pragma once
/// @file max_step.hpp
/// Highest single step the SWhegPro3 wheel can climb (models/stair_climb.hpp): flat
/// approach, one riser, then a long landing; by geometry alone with the rigid contact model,
/// or with friction and the motor's torque limit.
///
/// The paper ("Highest single step") reports that the robot climbs a 20 cm step and that
/// higher steps fail for lack of friction and rear-wheel torque, not geometry. This solver
/// gives the geometric limit to compare against.
#include <string>

#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg {

struct MaxStepOptions {
  double landing_mm = 600;      ///< the step's top (its "tread"), long enough to roll onto
  double scan_step_mm = 5;      ///< coarse scan from scan_from_mm upwards
  double scan_from_mm = 10;
  double resolution_mm = 0.1;   ///< bisection stops when the bracket is this narrow
  /// Contact model of each climb. Friction needs `robot` (its loads: the body pitched by
  /// atan(riser / wheelbase) while the front wheel is on the step).
  ContactModel contact = ContactModel::Rigid;
  const Robot* robot = nullptr;
};

struct MaxStepResult {
  std::string status = "ok";     ///< "ok", or "no_limit_found" when every scanned riser climbs
  double max_riser_mm = 0;       ///< highest riser that climbs (lower end of the bracket)
  double first_failing_riser_mm = 0;  ///< upper end of the bracket
  std::string limiting_reason;   ///< why the first failing riser does not climb
  int climbs_simulated = 0;
  double scan_to_mm = 0;         ///< the scan's upper end (2 x the wheel's max radius)
};

/// Scans risers scan_from_mm, +scan_step_mm, ... up to 2 max_radius and bisects between the
/// last riser that climbs and the first that does not, to resolution_mm. "The wheel climbs"
/// means simulate_climb() reports status "ok" for one step. The scan, not an assumption of
/// monotonicity, finds the first failure; heights below it all climbed at the scan's spacing.
/// Throws std::invalid_argument for non-positive options.
MaxStepResult max_single_step(const Pro3Wheel& wheel, const MaxStepOptions& options = {});

}  // namespace wheelleg
