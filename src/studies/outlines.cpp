#include "wheelleg/studies/outlines.hpp"

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/outline_writer.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"

namespace wheelleg {

Outline robot_outline(const Robot& robot, std::optional<double> extension_mm, std::optional<double> rod_mm) {
  if (robot.pro3) {
    if (rod_mm) throw InputError("--rod: robot \"" + robot.name + "\" has a SWhegPro3 wheel; give --extension");
    const Pro3Wheel w = pro3_wheel_for(robot, extension_mm, "--extension");
    Outline o = pro3_outline(w, robot.name);
    o.configuration = "extension " + io::format_number(w.extension_mm) + " mm, spoke reading " + w.reading;
    return o;
  }
  if (robot.pro) {
    if (extension_mm)
      throw InputError("--extension: robot \"" + robot.name + "\" has SWhegPro half-rims; give --rod");
    const RimTriangle t = rim_triangle(robot);
    const double l = rod_mm.value_or(t.closed_rod_mm);
    auto pose = module_pose_for_rods(robot_sleg(robot), t, l, l);
    if (!pose) {
      const auto r = assemblable_range(t);
      throw InputError("--rod: a push rod of " + io::format_number(l) + " mm cannot be assembled (" +
                       io::format_number(r.min_mm) + " to " + io::format_number(r.max_mm) + " mm)");
    }
    return sleg_outline(*pose, robot.name, "rod " + io::format_number(l) + " mm");
  }
  throw InputError("--robot: robot \"" + robot.name + "\" has neither a wheel_linkage nor a rim_transform section");
}

std::string render_outline(const Outline& outline, const std::string& format) {
  if (format == "svg") return io::outline_svg(outline);
  if (format == "dxf") return io::outline_dxf(outline);
  if (format == "csv") return io::outline_csv(outline);
  throw InputError("--format: expected svg, dxf or csv, got \"" + format + "\"");
}

}  // namespace wheelleg
