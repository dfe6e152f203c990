#include "wheelleg/sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/smoothness_report.hpp"
#include "wheelleg/sim/mujoco_load.hpp"
#include "wheelleg/sim/sim_run.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::sim {

std::string mujoco_version_string() { return mj_versionString(); }
int mujoco_version_number() { return mj_version(); }

// ------------------------------------------------------------------ simulation

namespace {

constexpr double kMToMm = 1e3;

}  // namespace

double min_wheel_speed_rad_s(const Robot& robot) {
  const DynamicsParams& dyn = require_dynamics(robot);
  return dyn.stall_min_progress_mm / (dyn.stall_window_s * robot.specs.max_radius_mm);
}

namespace {

void validate(const Robot& robot, const SimRequest& req, double speed, double duration) {
  check_stair(req.stair, "--tread", "--riser", "--steps");
  const double max_speed = robot.dynamics->motor_max_speed_rad_s / (robot.drive.reduction_ratio * robot.drive.belt_ratio);
  if (!std::isfinite(speed) || speed <= 0 || speed > max_speed)
    throw InputError("--speed: " + io::format_number(speed) + " rad/s is unreachable: the motors reach at most " +
                     io::format_number(max_speed) + " rad/s at the wheel (motor_max_speed_rad_s / reduction / belt)");
  const double slowest = min_wheel_speed_rad_s(robot);
  if (speed < slowest)
    throw InputError("--speed: " + io::format_number(speed) + " rad/s cannot be told from a stall: below " +
                     io::format_number(slowest, 4) + " rad/s a hub on the robot's max_radius_mm advances less than "
                     "stall_min_progress_mm per stall_window_s (robot file), so every run would end \"stalled\"");
  check_duration(duration, kMaxDuration_s);
  (void)attitude_stride(robot.dynamics->timestep_s);
}

}  // namespace

namespace {

/// The compiled model of one run and the ids the loop reads.
struct SimModel {
  MjModelPtr mp;
  MjDataPtr dp;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int body = -1, qadr_body = -1;
  std::vector<int> wheel_body, wheel_qadr, actuator;  ///< per wheel
  std::vector<int> geom_wheel;                        ///< per geom: its wheel, -1 for none
};

/// The request's MJCF (sim/mjcf_export.hpp), compiled; its layout stored in `r.layout`.
SimModel build_sim_model(const Robot& robot, const SimRequest& req, SimResult& r) {
  MjcfRequest mreq;
  mreq.extension_mm = req.extension_mm;
  mreq.wheelbase_mm = req.wheelbase_mm;
  mreq.modules = req.modules;
  mreq.stair = req.stair;
  const MjcfModel model = export_mjcf(robot, mreq);
  r.layout = model.layout;
  const MjcfLayout& L = r.layout;

  SimModel s;
  s.mp = load_mjcf_string(model.xml);
  s.m = s.mp.get();
  s.dp = make_data(s.m);
  s.d = s.dp.get();
  mjModel* m = s.m;
  s.body = named_id(m, mjOBJ_BODY, "body");
  s.qadr_body = m->jnt_qposadr[named_id(m, mjOBJ_JOINT, "root")];
  const std::size_t nw = L.wheel_names.size();
  s.wheel_body.resize(nw), s.wheel_qadr.resize(nw), s.actuator.resize(nw);
  for (std::size_t i = 0; i < nw; ++i) {
    const std::string suffix = L.wheel_names[i].substr(6);
    s.wheel_body[i] = named_id(m, mjOBJ_BODY, L.wheel_names[i]);
    s.wheel_qadr[i] = m->jnt_qposadr[named_id(m, mjOBJ_JOINT, "hinge_" + suffix)];
    s.actuator[i] = named_id(m, mjOBJ_ACTUATOR, "drive_" + suffix);
  }
  s.geom_wheel.assign(static_cast<std::size_t>(m->ngeom), -1);
  for (int g = 0; g < m->ngeom; ++g)
    for (std::size_t i = 0; i < nw; ++i)
      if (m->geom_bodyid[g] == s.wheel_body[i]) s.geom_wheel[static_cast<std::size_t>(g)] = static_cast<int>(i);
  return s;
}

/// Per-wheel sums over the run's steps.
struct WheelSums {
  explicit WheelSums(std::size_t nw) : slip_sum(nw), torque_sum(nw), slip_count(nw), saturated(nw) {}
  std::vector<double> slip_sum, torque_sum;
  std::vector<int> slip_count;
  std::vector<long> saturated;
  long done_steps = 0;
};

/// One attitude sample (every `stride` steps): attitude, body and hub positions, steps
/// climbed, progress, recording and the status rules. True when the run ends here.
bool take_sim_sample(const SimModel& s, const SimRequest& req, long step, double dt, std::size_t samples_total,
                     StatusRules& rules, SimResult& r) {
  const mjData* d = s.d;
  const MjcfLayout& L = r.layout;
  const int steps = req.stair.steps;
  const std::size_t nw = s.wheel_body.size();
  auto hub = [&](std::size_t i, int axis) { return d->xpos[3 * s.wheel_body[i] + axis] * kMToMm; };
  const AttitudeSample a = attitude_of_quaternion(d->qpos + s.qadr_body + 3);
  const double bx = d->xpos[3 * s.body] * kMToMm, bz = d->xpos[3 * s.body + 2] * kMToMm;
  r.attitude.push_back(a);
  r.body_x_mm.push_back(bx);
  r.body_z_mm.push_back(bz);
  r.front_wheel_angle_rad.push_back(d->qpos[s.wheel_qadr[0]]);
  r.time_s = static_cast<double>(step) * dt;
  if (req.record) {
    if (!r.recording) r.recording = start_recording(s.m, s.d);
    record_sample(*r.recording, s.m, s.d, r.time_s);
  }
  double rear_x = INFINITY, rear_z = INFINITY;
  for (std::size_t i = 0; i < nw; ++i) {
    rear_x = std::min(rear_x, hub(i, 0)), rear_z = std::min(rear_z, hub(i, 2));
    r.hub_path_mm[i].push_back({hub(i, 0), hub(i, 2)});
  }
  int climbed = 0;
  for (int k = 1; k <= steps; ++k)
    if (rear_x > L.riser_x_mm[static_cast<std::size_t>(k - 1)] && rear_z > k * req.stair.riser_mm) climbed = k;
  r.steps_climbed = std::max(r.steps_climbed, climbed);
  r.steps_climbed_series.push_back(r.steps_climbed);
  const std::size_t n = r.attitude.size();
  if (req.progress)
    req.progress(n - 1, samples_total, std::to_string(r.steps_climbed) + " of " + std::to_string(steps) + " steps climbed");
  const bool goal = steps > 0 && climbed == steps && rear_x > L.riser_x_mm.back() + L.chain.max_radius_mm;
  if (rules.check(a, r.body_x_mm, goal, "every hub is on the top landing")) {
    r.status = rules.status();
    r.reason = rules.reason();
    if (goal && r.status == "climbed") r.climb_time_s = r.time_s;
  }
  return !r.status.empty();
}

/// Contact-point slip of this instant: velocity of the wheel's material point at each
/// contact, tangential part, averaged per wheel over its contacts.
void add_contact_slip(const SimModel& s, double dt, std::vector<double>& jacp, WheelSums& sums, SimResult& r) {
  const mjModel* m = s.m;
  mjData* d = s.d;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    int w = s.geom_wheel[static_cast<std::size_t>(con.geom1)];
    if (w < 0) w = s.geom_wheel[static_cast<std::size_t>(con.geom2)];
    if (w < 0) continue;
    const std::size_t wi = static_cast<std::size_t>(w);
    mj_jac(m, d, jacp.data(), nullptr, con.pos, s.wheel_body[wi]);
    double v[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < m->nv; ++j) v[k] += jacp[static_cast<std::size_t>(k * m->nv + j)] * d->qvel[j];
    const double vn = v[0] * con.frame[0] + v[1] * con.frame[1] + v[2] * con.frame[2];
    const double vt = std::sqrt(std::max(0.0, v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - vn * vn));
    sums.slip_sum[wi] += vt;
    ++sums.slip_count[wi];
  }
  for (std::size_t i = 0; i < r.wheels.size(); ++i) {
    if (sums.slip_count[i] > 0) {
      r.wheels[i].contact_time_s += dt;
      r.wheels[i].slip_distance_mm += sums.slip_sum[i] / sums.slip_count[i] * dt * kMToMm;
    }
    sums.slip_sum[i] = 0;
    sums.slip_count[i] = 0;
  }
}

/// Drive torques of this step: sums, peaks and saturated steps.
void add_drive_torques(const SimModel& s, double torque_limit, WheelSums& sums, SimResult& r) {
  for (std::size_t i = 0; i < r.wheels.size(); ++i) {
    const double tau = std::fabs(s.d->actuator_force[s.actuator[i]]);
    sums.torque_sum[i] += tau;
    r.wheels[i].peak_abs_torque_nm = std::max(r.wheels[i].peak_abs_torque_nm, tau);
    if (tau >= torque_limit * (1 - 1e-9)) ++sums.saturated[i];
  }
}

/// Smoothness window: every hub on the flight, i.e. the body on the stair's slope (flat
/// ground: the whole run), and the attitude samples per wheel pitch over it.
void set_smoothness_window(const Robot& robot, int steps, SimResult& r) {
  const MjcfLayout& L = r.layout;
  const std::size_t n = r.attitude.size();
  if (steps > 0) {
    const double first = L.riser_x_mm.front(), last = L.riser_x_mm.back();
    const double half_wb = 0.5 * L.wheelbase_mm;
    bool in = false;
    for (std::size_t s = 0; s < n; ++s) {
      const bool on = r.body_x_mm[s] - half_wb >= first && r.body_x_mm[s] + half_wb <= last;
      if (on && !in) r.window_from = s, in = true;
      if (on) r.window_to = s + 1;
    }
  } else {
    r.window_from = 0;
    r.window_to = n;
  }
  if (r.window_to > r.window_from + 1) {
    const double turned = r.front_wheel_angle_rad[r.window_to - 1] - r.front_wheel_angle_rad[r.window_from];
    const double seconds = static_cast<double>(r.window_to - 1 - r.window_from) / kAttitudeRate_hz;
    const int spokes = robot.pro3 ? robot.pro3->spoke_count : 3;
    if (turned > 0 && seconds > 0)
      r.period_samples = static_cast<std::size_t>(std::lround(kAttitudeRate_hz * (2 * kPi / spokes) / (turned / seconds)));
  }
}

}  // namespace

// Issue 11: the paper's Webots stair experiments ("Wheelbase Identification", "Stair
// Climbing Experiments") redone in MuJoCo; model and rules in docs/paper-notes.md section 14.
// Steps: validate, build the model, step it (sample, slip, torques), finish the wheels' sums,
// the smoothness window.
SimResult simulate(const Robot& robot, const SimRequest& req) {
  const DynamicsParams& dyn = require_dynamics(robot);
  if (!robot.pro3) throw InputError("--robot: robot \"" + robot.name + "\" has no SWhegPro3 wheel (wheel_linkage) to climb with");
  SimResult r;
  r.speed_rad_s = req.speed_rad_s.value_or(dyn.default_wheel_speed_rad_s);
  r.duration_s = req.duration_s.value_or(kDefaultDuration_s);
  validate(robot, req, r.speed_rad_s, r.duration_s);

  const SimModel s = build_sim_model(robot, req, r);
  const MjcfLayout& L = r.layout;
  r.slope_rad = std::atan2(req.stair.riser_mm, req.stair.tread_mm);
  mjModel* m = s.m;
  mjData* d = s.d;
  const std::size_t nw = L.wheel_names.size();
  for (std::size_t i = 0; i < nw; ++i) d->ctrl[s.actuator[i]] = r.speed_rad_s;
  r.wheels.resize(nw);
  for (std::size_t i = 0; i < nw; ++i) r.wheels[i].name = L.wheel_names[i];
  r.hub_path_mm.resize(nw);

  const double dt = m->opt.timestep;
  const long stride = attitude_stride(dt);
  const long total_steps = std::lround(std::ceil(r.duration_s / dt - 1e-9));
  const int steps = req.stair.steps;
  const double back_limit_mm = steps > 0 ? req.stair.tread_mm : L.chain.max_radius_mm;
  std::vector<double> jacp(3 * static_cast<std::size_t>(m->nv));
  WheelSums sums(nw);
  StatusRules rules(dyn, back_limit_mm);
  const std::size_t samples_total = static_cast<std::size_t>(total_steps / stride);

  for (long step = 0; step <= total_steps; ++step) {
    mj_step1(m, d);  // positions, velocities, contacts of this instant
    if (step % stride == 0) {
      if (take_sim_sample(s, req, step, dt, samples_total, rules, r) || step == total_steps) break;
    }
    add_contact_slip(s, dt, jacp, sums, r);
    mj_step2(m, d);  // actuation, constraint forces, integration
    add_drive_torques(s, L.wheel_torque_limit_nm, sums, r);
    ++sums.done_steps;
  }
  report_progress(req.progress, samples_total, samples_total);
  if (r.status.empty()) {
    rules.finish("the duration ran out before the climb ended");
    r.status = rules.status();
    r.reason = rules.reason();
  }
  const long done_steps = sums.done_steps;
  for (std::size_t i = 0; i < nw; ++i) {
    r.wheels[i].mean_abs_torque_nm = done_steps ? sums.torque_sum[i] / static_cast<double>(done_steps) : 0;
    r.wheels[i].torque_saturated_fraction = done_steps ? static_cast<double>(sums.saturated[i]) / static_cast<double>(done_steps) : 0;
    r.wheels[i].turned_rad = d->qpos[s.wheel_qadr[i]];
  }
  for (int w = 0; w < mjNWARNING; ++w) r.mujoco_warnings += d->warning[w].number;
  set_smoothness_window(robot, steps, r);
  return r;
}

nlohmann::json simulation_summary_json(const Robot& robot, const SimResult& r) {
  const MjcfLayout& L = r.layout;
  nlohmann::json smooth = nullptr;
  if (r.window_to > r.window_from + 1 && r.period_samples >= 2) {
    std::vector<AttitudeSample> window(r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_from),
                                       r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_to));
    io::SmoothnessRequest sr;
    sr.period_samples = r.period_samples;
    sr.period_source = "wheel_speed";
    if (L.stair && L.stair->steps > 0) sr.slope_deg = rad_to_deg(r.slope_rad);
    sr.rate_hz = kAttitudeRate_hz;
    smooth = io::smoothness_report_json(window, sr);
    smooth["window"] = {r.window_from, r.window_to};
  }
  const double motor_factor = robot.drive.reduction_ratio * robot.drive.belt_ratio * robot.drive.gearbox_efficiency;
  nlohmann::json wheels = nlohmann::json::array();
  for (const auto& w : r.wheels) {
    wheels.push_back({{"name", w.name},
                      {"mean_abs_torque_nm", w.mean_abs_torque_nm},
                      {"peak_abs_torque_nm", w.peak_abs_torque_nm},
                      {"mean_abs_motor_torque_nm", w.mean_abs_torque_nm / motor_factor},
                      {"peak_abs_motor_torque_nm", w.peak_abs_torque_nm / motor_factor},
                      {"torque_saturated_fraction", w.torque_saturated_fraction},
                      {"turned_deg", rad_to_deg(w.turned_rad)},
                      {"contact_time_s", w.contact_time_s},
                      {"slip_distance_mm", w.slip_distance_mm},
                      {"mean_slip_speed_mm_s", w.contact_time_s > 0 ? nlohmann::json(w.slip_distance_mm / w.contact_time_s)
                                                                     : nlohmann::json(nullptr)}});
  }
  const double travelled = r.body_x_mm.empty() ? 0 : r.body_x_mm.back() - r.body_x_mm.front();
  nlohmann::json settings = {
      {"robot", robot.name},
      {"robot_source", robot.source},
      {"robot_sha256", robot.sha256},
      {"tread_mm", L.stair ? nlohmann::json(L.stair->tread_mm) : nlohmann::json(nullptr)},
      {"riser_mm", L.stair ? nlohmann::json(L.stair->riser_mm) : nlohmann::json(nullptr)},
      {"steps", L.stair ? L.stair->steps : 0},
      {"slope_deg", rad_to_deg(r.slope_rad)},
      {"extension_mm", L.extension_mm},
      {"wheelbase_mm", L.wheelbase_mm},
      {"modules", L.modules},
      {"track_mm", L.track_mm},
      {"speed_rad_s", r.speed_rad_s},
      {"duration_s", r.duration_s},
      {"attitude_rate_hz", kAttitudeRate_hz},
      {"friction_coefficient", robot.contact.friction_coefficient},
      {"wheel_torque_limit_nm", L.wheel_torque_limit_nm},
      {"riser_x_mm", L.riser_x_mm},
      {"spokes", {{"arc_chords", L.chain.arc_chords},
                  {"capsule_radius_mm", L.chain.capsule_radius_mm},
                  {"max_outline_deviation_mm", L.chain.max_deviation_mm},
                  {"max_radius_mm", L.chain.max_radius_mm}}},
      {"dynamics", io::robot_to_json(robot)["dynamics"]}};
  return {{"status", r.status},
          {"reason", r.reason},
          {"steps_climbed", r.steps_climbed},
          {"time_s", r.time_s},
          {"climb_time_s", r.climb_time_s ? nlohmann::json(*r.climb_time_s) : nlohmann::json(nullptr)},
          {"travelled_mm", travelled},
          {"samples", r.attitude.size()},
          {"smoothness", smooth},
          {"wheels", wheels},
          {"mujoco", {{"version", mujoco_version_string()}, {"version_number", mujoco_version_number()}, {"warnings", r.mujoco_warnings}}},
          {"settings", settings}};
}

}  // namespace wheelleg::sim
