// Robot file -> SWhegPro3 model inputs (see pro3_setup.hpp).
#include "wheelleg/solvers/pro3_setup.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "wheelleg/errors.hpp"
#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/models/pro3_linkage.hpp"

namespace wheelleg {

namespace {
// As io::format_number(v): 6 significant digits (the models' layer does not include io/).
std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

const Pro3Linkage& require_pro3(const Robot& robot) {
  if (!robot.pro3)
    throw InputError("--robot: robot \"" + robot.name +
                     "\" has no SWhegPro3 wheel_linkage section (expected a three-impeller wheel robot)");
  return *robot.pro3;
}

Pro3Wheel pro3_wheel_for(const Robot& robot, std::optional<double> extension_mm,
                         const std::string& flag) {
  const Pro3Linkage& k = require_pro3(robot);
  const double x = extension_mm.value_or(k.stroke_max_mm);
  if (!std::isfinite(x) || x < k.stroke_min_mm || x > k.stroke_max_mm) {
    std::ostringstream os;
    os << flag << ": expected an extension in the push-rod stroke (" << k.stroke_min_mm
       << ", " << k.stroke_max_mm << "] mm, got " << x;
    throw InputError(os.str());
  }
  try {
    return make_pro3_wheel(k, x);
  } catch (const std::invalid_argument& e) {
    throw InputError(flag + ": " + e.what());
  }
}

ClimbOptions pro3_climb_options(const Robot& robot, double tread_mm, double riser_mm, ContactModel model,
                                std::optional<double> mu, bool until_steady) {
  ClimbOptions o;
  o.contact = model;
  o.until_steady = until_steady;
  if (mu && !(*mu > 0 && *mu <= 10))
    throw InputError("--friction: expected a friction coefficient in (0, 10], got " + number_text(*mu));
  const double slope = std::atan2(riser_mm, tread_mm);
  o.loads = climb::pro3_wheel_loads(robot, slope, robot.specs.hip_to_hip_mm, mu.value_or(0.0));
  return o;
}

ContactModel parse_contact_model(const std::string& flag, const std::string& text) {
  if (text == "rigid") return ContactModel::Rigid;
  if (text == "friction") return ContactModel::Friction;
  throw InputError(flag + ": expected rigid or friction, got \"" + text + "\"");
}

}  // namespace wheelleg
