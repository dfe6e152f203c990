#pragma once
/// @file pro3_setup.hpp
/// From a robot file to the SWhegPro3 models' inputs: the linkage, the opened wheel at an
/// extension, and the climb options (contact model, friction, load cases). Shared by the
/// solvers (climb_plan, climb_table), the studies and the commands. Failures are InputError
/// naming the flag the value came from.
#include <optional>
#include <string>

#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/robot.hpp"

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

}  // namespace wheelleg
