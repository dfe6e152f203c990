// Robot file -> SWhegPro3 model inputs (see pro3_setup.hpp).
#include "wheelleg/solvers/pro3_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "wheelleg/errors.hpp"
#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/solvers/rod_length.hpp"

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

ExtensionRange valid_extension_range(const Robot& robot) {
  const Pro3Linkage& k = require_pro3(robot);
  const Pro3Interval iv = robot_pro3_interval(robot, "--robot");
  auto wheel_ok = [&](double x) {
    try {
      (void)make_pro3_wheel(k, x);
      return true;
    } catch (const std::invalid_argument&) {
      return false;
    }
  };
  ExtensionRange r{iv.lo_mm, iv.hi_mm};
  if (!wheel_ok(r.hi_mm)) throw InputError("--robot: robot \"" + robot.name + "\": no wheel at the fully opened extension");
  if (!wheel_ok(r.lo_mm)) {
    double a = r.lo_mm, b = r.hi_mm;
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (a + b);
      (wheel_ok(m) ? b : a) = m;
    }
    r.lo_mm = std::min(r.hi_mm, std::ceil(b * 1000.0 - 1e-9) / 1000.0);
    if (!wheel_ok(r.lo_mm)) r.lo_mm = b;
  }
  return r;
}

std::string extension_range_text(const ExtensionRange& r) {
  auto mm = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    std::string s = buf;
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? std::string("0") : s;
  };
  return "[" + mm(r.lo_mm) + ", " + mm(r.hi_mm) + "] mm";
}

Pro3Wheel pro3_wheel_for(const Robot& robot, std::optional<double> extension_mm,
                         const std::string& flag) {
  const Pro3Linkage& k = require_pro3(robot);
  const double x = extension_mm.value_or(k.stroke_max_mm);
  auto outside = [&]() {
    std::ostringstream os;
    os << flag << ": " << x << " mm is outside the valid extension range "
       << extension_range_text(valid_extension_range(robot)) << " of robot \"" << robot.name << "\"";
    return InputError(os.str());
  };
  if (!std::isfinite(x) || x < k.stroke_min_mm || x > k.stroke_max_mm) throw outside();
  try {
    return make_pro3_wheel(k, x);
  } catch (const std::invalid_argument&) {
    throw outside();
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
