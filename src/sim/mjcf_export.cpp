#include "wheelleg/sim/mjcf_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::sim {

namespace {

/// Start clearance between the lowest capsule point and the ground, mm.
constexpr double kStartClearance_mm = 1.0;
/// Stair strip width beyond a wheel's side, mm (scene only).
constexpr double kStairSideMargin_mm = 40.0;

std::string num(double v) { return mjcf_num(v); }
std::string m(double mm) { return mjcf_m(mm); }

void check_module_count(std::optional<int> modules) {
  if (modules && (*modules < 2 || *modules > 12 || *modules % 2 != 0))
    throw InputError("--modules: expected an even module count from 2 to 12 (left/right pairs), got " + std::to_string(*modules));
}

std::string wheel_name(int axle, int axles, bool left) {
  std::string where = axles == 2 ? (axle == 0 ? "front" : "rear") : std::to_string(axle);
  return "wheel_" + where + (left ? "_left" : "_right");
}

}  // namespace

const DynamicsParams& require_dynamics(const Robot& robot) {
  if (!robot.dynamics)
    throw InputError("--robot: robot \"" + robot.name + "\" has no \"dynamics\" section, which the MuJoCo model needs");
  return *robot.dynamics;
}

double wheel_torque_limit_nm(const DriveTrain& d) {
  return d.motor_torque_constant_nm_per_a * d.motor_current_limit_a * d.reduction_ratio * d.belt_ratio *
         d.gearbox_efficiency;
}

// Paper, "Parameters of the Wheels" / "Wheel Module Control": the exact outline of
// models/pro3_wheel.hpp (notes section 10) approximated by capsules (notes section 14).
SpokeChain pro3_spoke_chain(const Robot& robot, std::optional<double> extension_mm) {
  const DynamicsParams& dyn = require_dynamics(robot);
  const Pro3Wheel w = pro3_wheel_for(robot, extension_mm);
  std::vector<ChainPart> parts;
  for (const auto& s : w.spokes) parts.push_back({s.link, s.arc});
  SpokeChain c;
  static_cast<CapsuleChain&>(c) = capsule_chain(parts, dyn.spoke_capsule_radius_mm, dyn.outline_max_chord_deviation_mm);
  c.hub_radius_mm = w.hub_radius_mm;
  c.spoke_reading = w.reading;
  // The hub plate: its circle is in the hull where no spoke covers it (sampled every 1 deg;
  // the perimeter of a convex polygon inscribed in it is below the circle's by < 0.003 %).
  if (c.hub_radius_mm > 0) {
    std::vector<planar::Vec2> pts;
    for (const auto& p : c.pieces) {
      pts.push_back(p.a);
      pts.push_back(p.b);
    }
    for (int i = 0; i < 360; ++i) pts.push_back(c.hub_radius_mm * planar::unit(2 * kPi * i / 360.0));
    c.hull_perimeter_mm = hull_perimeter_mm(pts) + 2.0 * kPi * c.capsule_radius_mm;
    c.max_radius_mm = std::max(c.max_radius_mm, c.hub_radius_mm + c.capsule_radius_mm);
    c.lowest_point_mm = std::max(c.lowest_point_mm, c.hub_radius_mm + c.capsule_radius_mm);
  }
  return c;
}

MjcfModel export_mjcf(const Robot& robot, const MjcfRequest& req) {
  const DynamicsParams& dyn = require_dynamics(robot);
  const RobotSpecs& sp = robot.specs;
  if (sp.drive_motor_count % 2 != 0)
    throw InputError("--robot: the MuJoCo export needs wheel modules in left/right pairs, got " +
                     std::to_string(sp.drive_motor_count));
  check_module_count(req.modules);
  MjcfModel out;
  MjcfLayout& L = out.layout;
  L.chain = pro3_spoke_chain(robot, req.extension_mm);
  L.extension_mm = req.extension_mm.value_or(require_pro3(robot).stroke_max_mm);
  L.modules = req.modules.value_or(sp.drive_motor_count);
  const int axles = L.modules / 2, base_axles = sp.drive_motor_count / 2;
  L.wheelbase_mm = req.wheelbase_mm.value_or(std::max(1, axles - 1) * sp.hip_to_hip_mm);
  const double spacing = L.wheelbase_mm / std::max(1, axles - 1);
  if (!std::isfinite(L.wheelbase_mm) || spacing < 2 * L.chain.max_radius_mm || L.wheelbase_mm > kMaxLength_mm)
    throw InputError("--wheelbase: " + io::format_number(L.wheelbase_mm) + " mm is unreachable: " +
                     (axles > 2 ? "neighbouring wheels (" + io::format_number(spacing) + " mm apart) overlap" : std::string("the wheels overlap")) +
                     " below two maximum radii (" + io::format_number(2 * L.chain.max_radius_mm) + " mm)");
  L.track_mm = sp.leg_to_leg_mm;
  L.module_mass_kg = sp.module_mass_kg;
  // The body keeps its mass whatever the module count (notes section 18).
  L.body_mass_kg = sp.total_mass_kg - sp.drive_motor_count * sp.module_mass_kg;
  L.total_mass_kg = L.modules == sp.drive_motor_count ? sp.total_mass_kg : L.body_mass_kg + L.modules * sp.module_mass_kg;
  if (L.body_mass_kg <= 0) throw InputError("--robot: total_mass_kg must exceed the modules' mass");
  const double body_length_mm = sp.body_length_mm + (axles - base_axles) * sp.hip_to_hip_mm;
  L.wheel_torque_limit_nm = wheel_torque_limit_nm(robot.drive);
  L.initial_hub_height_mm = L.chain.lowest_point_mm + kStartClearance_mm;
  if (req.stair) {
    const StairScene& s = *req.stair;
    check_stair(s, "--stair", "--stair", "--stair");
    if (!req.ground) throw InputError("--stair: a stair needs the ground");
    L.stair = s;
  }
  for (int a = 0; a < axles; ++a) {
    const double x = axles == 1 ? 0.0 : L.wheelbase_mm / 2 - L.wheelbase_mm * a / (axles - 1);
    for (bool left : {true, false}) {
      L.wheel_names.push_back(wheel_name(a, axles, left));
      L.hub_xy_mm.push_back({x, (left ? 0.5 : -0.5) * L.track_mm});
    }
  }
  const double front_x = L.wheelbase_mm / 2;
  const double first_riser_x = front_x + L.chain.max_radius_mm + dyn.approach_gap_mm;

  std::ostringstream x;
  x << "<mujoco model=\"" << robot.name << "\">\n";
  x << "  <!-- Generated by wheelleg (issue 11) from robot file " << robot.source << " (sha256 " << robot.sha256 << ").\n"
    << "       SI units (m, kg, s, rad, N m). Frame: x forward, y left, z up.\n"
    << "       Spokes: exact SWhegPro3 outline (spoke reading " << L.chain.spoke_reading << ") at extension "
    << num(L.extension_mm) << " mm, each arc as " << L.chain.arc_chords << " chords plus one "
    << (L.chain.hub_radius_mm > 0 ? "pivot-root" : "hub-root") << " link, capsules of radius " << num(L.chain.capsule_radius_mm) << " mm"
    << (L.chain.hub_radius_mm > 0 ? "; hub plate of radius " + num(L.chain.hub_radius_mm) + " mm as a cylinder of that radius plus the capsule radius" : std::string())
    << ".\n"
    << "       Largest deviation of the capsule centrelines from the exact outline: " << num(L.chain.max_deviation_mm) << " mm.\n"
    << "       Wheel torque limit " << num(L.wheel_torque_limit_nm) << " N m = Kt * I_max * reduction * belt * efficiency.\n"
    << "       Values the paper does not give come from the robot file's \"dynamics\" section (labelled assumptions). -->\n";
  x << mjcf_head(dyn, robot.contact.friction_coefficient);
  x << "  <worldbody>\n";
  if (req.ground) {
    // World geoms collide with the robot only (contype 0); robot geoms never with each other (conaffinity 0).
    x << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"3\"/>\n";
    // Collision bits: spokes 1, body box 2. A wheel strip meets only spokes, the middle strip
    // only the body box (the wheels run 49 mm outside it), the ground both.
    if (L.stair && L.stair->steps > 0)
      x << stair_strips_xml(*L.stair, first_riser_x, dyn.landing_length_mm, L.track_mm,
                            0.5 * dyn.wheel_width_mm + kStairSideMargin_mm, "", L.riser_x_mm);
  }
  const double mb = L.body_mass_kg;
  const double cog = robot.mass.cog_height_above_hub_line_mm;
  x << "    <body name=\"body\" pos=\"0 0 " << m(L.initial_hub_height_mm) << "\">\n";
  x << "      <freejoint name=\"root\"/>\n";
  x << "      <inertial pos=\"0 0 " << m(cog) << "\" mass=\"" << num(mb) << "\" diaginertia=\""
    << box_diaginertia(mb, body_length_mm, sp.body_width_mm, sp.body_height_mm) << "\"/>\n";
  x << "      <geom name=\"body_box\" type=\"box\" contype=\"2\" conaffinity=\"0\" pos=\"0 0 " << m(cog) << "\" size=\""
    << m(body_length_mm / 2) << ' ' << m(sp.body_width_mm / 2) << ' ' << m(sp.body_height_mm / 2) << "\"/>\n";
  for (std::size_t i = 0; i < L.wheel_names.size(); ++i) {
    const std::string& name = L.wheel_names[i];
    const planar::Vec2 hub = L.hub_xy_mm[i];
    x << "      <body name=\"" << name << "\" pos=\"" << m(hub.x) << ' ' << m(hub.y) << " 0\">\n";
    x << "        <inertial pos=\"0 0 0\" mass=\"" << num(L.module_mass_kg) << "\" diaginertia=\""
      << num(dyn.wheel_module_transverse_inertia_kg_m2) << ' ' << num(dyn.wheel_module_axial_inertia_kg_m2) << ' '
      << num(dyn.wheel_module_transverse_inertia_kg_m2) << "\"/>\n";
    // Positive rotation about +y rolls the wheel forward (+x); the planar outline turns
    // clockwise when driving forward (notes section 10), i.e. planar (x, y) -> MJCF (x, z).
    x << "        <joint name=\"hinge_" << name.substr(6) << "\" type=\"hinge\" axis=\"0 1 0\" armature=\""
      << num(dyn.wheel_reflected_rotor_inertia_kg_m2) << "\"/>\n";
    if (L.chain.hub_radius_mm > 0)
      x << "        <geom name=\"" << name << "_hub_plate\" type=\"cylinder\" contype=\"1\" conaffinity=\"0\" size=\""
        << m(L.chain.hub_radius_mm + L.chain.capsule_radius_mm) << "\" fromto=\"0 " << m(-0.5 * dyn.wheel_width_mm) << " 0 0 "
        << m(0.5 * dyn.wheel_width_mm) << " 0\"/>\n";
    int piece = 0;
    for (const auto& s : L.chain.pieces)
      x << mjcf_capsule(name + "_spoke_" + std::to_string(piece++), s, L.chain.capsule_radius_mm, "        ");
    x << "      </body>\n";
  }
  x << "    </body>\n  </worldbody>\n  <actuator>\n";
  for (const auto& name : L.wheel_names) {
    x << "    <velocity name=\"drive_" << name.substr(6) << "\" joint=\"hinge_" << name.substr(6) << "\" kv=\""
      << num(dyn.velocity_gain_nm_s_per_rad) << "\" forcelimited=\"true\" forcerange=\"" << num(-L.wheel_torque_limit_nm)
      << ' ' << num(L.wheel_torque_limit_nm) << "\"/>\n";
  }
  x << "  </actuator>\n</mujoco>\n";
  out.xml = x.str();
  return out;
}

nlohmann::json mjcf_summary_json(const Robot& robot, const MjcfLayout& L) {
  const DynamicsParams& dyn = require_dynamics(robot);
  nlohmann::json hubs = nlohmann::json::array();
  for (std::size_t i = 0; i < L.wheel_names.size(); ++i)
    hubs.push_back({{"name", L.wheel_names[i]}, {"x_mm", L.hub_xy_mm[i].x}, {"y_mm", L.hub_xy_mm[i].y}});
  nlohmann::json j = {
      {"robot", robot.name},
      {"extension_mm", L.extension_mm},
      {"wheelbase_mm", L.wheelbase_mm},
      {"track_mm", L.track_mm},
      {"hubs", hubs},
      {"mass_kg", {{"total", L.total_mass_kg}, {"body", L.body_mass_kg}, {"module", L.module_mass_kg}, {"modules", L.modules}}},
      {"wheel_torque_limit_nm", L.wheel_torque_limit_nm},
      {"spokes", {{"spoke_reading", L.chain.spoke_reading},
                  {"hub_plate_radius_mm", L.chain.hub_radius_mm},
                  {"arc_chords", L.chain.arc_chords},
                  {"capsules_per_wheel", L.chain.pieces.size()},
                  {"capsule_radius_mm", L.chain.capsule_radius_mm},
                  {"max_outline_deviation_mm", L.chain.max_deviation_mm},
                  {"hull_perimeter_mm", L.chain.hull_perimeter_mm},
                  {"max_radius_mm", L.chain.max_radius_mm}}},
      {"friction_coefficient", robot.contact.friction_coefficient},
      {"timestep_s", dyn.timestep_s},
      {"initial_hub_height_mm", L.initial_hub_height_mm}};
  if (L.stair)
    j["stair"] = {{"tread_mm", L.stair->tread_mm}, {"riser_mm", L.stair->riser_mm}, {"steps", L.stair->steps},
                  {"riser_x_mm", L.riser_x_mm}};
  else
    j["stair"] = nullptr;
  return j;
}

}  // namespace wheelleg::sim
