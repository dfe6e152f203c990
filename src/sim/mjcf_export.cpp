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

constexpr double kMmToM = 1e-3;
/// Samples per chain piece and per exact part when measuring the deviation.
constexpr int kDeviationSamples = 64;
/// Start clearance between the lowest capsule point and the ground, mm.
constexpr double kStartClearance_mm = 1.0;
/// Stair strip width beyond a wheel's side, mm (scene only).
constexpr double kStairSideMargin_mm = 40.0;

/// A number for the XML: 10 significant digits, C locale, deterministic.
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v == 0 ? 0.0 : v);
  return buf;
}
std::string m(double mm) { return num(mm * kMmToM); }

double distance_to_pieces(planar::Vec2 p, const std::vector<planar::Segment>& pieces) {
  double best = INFINITY;
  for (const auto& s : pieces) best = std::min(best, planar::distance(p, s));
  return best;
}

/// Perimeter of the convex hull of `pts` (Andrew's monotone chain).
double hull_perimeter(std::vector<planar::Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](planar::Vec2 a, planar::Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return 0;
  std::vector<planar::Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && planar::cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && planar::cross(h[k - 1] - h[k - 2], pts[i - 1] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  double per = 0;
  for (std::size_t i = 0; i < h.size(); ++i) per += planar::norm(h[(i + 1) % h.size()] - h[i]);
  return per;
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

void check_stair(const StairScene& s, const std::string& tread_flag, const std::string& riser_flag,
                 const std::string& steps_flag) {
  auto range = [](double lo, double hi) {
    return "[" + io::format_number(lo) + ", " + io::format_number(hi) + "] mm";
  };
  if (!(s.tread_mm >= kMinStairTread_mm && s.tread_mm <= kMaxSceneTread_mm))
    throw InputError(tread_flag + ": expected a tread in " + range(kMinStairTread_mm, kMaxSceneTread_mm) + ", got " +
                     io::format_number(s.tread_mm) + " (" + kStairLimitsReason + ")");
  if (!(s.riser_mm >= kMinStairRiser_mm && s.riser_mm <= kMaxStairRiser_mm))
    throw InputError(riser_flag + ": expected a riser in " + range(kMinStairRiser_mm, kMaxStairRiser_mm) + ", got " +
                     io::format_number(s.riser_mm) + " (" + kStairLimitsReason + ")");
  if (s.steps < 0 || s.steps > kMaxStairSteps)
    throw InputError(steps_flag + ": expected 0 to " + std::to_string(kMaxStairSteps) + " steps, got " + std::to_string(s.steps));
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
  SpokeChain c;
  c.capsule_radius_mm = dyn.spoke_capsule_radius_mm;
  c.hub_radius_mm = w.hub_radius_mm;
  c.spoke_reading = w.reading;
  const double r = w.r2_mm;
  // Chord of angle a has sagitta r (1 - cos(a / 2)).
  const double max_chord_angle = 2.0 * std::acos(std::max(-1.0, 1.0 - dyn.outline_max_chord_deviation_mm / r));
  c.arc_chords = std::max(1, static_cast<int>(std::ceil(w.arc_sweep_rad / max_chord_angle - 1e-12)));
  for (const auto& s : w.spokes) {
    c.pieces.push_back(s.link);
    for (int i = 0; i < c.arc_chords; ++i) {
      const double a0 = s.arc.start_rad + s.arc.sweep_rad * i / c.arc_chords;
      const double a1 = s.arc.start_rad + s.arc.sweep_rad * (i + 1) / c.arc_chords;
      c.pieces.push_back({s.arc.point_at(a0), s.arc.point_at(a1)});
    }
  }
  // Deviation both ways: exact outline -> chain and chain -> exact outline, sampled.
  double dev = 0;
  for (const auto& s : w.spokes) {
    const int n = kDeviationSamples * c.arc_chords;
    for (int i = 0; i <= n; ++i)
      dev = std::max(dev, distance_to_pieces(s.arc.point_at(s.arc.start_rad + s.arc.sweep_rad * i / n), c.pieces));
  }
  for (const auto& p : c.pieces) {
    for (int i = 0; i <= kDeviationSamples; ++i) {
      const planar::Vec2 q = p.a + (static_cast<double>(i) / kDeviationSamples) * (p.b - p.a);
      double best = INFINITY;
      for (const auto& s : w.spokes) best = std::min({best, planar::distance(q, s.arc), planar::distance(q, s.link)});
      dev = std::max(dev, best);
    }
  }
  c.max_deviation_mm = dev;
  std::vector<planar::Vec2> pts;
  double lowest = 0, reach = 0;
  for (const auto& p : c.pieces) {
    for (planar::Vec2 v : {p.a, p.b}) {
      pts.push_back(v);
      lowest = std::min(lowest, v.y);
      reach = std::max(reach, planar::norm(v));
    }
  }
  // The hub plate: its circle is in the hull where no spoke covers it (sampled every 1 deg;
  // the perimeter of a convex polygon inscribed in it is below the circle's by < 0.003 %).
  if (c.hub_radius_mm > 0) {
    for (int i = 0; i < 360; ++i) pts.push_back(c.hub_radius_mm * planar::unit(2 * kPi * i / 360.0));
    lowest = std::min(lowest, -c.hub_radius_mm);
    reach = std::max(reach, c.hub_radius_mm);
  }
  // The capsules are the chain swept by a disc: hull perimeter grows by 2 pi rho.
  c.hull_perimeter_mm = hull_perimeter(pts) + 2.0 * kPi * c.capsule_radius_mm;
  c.max_radius_mm = reach + c.capsule_radius_mm;
  c.lowest_point_mm = -lowest + c.capsule_radius_mm;
  return c;
}

MjcfModel export_mjcf(const Robot& robot, const MjcfRequest& req) {
  const DynamicsParams& dyn = require_dynamics(robot);
  const RobotSpecs& sp = robot.specs;
  if (sp.drive_motor_count % 2 != 0)
    throw InputError("--robot: the MuJoCo export needs wheel modules in left/right pairs, got " +
                     std::to_string(sp.drive_motor_count));
  MjcfModel out;
  MjcfLayout& L = out.layout;
  L.chain = pro3_spoke_chain(robot, req.extension_mm);
  L.extension_mm = req.extension_mm.value_or(require_pro3(robot).stroke_max_mm);
  L.wheelbase_mm = req.wheelbase_mm.value_or(sp.hip_to_hip_mm);
  if (!std::isfinite(L.wheelbase_mm) || L.wheelbase_mm < 2 * L.chain.max_radius_mm || L.wheelbase_mm > kMaxLength_mm)
    throw InputError("--wheelbase: " + io::format_number(L.wheelbase_mm) + " mm is unreachable: the wheels overlap below two maximum radii (" +
                     io::format_number(2 * L.chain.max_radius_mm) + " mm)");
  L.track_mm = sp.leg_to_leg_mm;
  L.modules = sp.drive_motor_count;
  L.module_mass_kg = sp.module_mass_kg;
  L.total_mass_kg = sp.total_mass_kg;
  L.body_mass_kg = sp.total_mass_kg - L.modules * sp.module_mass_kg;
  if (L.body_mass_kg <= 0) throw InputError("--robot: total_mass_kg must exceed the modules' mass");
  L.wheel_torque_limit_nm = wheel_torque_limit_nm(robot.drive);
  L.initial_hub_height_mm = L.chain.lowest_point_mm + kStartClearance_mm;
  if (req.stair) {
    const StairScene& s = *req.stair;
    check_stair(s, "--stair", "--stair", "--stair");
    if (!req.ground) throw InputError("--stair: a stair needs the ground");
    L.stair = s;
  }
  const int axles = L.modules / 2;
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
  x << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  x << "  <option timestep=\"" << num(dyn.timestep_s) << "\" gravity=\"0 0 " << num(-kGravity_m_s2)
    << "\" integrator=\"Euler\" cone=\"pyramidal\"/>\n";
  x << "  <size njmax=\"600\" nconmax=\"150\"/>\n";
  x << "  <default>\n    <geom condim=\"3\" friction=\"" << num(robot.contact.friction_coefficient) << " 0 0\" solref=\""
    << num(dyn.contact_time_constant_s) << ' ' << num(dyn.contact_damping_ratio) << "\" solimp=\""
    << num(dyn.contact_impedance_min) << ' ' << num(dyn.contact_impedance_max) << ' ' << m(dyn.contact_impedance_width_mm)
    << "\"/>\n  </default>\n";
  x << "  <worldbody>\n";
  if (req.ground) {
    // World geoms collide with the robot only (contype 0); robot geoms never with each other (conaffinity 0).
    x << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"3\"/>\n";
    if (L.stair && L.stair->steps > 0) {
      // Each step is a slab (riser high, from (k-1) H to k H; the hollow below is enclosed by
      // the lower slabs) cut along y into strips: one under each wheel plane and one between
      // them under the body, each in its own static body. Same surface as one wide box, but
      // MuJoCo's body-level broadphase then skips the strips far from a wheel (the export
      // runs about three times faster on a stair; notes section 14).
      const StairScene& s = *L.stair;
      const double wheel_half_y = 0.5 * dyn.wheel_width_mm + kStairSideMargin_mm;
      const double inner_half_y = 0.5 * L.track_mm - wheel_half_y;
      // Collision bits: spokes 1, body box 2. A wheel strip meets only spokes, the middle strip
      // only the body box (the wheels run 49 mm outside it), the ground both.
      struct Strip { const char* name; double y_mm, half_y_mm; int conaffinity; };
      std::vector<Strip> strips = {{"left", 0.5 * L.track_mm, wheel_half_y, 1}, {"right", -0.5 * L.track_mm, wheel_half_y, 1}};
      if (inner_half_y > 0) strips.push_back({"middle", 0.0, inner_half_y, 2});
      for (int k = 1; k <= s.steps; ++k) {
        const double x0 = first_riser_x + (k - 1) * s.tread_mm;
        const double len = k < s.steps ? s.tread_mm : dyn.landing_length_mm;
        const double top = k * s.riser_mm;
        L.riser_x_mm.push_back(x0);
        for (const Strip& st : strips) {
          x << "    <body name=\"step_" << k << '_' << st.name << "\" pos=\"" << m(x0 + len / 2) << ' ' << m(st.y_mm) << ' '
            << m(top - s.riser_mm / 2) << "\">\n      <geom name=\"step_" << k << '_' << st.name
            << "\" type=\"box\" contype=\"0\" conaffinity=\"" << st.conaffinity << "\" size=\"" << m(len / 2) << ' ' << m(st.half_y_mm) << ' '
            << m(s.riser_mm / 2) << "\"/>\n    </body>\n";
        }
      }
    }
  }
  const double mb = L.body_mass_kg;
  const double bl = sp.body_length_mm * kMmToM, bw = sp.body_width_mm * kMmToM, bh = sp.body_height_mm * kMmToM;
  const double cog = robot.mass.cog_height_above_hub_line_mm;
  x << "    <body name=\"body\" pos=\"0 0 " << m(L.initial_hub_height_mm) << "\">\n";
  x << "      <freejoint name=\"root\"/>\n";
  x << "      <inertial pos=\"0 0 " << m(cog) << "\" mass=\"" << num(mb) << "\" diaginertia=\"" << num(mb / 12 * (bw * bw + bh * bh))
    << ' ' << num(mb / 12 * (bl * bl + bh * bh)) << ' ' << num(mb / 12 * (bl * bl + bw * bw)) << "\"/>\n";
  x << "      <geom name=\"body_box\" type=\"box\" contype=\"2\" conaffinity=\"0\" pos=\"0 0 " << m(cog) << "\" size=\""
    << m(sp.body_length_mm / 2) << ' ' << m(sp.body_width_mm / 2) << ' ' << m(sp.body_height_mm / 2) << "\"/>\n";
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
    for (const auto& s : L.chain.pieces) {
      x << "        <geom name=\"" << name << "_spoke_" << piece++ << "\" type=\"capsule\" contype=\"1\" conaffinity=\"0\" size=\""
        << m(L.chain.capsule_radius_mm) << "\" fromto=\"" << m(s.a.x) << " 0 " << m(s.a.y) << ' ' << m(s.b.x) << " 0 "
        << m(s.b.y) << "\"/>\n";
    }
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
