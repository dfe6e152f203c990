#include "wheelleg/io/robot_io.hpp"

#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/io/sha256.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::io {

namespace {

constexpr double kMaxMass_kg = 1e4;

double length(const JsonNode& n, const char* key) {
  double v = n.at(key).positive();
  if (v > kMaxLength_mm) n.at(key).fail_expected("a length below 1e5 mm");
  return v;
}

double mass(const JsonNode& n, const char* key) {
  double v = n.at(key).positive();
  if (v > kMaxMass_kg) n.at(key).fail_expected("a mass below 1e4 kg");
  return v;
}

// Robot names end up in file names, C identifiers, CSV cells and JSON strings: a plain
// identifier, and none that a CSV or JSON reader would take for a non-finite number.
bool valid_robot_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  std::string lower;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '-')) return false;
    lower += static_cast<char>(std::tolower(u));
  }
  return lower != "nan" && lower != "inf" && lower != "infinity";
}

double angle_rad(const JsonNode& n, const char* key) {
  return deg_to_rad(n.at(key).number_in(-360.0, 360.0));
}

RobotSpecs parse_specs(const JsonNode& n) {
  n.only_keys({"body_length_mm", "hip_to_hip_mm", "body_width_mm", "leg_to_leg_mm",
               "body_height_mm", "ground_to_hip_legged_mm", "ground_clearance_legged_mm",
               "rim_radius_mm", "max_radius_mm", "total_mass_kg", "body_mass_kg",
               "module_mass_kg", "battery_mass_kg", "drive_motor", "drive_motor_count",
               "push_rod_count", "imu_count", "power_meter_count", "tb48_battery_count",
               "power_bank_count"});
  RobotSpecs s;
  s.body_length_mm = length(n, "body_length_mm");
  s.hip_to_hip_mm = length(n, "hip_to_hip_mm");
  s.body_width_mm = length(n, "body_width_mm");
  s.leg_to_leg_mm = length(n, "leg_to_leg_mm");
  s.body_height_mm = length(n, "body_height_mm");
  s.ground_to_hip_legged_mm = length(n, "ground_to_hip_legged_mm");
  s.ground_clearance_legged_mm = length(n, "ground_clearance_legged_mm");
  s.rim_radius_mm = length(n, "rim_radius_mm");
  s.max_radius_mm = length(n, "max_radius_mm");
  if (s.max_radius_mm < s.rim_radius_mm)
    n.at("max_radius_mm").fail_expected("a value >= rim_radius_mm");
  s.total_mass_kg = mass(n, "total_mass_kg");
  s.body_mass_kg = mass(n, "body_mass_kg");
  s.module_mass_kg = mass(n, "module_mass_kg");
  s.battery_mass_kg = mass(n, "battery_mass_kg");
  s.drive_motor = n.at("drive_motor").string();
  s.drive_motor_count = n.at("drive_motor_count").integer_in(1, 64);
  s.push_rod_count = n.at("push_rod_count").integer_in(0, 256);
  s.imu_count = n.at("imu_count").integer_in(0, 64);
  s.power_meter_count = n.at("power_meter_count").integer_in(0, 64);
  s.tb48_battery_count = n.at("tb48_battery_count").integer_in(0, 64);
  s.power_bank_count = n.at("power_bank_count").integer_in(0, 64);
  return s;
}

DriveTrain parse_drive(const JsonNode& n) {
  n.only_keys({"reduction_ratio", "belt_ratio", "push_rod_force_n", "motor_torque_constant_nm_per_a",
               "motor_current_limit_a", "gearbox_efficiency"});
  DriveTrain d;
  d.reduction_ratio = n.at("reduction_ratio").number_in(1e-3, 1e4);
  d.belt_ratio = n.at("belt_ratio").number_in(1e-3, 1e3);
  d.push_rod_force_n = n.at("push_rod_force_n").number_in(1e-3, 1e6);
  d.motor_torque_constant_nm_per_a = n.at("motor_torque_constant_nm_per_a").number_in(1e-6, 100.0);
  d.motor_current_limit_a = n.at("motor_current_limit_a").number_in(1e-3, 1e4);
  d.gearbox_efficiency = n.at("gearbox_efficiency").number_in(0.01, 1.0);
  return d;
}

ContactParams parse_contact(const JsonNode& n) {
  n.only_keys({"friction_coefficient"});
  ContactParams c;
  c.friction_coefficient = n.at("friction_coefficient").number_in(0.01, 10.0);
  return c;
}

MassDistribution parse_mass(const JsonNode& n) {
  n.only_keys({"cog_height_above_hub_line_mm"});
  MassDistribution m;
  m.cog_height_above_hub_line_mm = n.at("cog_height_above_hub_line_mm").number_in(-kMaxLength_mm, kMaxLength_mm);
  return m;
}

LegClockShape parse_leg_clock(const JsonNode& n, double turn_rad) {
  n.only_keys({"duty_factor", "theta_s_deg", "theta_f_deg"});
  LegClockShape c;
  c.duty_factor = n.at("duty_factor").number_in(0.05, 0.95);
  c.theta_s_rad = deg_to_rad(n.at("theta_s_deg").number_in(-180.0, 180.0));
  c.theta_f_rad = deg_to_rad(n.at("theta_f_deg").number_in(-180.0, 180.0));
  const double sweep = c.theta_f_rad - c.theta_s_rad;
  if (!(sweep > 0 && sweep < turn_rad))
    n.at("theta_f_deg").fail_expected("a lift-off angle above theta_s_deg by less than the turn per period (" +
                                      std::to_string(static_cast<int>(std::lround(rad_to_deg(turn_rad)))) + " deg)");
  return c;
}

RimModuleDynamics parse_rim_modules(const JsonNode& n) {
  n.only_keys({"description", "rim_capsule_radius_mm", "position_gain_nm_per_rad", "position_damping_nm_s_per_rad",
               "default_speed_m_s", "heading_gain_per_s", "settle_time_s", "payload_density_kg_m3", "leg_clock"});
  if (n.has("description")) n.at("description").string();
  RimModuleDynamics r;
  r.rim_capsule_radius_mm = n.at("rim_capsule_radius_mm").number_in(0.1, 100.0);
  r.position_gain_nm_per_rad = n.at("position_gain_nm_per_rad").number_in(1e-3, 1e5);
  r.position_damping_nm_s_per_rad = n.at("position_damping_nm_s_per_rad").number_in(0.0, 1e4);
  r.default_speed_m_s = n.at("default_speed_m_s").number_in(1e-3, 10.0);
  r.heading_gain_per_s = n.at("heading_gain_per_s").number_in(0.0, 100.0);
  r.settle_time_s = n.at("settle_time_s").number_in(0.0, 60.0);
  r.payload_density_kg_m3 = n.at("payload_density_kg_m3").number_in(1.0, 1e5);
  const JsonNode clocks = n.at("leg_clock");
  clocks.only_keys({"rhex", "swheg"});
  r.rhex_clock = parse_leg_clock(clocks.at("rhex"), 2 * kPi);
  r.swheg_clock = parse_leg_clock(clocks.at("swheg"), kPi);
  return r;
}

RoughField parse_rough_field(const JsonNode& n) {
  n.only_keys({"cell_mm", "height_max_mm", "length_mm", "width_mm", "friction_coefficient"});
  RoughField f;
  f.cell_mm = n.at("cell_mm").number_in(5.0, 1000.0);
  f.height_max_mm = n.at("height_max_mm").number_in(0.0, 500.0);
  f.length_mm = n.at("length_mm").number_in(f.cell_mm, 20000.0);
  f.width_mm = n.at("width_mm").number_in(f.cell_mm, 5000.0);
  // Each cell is a box in the scene: bound the count before anything is built.
  if (std::ceil(f.length_mm / f.cell_mm) * std::ceil(f.width_mm / f.cell_mm) > 20000)
    n.at("cell_mm").fail_expected("a cell size leaving at most 20000 cells in length_mm x width_mm");
  f.friction_coefficient = n.at("friction_coefficient").number_in(0.01, 10.0);
  return f;
}

TerrainParams parse_terrains(const JsonNode& n, double timestep_s) {
  n.only_keys({"description", "uneven", "pebbles", "grass"});
  if (n.has("description")) n.at("description").string();
  TerrainParams t;
  t.uneven = parse_rough_field(n.at("uneven"));
  t.pebbles = parse_rough_field(n.at("pebbles"));
  const JsonNode g = n.at("grass");
  g.only_keys({"friction_coefficient", "rolling_resistance_mm", "contact_time_constant_s"});
  t.grass_friction_coefficient = g.at("friction_coefficient").number_in(0.01, 10.0);
  t.grass_rolling_resistance_mm = g.at("rolling_resistance_mm").number_in(0.0, 100.0);
  t.grass_contact_time_constant_s = g.at("contact_time_constant_s").number_in(1e-5, 1.0);
  if (t.grass_contact_time_constant_s < 2 * timestep_s)
    g.at("contact_time_constant_s").fail_expected("a value >= 2 timestep_s (MuJoCo's soft-contact stability limit)");
  return t;
}

DynamicsParams parse_dynamics(const JsonNode& n) {
  n.only_keys({"description", "wheel_module_axial_inertia_kg_m2", "wheel_module_transverse_inertia_kg_m2",
               "wheel_reflected_rotor_inertia_kg_m2", "motor_max_speed_rad_s", "velocity_gain_nm_s_per_rad",
               "spoke_capsule_radius_mm", "outline_max_chord_deviation_mm", "wheel_width_mm",
               "contact_time_constant_s", "contact_damping_ratio", "contact_impedance_min",
               "contact_impedance_max", "contact_impedance_width_mm", "timestep_s",
               "tip_over_pitch_limit_deg", "tip_over_roll_limit_deg", "stall_window_s",
               "stall_min_progress_mm", "default_wheel_speed_rad_s", "approach_gap_mm",
               "landing_length_mm", "rim_modules", "terrains"});
  if (n.has("description")) n.at("description").string();
  DynamicsParams d;
  d.wheel_module_axial_inertia_kg_m2 = n.at("wheel_module_axial_inertia_kg_m2").number_in(1e-6, 100.0);
  d.wheel_module_transverse_inertia_kg_m2 = n.at("wheel_module_transverse_inertia_kg_m2").number_in(1e-6, 100.0);
  d.wheel_reflected_rotor_inertia_kg_m2 = n.at("wheel_reflected_rotor_inertia_kg_m2").number_in(0.0, 100.0);
  d.motor_max_speed_rad_s = n.at("motor_max_speed_rad_s").number_in(1e-3, 1e5);
  d.velocity_gain_nm_s_per_rad = n.at("velocity_gain_nm_s_per_rad").number_in(1e-3, 1e5);
  if (n.has("spoke_capsule_radius_mm")) d.spoke_capsule_radius_mm = n.at("spoke_capsule_radius_mm").number_in(0.1, 100.0);
  d.outline_max_chord_deviation_mm = n.at("outline_max_chord_deviation_mm").number_in(0.01, 50.0);
  d.wheel_width_mm = n.at("wheel_width_mm").number_in(1.0, 1000.0);
  d.timestep_s = n.at("timestep_s").number_in(1e-5, 0.01);
  d.contact_time_constant_s = n.at("contact_time_constant_s").number_in(1e-5, 1.0);
  if (d.contact_time_constant_s < 2 * d.timestep_s)
    n.at("contact_time_constant_s").fail_expected("a value >= 2 timestep_s (MuJoCo's soft-contact stability limit)");
  d.contact_damping_ratio = n.at("contact_damping_ratio").number_in(0.01, 100.0);
  d.contact_impedance_min = n.at("contact_impedance_min").number_in(1e-4, 0.9999);
  d.contact_impedance_max = n.at("contact_impedance_max").number_in(1e-4, 0.9999);
  if (d.contact_impedance_max < d.contact_impedance_min)
    n.at("contact_impedance_max").fail_expected("a value >= contact_impedance_min");
  d.contact_impedance_width_mm = n.at("contact_impedance_width_mm").number_in(1e-3, 1000.0);
  d.tip_over_pitch_limit_deg = n.at("tip_over_pitch_limit_deg").number_in(1.0, 89.0);
  d.tip_over_roll_limit_deg = n.at("tip_over_roll_limit_deg").number_in(1.0, 89.0);
  d.stall_window_s = n.at("stall_window_s").number_in(0.1, 100.0);
  d.stall_min_progress_mm = n.at("stall_min_progress_mm").number_in(0.0, 1e4);
  if (n.has("default_wheel_speed_rad_s")) d.default_wheel_speed_rad_s = n.at("default_wheel_speed_rad_s").number_in(1e-3, 1e3);
  d.approach_gap_mm = n.at("approach_gap_mm").number_in(0.0, 1e4);
  d.landing_length_mm = n.at("landing_length_mm").number_in(1.0, 1e5);
  if (n.has("rim_modules")) d.rim_modules = parse_rim_modules(n.at("rim_modules"));
  if (n.has("terrains")) d.terrains = parse_terrains(n.at("terrains"), d.timestep_s);
  return d;
}

// One entry of wheel_linkage/spoke_readings: its kind decides its keys.
SpokeReading parse_spoke_reading(const JsonNode& r, const std::string& name) {
  SpokeReading out;
  out.name = name;
  if (!valid_robot_name(name))
    r.fail("a reading's name must be 1 to 64 letters, digits, '_' or '-' starting with a letter");
  const std::string kind = r.at("kind").string_of({"pivoted_arc", "chain_triangle"});
  if (kind == "pivoted_arc") {
    r.only_keys({"kind", "arc_root_from_pivot_deg", "description"});
    out.kind = SpokeReadingKind::PivotedArc;
    out.arc_root_from_pivot_rad = deg_to_rad(r.at("arc_root_from_pivot_deg").number_in(0.0, 90.0));
  } else {
    r.only_keys({"kind", "spoke_offset_mm", "description"});
    out.kind = SpokeReadingKind::ChainTriangle;
    out.spoke_offset_mm = r.at("spoke_offset_mm").number_in(0.0, 100.0);
  }
  if (r.has("description")) r.at("description").string();
  return out;
}

// Which "dynamics" keys a robot needs depends on its mechanism: the SWhegPro3 wheel's spokes
// and speed, or the SWhegPro modules and terrains.
void require_dynamics_for_mechanism(const JsonNode& dyn, bool pro3, bool pro) {
  if (pro3) dyn.require_keys({"spoke_capsule_radius_mm", "default_wheel_speed_rad_s"});
  if (pro) dyn.require_keys({"rim_modules", "terrains"});
}

Pro3Linkage parse_pro3(const JsonNode& n) {
  n.only_keys({"theta0_deg", "theta1_deg", "theta2_deg", "theta3_deg", "theta4_deg", "r1_mm",
               "r2_mm", "l_mm", "L1_mm", "L2_mm", "L3_mm", "L_arc_mm", "rod_base_length_mm",
               "stroke_min_mm", "stroke_max_mm", "spoke_count", "spoke_reading", "spoke_readings"});
  Pro3Linkage k;
  k.theta0_rad = angle_rad(n, "theta0_deg");
  k.theta1_rad = angle_rad(n, "theta1_deg");
  k.theta2_rad = angle_rad(n, "theta2_deg");
  k.theta3_rad = angle_rad(n, "theta3_deg");
  k.theta4_rad = angle_rad(n, "theta4_deg");
  k.r1_mm = length(n, "r1_mm");
  k.r2_mm = length(n, "r2_mm");
  k.l_mm = length(n, "l_mm");
  k.L1_mm = length(n, "L1_mm");
  k.L2_mm = length(n, "L2_mm");
  k.L3_mm = length(n, "L3_mm");
  k.L_arc_mm = length(n, "L_arc_mm");
  k.rod_base_length_mm = length(n, "rod_base_length_mm");
  k.stroke_min_mm = n.at("stroke_min_mm").number_in(0.0, kMaxLength_mm);
  k.stroke_max_mm = n.at("stroke_max_mm").number_in(0.0, kMaxLength_mm);
  if (k.stroke_max_mm <= k.stroke_min_mm)
    n.at("stroke_max_mm").fail_expected("a value above stroke_min_mm");
  k.spoke_count = n.at("spoke_count").integer_in(2, 12);
  if (n.has("spoke_readings")) {
    const JsonNode rs = n.at("spoke_readings");
    rs.require_object();
    if (rs.keys().size() > 16) rs.fail_expected("at most 16 spoke readings");
    for (const auto& name : rs.keys()) k.spoke_readings.push_back(parse_spoke_reading(rs.at(name), name));
  }
  if (n.has("spoke_reading")) {
    const std::string name = n.at("spoke_reading").string();
    const SpokeReading* r = k.find_reading(name);
    if (!r) n.at("spoke_reading").fail_expected("a reading named in spoke_readings");
    k.reading = *r;
  } else if (!k.spoke_readings.empty()) {
    n.at("spoke_readings").fail_expected("a spoke_reading key naming which of them is in use");
  } else {
    // No readings in the file: the pivoted spokes with the arc's root at theta3 (§17).
    k.reading.arc_root_from_pivot_rad = k.theta3_rad;
  }
  // Geometry the model cannot assemble is a fault of the file, not of the model: say which
  // section. The stroke must hold an assembled chain, and the fully opened wheel (every
  // command's default) and the closed wheel must build.
  try {
    const Pro3Interval in = pro3_assembled_interval(k);
    (void)make_pro3_wheel(k, in.hi_mm);
    (void)make_pro3_closed_wheel(k);
  } catch (const std::exception& e) {
    n.fail(std::string("geometry the wheel model cannot assemble (") + e.what() +
           "); check theta*_deg, r1_mm, r2_mm, l_mm, L*_mm, rod_base_length_mm and the stroke");
  }
  return k;
}

ProTransform parse_pro(const JsonNode& n) {
  n.only_keys({"centre_rod_mm", "rod_base_x_mm", "rod_base_y_mm", "closed_rod_mm", "open_rod_mm",
               "hub_centre_x_mm", "hub_centre_y_mm", "rim_gap_mm", "hub_radius_mm"});
  ProTransform p;
  p.centre_rod_mm = length(n, "centre_rod_mm");
  p.rod_base_x_mm = n.at("rod_base_x_mm").number_in(-kMaxLength_mm, kMaxLength_mm);
  p.rod_base_y_mm = n.at("rod_base_y_mm").number_in(-kMaxLength_mm, kMaxLength_mm);
  const double base = std::hypot(p.rod_base_x_mm, p.rod_base_y_mm);
  if (base <= 0) n.at("rod_base_x_mm").fail_expected("a base point B away from the hinge O");
  // The stroke must lie inside the rod lengths the triangle can assemble, |OB| -+ |OA|.
  const double lo = std::abs(base - p.centre_rod_mm), hi = base + p.centre_rod_mm;
  p.closed_rod_mm = n.at("closed_rod_mm").number_in(lo, hi);
  p.open_rod_mm = n.at("open_rod_mm").number_in(lo, hi);
  if (p.open_rod_mm <= p.closed_rod_mm)
    n.at("open_rod_mm").fail_expected("a value above closed_rod_mm (the rod extends to open)");
  p.hub_centre_x_mm = n.at("hub_centre_x_mm").number_in(-kMaxLength_mm, kMaxLength_mm);
  p.hub_centre_y_mm = n.at("hub_centre_y_mm").number_in(-kMaxLength_mm, kMaxLength_mm);
  p.rim_gap_mm = n.at("rim_gap_mm").number_in(0.0, 50.0);
  p.hub_radius_mm = n.at("hub_radius_mm").number_in(0.0, 1000.0);
  return p;
}

}  // namespace

std::vector<std::string> builtin_robot_names() { return {"swhegpro", "swhegpro3"}; }

Robot parse_robot(const nlohmann::json& doc, const std::string& file) {
  JsonNode root(doc, file);
  root.only_keys({"schema", "name", "description", "specifications", "drive_train", "contact",
                  "mass_distribution", "dynamics", "wheel_linkage", "rim_transform"});
  root.at("schema").string_of({"wheelleg.robot/1"});
  Robot r;
  r.name = root.at("name").string();
  if (!valid_robot_name(r.name))
    root.at("name").fail_expected("a name of 1 to 64 letters, digits, '_' or '-' starting with a letter, "
                                  "not a spelling of NaN or Infinity");
  if (root.has("description")) root.at("description").string();
  r.specs = parse_specs(root.at("specifications"));
  r.drive = parse_drive(root.at("drive_train"));
  r.contact = parse_contact(root.at("contact"));
  r.mass = parse_mass(root.at("mass_distribution"));
  if (root.has("dynamics")) r.dynamics = parse_dynamics(root.at("dynamics"));
  if (root.has("wheel_linkage")) r.pro3 = parse_pro3(root.at("wheel_linkage"));
  if (root.has("rim_transform")) r.pro = parse_pro(root.at("rim_transform"));
  if (root.has("dynamics")) require_dynamics_for_mechanism(root.at("dynamics"), r.pro3.has_value(), r.pro.has_value());
  return r;
}

Robot parse_robot_text(std::string_view text, const std::string& file, const std::string& source) {
  Robot r = parse_robot(parse_json_text(text, file), file);
  r.source = source;
  r.sha256 = sha256_hex(text);
  return r;
}

Robot load_robot(const std::string& name_or_path) {
  for (const auto& name : builtin_robot_names()) {
    if (name == name_or_path) {
      std::string path = "data/robots/" + name + ".json";
      return parse_robot_text(builtin_file_or_throw(path), name + ".json", "builtin:" + name);
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name_or_path, ec)) {
    std::string known;
    for (const auto& n : builtin_robot_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--robot: \"" + name_or_path +
                     "\" is neither a built-in robot (" + known + ") nor a readable file");
  }
  return parse_robot_text(read_text_file(name_or_path), name_or_path, name_or_path);
}

nlohmann::json robot_to_json(const Robot& r) {
  nlohmann::json j;
  j["schema"] = "wheelleg.robot/1";
  j["name"] = r.name;
  const auto& s = r.specs;
  j["specifications"] = {
      {"body_length_mm", s.body_length_mm},
      {"hip_to_hip_mm", s.hip_to_hip_mm},
      {"body_width_mm", s.body_width_mm},
      {"leg_to_leg_mm", s.leg_to_leg_mm},
      {"body_height_mm", s.body_height_mm},
      {"ground_to_hip_legged_mm", s.ground_to_hip_legged_mm},
      {"ground_clearance_legged_mm", s.ground_clearance_legged_mm},
      {"rim_radius_mm", s.rim_radius_mm},
      {"max_radius_mm", s.max_radius_mm},
      {"total_mass_kg", s.total_mass_kg},
      {"body_mass_kg", s.body_mass_kg},
      {"module_mass_kg", s.module_mass_kg},
      {"battery_mass_kg", s.battery_mass_kg},
      {"drive_motor", s.drive_motor},
      {"drive_motor_count", s.drive_motor_count},
      {"push_rod_count", s.push_rod_count},
      {"imu_count", s.imu_count},
      {"power_meter_count", s.power_meter_count},
      {"tb48_battery_count", s.tb48_battery_count},
      {"power_bank_count", s.power_bank_count}};
  j["drive_train"] = {{"reduction_ratio", r.drive.reduction_ratio},
                      {"belt_ratio", r.drive.belt_ratio},
                      {"push_rod_force_n", r.drive.push_rod_force_n},
                      {"motor_torque_constant_nm_per_a", r.drive.motor_torque_constant_nm_per_a},
                      {"motor_current_limit_a", r.drive.motor_current_limit_a},
                      {"gearbox_efficiency", r.drive.gearbox_efficiency}};
  j["contact"] = {{"friction_coefficient", r.contact.friction_coefficient}};
  j["mass_distribution"] = {{"cog_height_above_hub_line_mm", r.mass.cog_height_above_hub_line_mm}};
  if (r.dynamics) {
    const DynamicsParams& d = *r.dynamics;
    j["dynamics"] = {{"wheel_module_axial_inertia_kg_m2", d.wheel_module_axial_inertia_kg_m2},
                     {"wheel_module_transverse_inertia_kg_m2", d.wheel_module_transverse_inertia_kg_m2},
                     {"wheel_reflected_rotor_inertia_kg_m2", d.wheel_reflected_rotor_inertia_kg_m2},
                     {"motor_max_speed_rad_s", d.motor_max_speed_rad_s},
                     {"velocity_gain_nm_s_per_rad", d.velocity_gain_nm_s_per_rad},
                     {"outline_max_chord_deviation_mm", d.outline_max_chord_deviation_mm},
                     {"wheel_width_mm", d.wheel_width_mm},
                     {"contact_time_constant_s", d.contact_time_constant_s},
                     {"contact_damping_ratio", d.contact_damping_ratio},
                     {"contact_impedance_min", d.contact_impedance_min},
                     {"contact_impedance_max", d.contact_impedance_max},
                     {"contact_impedance_width_mm", d.contact_impedance_width_mm},
                     {"timestep_s", d.timestep_s},
                     {"tip_over_pitch_limit_deg", d.tip_over_pitch_limit_deg},
                     {"tip_over_roll_limit_deg", d.tip_over_roll_limit_deg},
                     {"stall_window_s", d.stall_window_s},
                     {"stall_min_progress_mm", d.stall_min_progress_mm},
                     {"approach_gap_mm", d.approach_gap_mm},
                     {"landing_length_mm", d.landing_length_mm}};
    if (r.pro3 || d.spoke_capsule_radius_mm > 0) {
      j["dynamics"]["spoke_capsule_radius_mm"] = d.spoke_capsule_radius_mm;
      j["dynamics"]["default_wheel_speed_rad_s"] = d.default_wheel_speed_rad_s;
    }
    if (d.rim_modules) {
      const RimModuleDynamics& m = *d.rim_modules;
      auto clock = [](const LegClockShape& c) {
        return nlohmann::json{{"duty_factor", c.duty_factor}, {"theta_s_deg", rad_to_deg(c.theta_s_rad)},
                              {"theta_f_deg", rad_to_deg(c.theta_f_rad)}};
      };
      j["dynamics"]["rim_modules"] = {{"rim_capsule_radius_mm", m.rim_capsule_radius_mm},
                                      {"position_gain_nm_per_rad", m.position_gain_nm_per_rad},
                                      {"position_damping_nm_s_per_rad", m.position_damping_nm_s_per_rad},
                                      {"default_speed_m_s", m.default_speed_m_s},
                                      {"heading_gain_per_s", m.heading_gain_per_s},
                                      {"settle_time_s", m.settle_time_s},
                                      {"payload_density_kg_m3", m.payload_density_kg_m3},
                                      {"leg_clock", {{"rhex", clock(m.rhex_clock)}, {"swheg", clock(m.swheg_clock)}}}};
    }
    if (d.terrains) {
      const TerrainParams& t = *d.terrains;
      auto field = [](const RoughField& f) {
        return nlohmann::json{{"cell_mm", f.cell_mm}, {"height_max_mm", f.height_max_mm}, {"length_mm", f.length_mm},
                              {"width_mm", f.width_mm}, {"friction_coefficient", f.friction_coefficient}};
      };
      j["dynamics"]["terrains"] = {{"uneven", field(t.uneven)},
                                   {"pebbles", field(t.pebbles)},
                                   {"grass", {{"friction_coefficient", t.grass_friction_coefficient},
                                              {"rolling_resistance_mm", t.grass_rolling_resistance_mm},
                                              {"contact_time_constant_s", t.grass_contact_time_constant_s}}}};
    }
  }
  if (r.pro3) {
    const auto& k = *r.pro3;
    j["wheel_linkage"] = {{"theta0_deg", rad_to_deg(k.theta0_rad)},
                          {"theta1_deg", rad_to_deg(k.theta1_rad)},
                          {"theta2_deg", rad_to_deg(k.theta2_rad)},
                          {"theta3_deg", rad_to_deg(k.theta3_rad)},
                          {"theta4_deg", rad_to_deg(k.theta4_rad)},
                          {"r1_mm", k.r1_mm},
                          {"r2_mm", k.r2_mm},
                          {"l_mm", k.l_mm},
                          {"L1_mm", k.L1_mm},
                          {"L2_mm", k.L2_mm},
                          {"L3_mm", k.L3_mm},
                          {"L_arc_mm", k.L_arc_mm},
                          {"rod_base_length_mm", k.rod_base_length_mm},
                          {"stroke_min_mm", k.stroke_min_mm},
                          {"stroke_max_mm", k.stroke_max_mm},
                          {"spoke_count", k.spoke_count},
                          {"spoke_reading", k.reading.name}};
    nlohmann::json rs = nlohmann::json::object();
    // The reading in use first among the others, each as in the file (so the output loads back).
    std::vector<SpokeReading> all = k.spoke_readings;
    if (!k.find_reading(k.reading.name)) all.insert(all.begin(), k.reading);
    for (const auto& sr : all) {
      if (sr.kind == SpokeReadingKind::PivotedArc)
        rs[sr.name] = {{"kind", to_string(sr.kind)}, {"arc_root_from_pivot_deg", rad_to_deg(sr.arc_root_from_pivot_rad)}};
      else
        rs[sr.name] = {{"kind", to_string(sr.kind)}, {"spoke_offset_mm", sr.spoke_offset_mm}};
    }
    j["wheel_linkage"]["spoke_readings"] = rs;
  }
  if (r.pro) {
    j["rim_transform"] = {{"centre_rod_mm", r.pro->centre_rod_mm},
                          {"rod_base_x_mm", r.pro->rod_base_x_mm},
                          {"rod_base_y_mm", r.pro->rod_base_y_mm},
                          {"closed_rod_mm", r.pro->closed_rod_mm},
                          {"open_rod_mm", r.pro->open_rod_mm},
                          {"hub_centre_x_mm", r.pro->hub_centre_x_mm},
                          {"hub_centre_y_mm", r.pro->hub_centre_y_mm},
                          {"rim_gap_mm", r.pro->rim_gap_mm},
                          {"hub_radius_mm", r.pro->hub_radius_mm}};
  }
  return j;
}

bool is_builtin_robot(const std::string& name) {
  for (const auto& n : builtin_robot_names())
    if (n == name) return true;
  return false;
}

Robot load_robot_named_at(const JsonNode& node, const std::string& base_dir, std::string* resolved) {
  std::string r = node.string();
  if (!is_builtin_robot(r) && !base_dir.empty() && std::filesystem::path(r).is_relative())
    r = (std::filesystem::path(base_dir) / r).string();
  if (resolved) *resolved = r;
  try {
    return load_robot(r);
  } catch (const InputError& e) {
    node.fail(e.what());
  }
}

}  // namespace wheelleg::io
