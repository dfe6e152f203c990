#include "wheelleg/sim/swhegpro_mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/gait.hpp"
#include "wheelleg/models/outline.hpp"
#include "wheelleg/sim/mjcf_export.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::sim {

namespace {

/// Start clearance between the lowest capsule point and the ground (or a field's highest box), mm.
constexpr double kProStartClearance_mm = 1.0;
/// Strip width beyond a module's side for stairs and pebbles, mm (scene only).
constexpr double kProLaneMargin_mm = 40.0;
/// Capsules per welded child body of a half-rim (broadphase granularity; no physical meaning).
constexpr std::size_t kRimCapsulesPerBody = 8;

const RimModuleDynamics& require_rim_modules(const Robot& robot) {
  const DynamicsParams& dyn = require_dynamics(robot);
  if (!robot.pro || !dyn.rim_modules)
    throw InputError("--robot: robot \"" + robot.name + "\" has no rim_transform and dynamics/rim_modules sections, which the "
                     "SWhegPro model needs");
  return *dyn.rim_modules;
}

/// The point of `a` farthest from the hub (the origin).
planar::Vec2 farthest_point(const planar::Arc& a) {
  const double dir = std::atan2(a.centre.y, a.centre.x);
  if (planar::norm(a.centre) > 0 && a.contains_angle(dir)) return a.point_at(dir);
  const planar::Vec2 s = a.start_point(), e = a.end_point();
  return planar::norm(s) >= planar::norm(e) ? s : e;
}

}  // namespace

std::string pro_mode_name(ProMode m) {
  switch (m) {
    case ProMode::Wheel: return "wheel";
    case ProMode::RHex: return "rhex";
    case ProMode::SWheg: return "swheg";
  }
  return "swheg";
}

ProMode parse_pro_mode(const std::string& name, const std::string& flag) {
  for (ProMode m : {ProMode::Wheel, ProMode::RHex, ProMode::SWheg})
    if (pro_mode_name(m) == name) return m;
  throw InputError(flag + ": expected wheel, rhex or swheg, got \"" + name + "\"");
}

// Paper, "Parameters of the Wheels" and "Transformation Control": the module outline at the
// mode's rod lengths (models/pro_sleg.hpp, notes section 13) as capsules (notes section 18).
SwhegproLayout swhegpro_modules(const Robot& robot, ProMode mode, std::optional<double> rod_mm, int modules) {
  const RimModuleDynamics& rm = require_rim_modules(robot);
  const DynamicsParams& dyn = *robot.dynamics;
  if (modules != 4 && modules != 6) throw InputError("--modules: expected 4 or 6, got " + std::to_string(modules));
  const RimTriangle t = rim_triangle(robot);
  const SLegDesign d = robot_sleg(robot);
  SwhegproLayout L;
  L.mode = mode;
  L.modules = modules;
  if (mode == ProMode::Wheel && rod_mm)
    throw InputError("--rod: wheel mode keeps both half-rims closed (" + io::format_number(t.closed_rod_mm) + " mm)");
  double open = t.closed_rod_mm;
  if (mode != ProMode::Wheel) {
    if (rod_mm) {
      open = *rod_mm;
      if (!std::isfinite(open) || open < t.closed_rod_mm || open > t.open_rod_mm)
        throw InputError("--rod: " + io::format_number(open) + " mm is outside the push rod's stroke [" +
                         io::format_number(t.closed_rod_mm) + ", " + io::format_number(t.open_rod_mm) + "] mm");
    } else {
      // The opening at which the S-leg reaches the specification's maximum radius.
      const auto theta = opening_for_radius_rad(d, robot.specs.max_radius_mm);
      const auto rod = theta ? rod_for_theta_mm(t, *theta) : std::nullopt;
      if (!rod || *rod > t.open_rod_mm)
        throw InputError("--robot: the S-leg cannot reach specifications/max_radius_mm within the stroke; give --rod");
      open = *rod;
    }
  }
  L.rod_mm[0] = open;
  L.rod_mm[1] = mode == ProMode::SWheg ? open : t.closed_rod_mm;
  const auto pose = module_pose_for_rods(d, t, L.rod_mm[0], L.rod_mm[1]);
  if (!pose) throw InputError("--rod: a push rod of " + io::format_number(open) + " mm cannot be assembled");
  L.opening_rad[0] = pose->theta_rad[0];
  L.opening_rad[1] = pose->theta_rad[1];
  const Outline o = sleg_outline(*pose, robot.name, "");
  L.outline_max_radius_mm = o.max_radius_mm();
  std::vector<ChainPart> parts;
  for (const auto& a : o.arcs) parts.push_back({std::nullopt, a.arc});
  L.chain = capsule_chain(parts, rm.rim_capsule_radius_mm, dyn.outline_max_chord_deviation_mm);
  L.rim0_pieces = L.chain.pieces.size() / 2;
  const planar::Vec2 far = farthest_point(o.arcs.front().arc);
  L.leg_down_angle_rad = std::atan2(far.y, far.x) + 0.5 * kPi;
  L.rolling_radius_mm = L.outline_max_radius_mm + rm.rim_capsule_radius_mm;
  L.module_names = leg_names(modules);
  L.module_pitch_mm = robot.specs.hip_to_hip_mm;
  L.track_mm = robot.specs.leg_to_leg_mm;
  const std::size_t per_side = L.module_names.size() / 2;
  for (std::size_t i = 0; i < L.module_names.size(); ++i) {
    const double x = L.module_pitch_mm * (0.5 * static_cast<double>(per_side - 1) - static_cast<double>(i % per_side));
    const bool right = L.module_names[i][0] == 'R';
    L.hub_xy_mm.push_back({x, (right ? -0.5 : 0.5) * L.track_mm});
  }
  L.wheel_torque_limit_nm = wheel_torque_limit_nm(robot.drive);
  L.servo = mode == ProMode::Wheel ? "velocity" : "position";
  L.kp_nm_per_rad = mode == ProMode::Wheel ? 0.0 : rm.position_gain_nm_per_rad;
  L.kv_nm_s_per_rad = mode == ProMode::Wheel ? dyn.velocity_gain_nm_s_per_rad : rm.position_damping_nm_s_per_rad;
  return L;
}

SwhegproModel export_swhegpro_mjcf(const Robot& robot, const SwhegproMjcfRequest& req) {
  SwhegproModel out;
  SwhegproLayout& L = out.layout;
  L = swhegpro_modules(robot, req.mode, req.rod_mm, req.modules);
  const DynamicsParams& dyn = *robot.dynamics;
  const RimModuleDynamics& rm = *dyn.rim_modules;
  const RobotSpecs& sp = robot.specs;
  if (!std::isfinite(req.load_kg) || req.load_kg < 0 || req.load_kg > kMaxLoad_kg)
    throw InputError("--load-kg: expected [0, " + io::format_number(kMaxLoad_kg) + "] kg, got " + io::format_number(req.load_kg));
  const std::size_t n = L.module_names.size();
  if (!req.initial_angle_rad.empty() && req.initial_angle_rad.size() != n)
    throw std::invalid_argument("export_swhegpro_mjcf: one initial angle per module");
  L.initial_angle_rad = req.initial_angle_rad.empty() ? std::vector<double>(n, 0.0) : req.initial_angle_rad;
  L.module_mass_kg = sp.module_mass_kg;
  L.body_mass_kg = sp.total_mass_kg - sp.drive_motor_count * sp.module_mass_kg;
  if (L.body_mass_kg <= 0) throw InputError("--robot: total_mass_kg must exceed the modules' mass");
  L.payload_kg = req.load_kg;
  L.payload_height_mm = req.load_kg / (rm.payload_density_kg_m3 * sp.body_length_mm * sp.body_width_mm * 1e-9);
  L.total_mass_kg = (static_cast<int>(n) == sp.drive_motor_count ? sp.total_mass_kg : L.body_mass_kg + static_cast<double>(n) * sp.module_mass_kg) +
                    L.payload_kg;

  // Extent along x and the scene.
  const double half_span = 0.5 * L.module_pitch_mm * static_cast<double>(n / 2 - 1);
  L.front_x_mm = std::max(half_span + L.chain.max_radius_mm, 0.5 * sp.body_length_mm);
  L.rear_x_mm = -L.front_x_mm;
  SceneFrame frame{L.rear_x_mm, L.front_x_mm, L.track_mm, 0.5 * dyn.wheel_width_mm + kProLaneMargin_mm, req.field_file};
  const std::string scene = terrain_xml(req.terrain, dyn, robot.contact.friction_coefficient, frame, L.terrain);
  double low = 0;
  for (std::size_t i = 0; i < n; ++i) low = std::min(low, chain_lowest_z_mm(L.chain, L.initial_angle_rad[i]));
  L.initial_body_z_mm = -low + kProStartClearance_mm + L.terrain.highest_mm;

  std::ostringstream x;
  x << "<mujoco model=\"" << robot.name << "\">\n";
  x << "  <!-- Generated by wheelleg (issue 20) from robot file " << robot.source << " (sha256 " << robot.sha256 << ").\n"
    << "       SI units (m, kg, s, rad, N m). Frame: x forward, y left, z up.\n"
    << "       " << pro_mode_name(L.mode) << " mode, " << n << " modules, terrain " << terrain_text(req.terrain) << ".\n"
    << "       Half-rims: exact SWhegPro S-leg outline at push rods " << mjcf_num(L.rod_mm[0]) << " / " << mjcf_num(L.rod_mm[1])
    << " mm (openings " << mjcf_num(rad_to_deg(L.opening_rad[0])) << " / " << mjcf_num(rad_to_deg(L.opening_rad[1]))
    << " deg), each arc as at most " << L.chain.arc_chords << " chords, capsules of radius " << mjcf_num(L.chain.capsule_radius_mm)
    << " mm.\n"
    << "       Largest deviation of the capsule centrelines from the exact outline: " << mjcf_num(L.chain.max_deviation_mm) << " mm.\n"
    << "       Torque limit " << mjcf_num(L.wheel_torque_limit_nm) << " N m = Kt * I_max * reduction * belt * efficiency; "
    << L.servo << " servo (force = ctrl - kp q - kv qdot, kp " << mjcf_num(L.kp_nm_per_rad) << ", kv " << mjcf_num(L.kv_nm_s_per_rad)
    << ").\n"
    << "       Values the paper does not give come from the robot file's \"dynamics\" section (labelled assumptions). -->\n";
  x << mjcf_head(dyn, robot.contact.friction_coefficient);
  if (!L.terrain.asset_xml.empty()) x << "  <asset>\n" << L.terrain.asset_xml << "  </asset>\n";
  x << "  <worldbody>\n" << scene;
  const double cog = robot.mass.cog_height_above_hub_line_mm;
  x << "    <body name=\"body\" pos=\"0 0 " << mjcf_m(L.initial_body_z_mm) << "\">\n";
  x << "      <freejoint name=\"root\"/>\n";
  x << "      <inertial pos=\"0 0 " << mjcf_m(cog) << "\" mass=\"" << mjcf_num(L.body_mass_kg) << "\" diaginertia=\""
    << box_diaginertia(L.body_mass_kg, sp.body_length_mm, sp.body_width_mm, sp.body_height_mm) << "\"/>\n";
  x << "      <geom name=\"body_box\" type=\"box\" contype=\"2\" conaffinity=\"0\" pos=\"0 0 " << mjcf_m(cog) << "\" size=\""
    << mjcf_m(sp.body_length_mm / 2) << ' ' << mjcf_m(sp.body_width_mm / 2) << ' ' << mjcf_m(sp.body_height_mm / 2) << "\"/>\n";
  if (L.payload_kg > 0) {
    // Paper, "Comprehensive Experiment": sand as the payload, here a uniform box on the body's top face.
    const double z = cog + 0.5 * sp.body_height_mm + 0.5 * L.payload_height_mm;
    x << "      <body name=\"payload\" pos=\"0 0 " << mjcf_m(z) << "\">\n        <inertial pos=\"0 0 0\" mass=\""
      << mjcf_num(L.payload_kg) << "\" diaginertia=\"" << box_diaginertia(L.payload_kg, sp.body_length_mm, sp.body_width_mm, L.payload_height_mm)
      << "\"/>\n        <geom name=\"payload_box\" type=\"box\" contype=\"2\" conaffinity=\"0\" size=\"" << mjcf_m(sp.body_length_mm / 2)
      << ' ' << mjcf_m(sp.body_width_mm / 2) << ' ' << mjcf_m(L.payload_height_mm / 2) << "\"/>\n      </body>\n";
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = L.module_names[i];
    x << "      <body name=\"" << name << "\" pos=\"" << mjcf_m(L.hub_xy_mm[i].x) << ' ' << mjcf_m(L.hub_xy_mm[i].y) << " 0\">\n";
    x << "        <inertial pos=\"0 0 0\" mass=\"" << mjcf_num(L.module_mass_kg) << "\" diaginertia=\""
      << mjcf_num(dyn.wheel_module_transverse_inertia_kg_m2) << ' ' << mjcf_num(dyn.wheel_module_axial_inertia_kg_m2) << ' '
      << mjcf_num(dyn.wheel_module_transverse_inertia_kg_m2) << "\"/>\n";
    x << "        <joint name=\"hinge_" << name << "\" type=\"hinge\" axis=\"0 1 0\" armature=\""
      << mjcf_num(dyn.wheel_reflected_rotor_inertia_kg_m2) << "\"/>\n";
    // Each half-rim's capsules in welded child bodies of kRimCapsulesPerBody: MuJoCo's
    // body-level broadphase then tests only the groups near the ground against the terrain.
    for (std::size_t k = 0; k < L.chain.pieces.size(); ++k) {
      const bool rim0 = k < L.rim0_pieces;
      const std::size_t local = rim0 ? k : k - L.rim0_pieces, count = rim0 ? L.rim0_pieces : L.chain.pieces.size() - L.rim0_pieces;
      const std::string rim = rim0 ? "_rim0" : "_rim1";
      if (local % kRimCapsulesPerBody == 0)
        x << "        <body name=\"" << name << rim << "_part" << local / kRimCapsulesPerBody << "\">\n";
      x << mjcf_capsule(name + rim + "_" + std::to_string(local), L.chain.pieces[k], L.chain.capsule_radius_mm, "          ");
      if ((local + 1) % kRimCapsulesPerBody == 0 || local + 1 == count) x << "        </body>\n";
    }
    x << "      </body>\n";
  }
  x << "    </body>\n  </worldbody>\n  <actuator>\n";
  for (const auto& name : L.module_names) {
    x << "    <general name=\"drive_" << name << "\" joint=\"hinge_" << name << "\" gaintype=\"fixed\" gainprm=\"1\" biastype=\"affine\" biasprm=\"0 "
      << mjcf_num(-L.kp_nm_per_rad) << ' ' << mjcf_num(-L.kv_nm_s_per_rad) << "\" forcelimited=\"true\" forcerange=\""
      << mjcf_num(-L.wheel_torque_limit_nm) << ' ' << mjcf_num(L.wheel_torque_limit_nm) << "\"/>\n";
  }
  x << "  </actuator>\n</mujoco>\n";
  out.xml = x.str();
  out.files = L.terrain.files;
  L.terrain.files.clear();  // the bytes travel once, in out.files
  return out;
}

nlohmann::json terrain_summary_json(const TerrainLayout& t) {
  nlohmann::json j = {{"kind", terrain_kind_name(t.spec.kind)},
                      {"text", terrain_text(t.spec)},
                      {"friction_coefficient", t.friction_coefficient},
                      {"rolling_resistance_mm", t.rolling_resistance_mm},
                      {"contact_time_constant_s", t.contact_time_constant_s}};
  if (t.cells > 0)
    j["field"] = {{"seed", t.spec.seed},        {"cell_mm", t.cell_mm},           {"height_max_mm", t.height_max_mm},
                  {"points", t.cells},          {"x0_mm", t.field_x0_mm},         {"x1_mm", t.field_x1_mm},
                  {"half_width_mm", t.field_half_width_mm}, {"height_mean_mm", t.height_mean_mm},
                  {"height_rms_mm", t.height_rms_mm}, {"highest_mm", t.highest_mm}, {"lowest_mm", t.lowest_mm}};
  else
    j["field"] = nullptr;
  if (has_risers(t.spec))
    j["risers"] = {{"tread_mm", t.spec.kind == TerrainKind::Stair ? nlohmann::json(t.spec.stair.tread_mm) : nlohmann::json(nullptr)},
                   {"riser_mm", t.spec.stair.riser_mm}, {"steps", t.spec.stair.steps}, {"riser_x_mm", t.riser_x_mm},
                   {"slope_deg", rad_to_deg(t.slope_rad)}};
  else
    j["risers"] = nullptr;
  return j;
}

nlohmann::json swhegpro_mjcf_summary_json(const Robot& robot, const SwhegproLayout& L) {
  nlohmann::json hubs = nlohmann::json::array();
  for (std::size_t i = 0; i < L.module_names.size(); ++i)
    hubs.push_back({{"name", L.module_names[i]}, {"x_mm", L.hub_xy_mm[i].x}, {"y_mm", L.hub_xy_mm[i].y}});
  return {{"robot", robot.name},
          {"mode", pro_mode_name(L.mode)},
          {"modules", L.modules},
          {"module_pitch_mm", L.module_pitch_mm},
          {"track_mm", L.track_mm},
          {"hubs", hubs},
          {"rod_mm", {L.rod_mm[0], L.rod_mm[1]}},
          {"opening_deg", {rad_to_deg(L.opening_rad[0]), rad_to_deg(L.opening_rad[1])}},
          {"mass_kg", {{"total", L.total_mass_kg}, {"body", L.body_mass_kg}, {"module", L.module_mass_kg}, {"modules", L.modules},
                       {"payload", L.payload_kg}}},
          {"payload_height_mm", L.payload_height_mm},
          {"wheel_torque_limit_nm", L.wheel_torque_limit_nm},
          {"servo", {{"kind", L.servo}, {"kp_nm_per_rad", L.kp_nm_per_rad}, {"kv_nm_s_per_rad", L.kv_nm_s_per_rad}}},
          {"rims", {{"arc_chords", L.chain.arc_chords},
                    {"capsules_per_module", L.chain.pieces.size()},
                    {"capsule_radius_mm", L.chain.capsule_radius_mm},
                    {"max_outline_deviation_mm", L.chain.max_deviation_mm},
                    {"outline_max_radius_mm", L.outline_max_radius_mm},
                    {"max_radius_mm", L.chain.max_radius_mm},
                    {"leg_down_angle_deg", rad_to_deg(L.leg_down_angle_rad)}}},
          {"friction_coefficient", robot.contact.friction_coefficient},
          {"timestep_s", robot.dynamics->timestep_s},
          {"initial_body_z_mm", L.initial_body_z_mm},
          {"terrain", terrain_summary_json(L.terrain)}};
}

}  // namespace wheelleg::sim
