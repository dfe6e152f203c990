#include "wheelleg/sim/swhegpro_simulate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/smoothness_report.hpp"
#include "wheelleg/models/closed_forms.hpp"
#include "wheelleg/sim/mjcf_export.hpp"
#include "wheelleg/sim/mujoco_load.hpp"
#include "wheelleg/sim/simulate.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::sim {

namespace {

constexpr double kProMToMm = 1e3;
/// A rough field must hold this much more than the nominal travel (legged speeds vary).
constexpr double kFieldTravelMargin = 1.25;
/// The heading hold's yaw-rate command is capped so that each side runs at 1 -+ this share of
/// the speed: |omega d / 2| <= kSteerShare v.
constexpr double kSteerShare = 0.5;

/// The same clock with half-rim stance sweep `sweep_rad` (theta_f = theta_s + sweep): the
/// heading hold's per-side modulation of the gait table (theta_s, t_s and T_c unchanged).
LegClock with_sweep(LegClock c, double sweep_rad) {
  c.theta_f_rad = c.theta_s_rad + sweep_rad;
  return c;
}

double max_module_speed_rad_s(const Robot& robot) {
  return robot.dynamics->motor_max_speed_rad_s / (robot.drive.reduction_ratio * robot.drive.belt_ratio);
}

/// The legged modes' clock (paper, "Legged Mode Motion") at the commanded speed: a leg of
/// the rolling radius R sweeping its stance arc at the body's speed, v = R (theta_f - theta_s) / t_s
/// (some leg group is always in stance, so the body moves at the stance legs' speed).
LegClock pro_clock(const RimModuleDynamics& rm, ProMode mode, double leg_mm, double speed_m_s) {
  const LegClockShape& s = mode == ProMode::RHex ? rm.rhex_clock : rm.swheg_clock;
  LegClock c;
  c.mode = mode == ProMode::RHex ? LegMode::RHex : LegMode::SWheg;
  c.theta_s_rad = s.theta_s_rad;
  c.theta_f_rad = s.theta_f_rad;
  c.stance_s = leg_mm * 1e-3 * (s.theta_f_rad - s.theta_s_rad) / speed_m_s;
  c.period_s = c.stance_s / s.duty_factor;
  return c;
}

struct ProSetup {
  double speed = 0, duration = 0, wheel_speed = 0;
  std::optional<GaitSchedule> schedule;
  SwhegproLayout modules;  ///< the module layout without a scene (for the clock)
};

}  // namespace

double min_pro_speed_m_s(const Robot& robot) {
  const DynamicsParams& dyn = require_dynamics(robot);
  return dyn.stall_min_progress_mm / (dyn.stall_window_s * kProMToMm);
}

namespace {

// Every bound before any work (error contract).
ProSetup validate_pro(const Robot& robot, const SwhegproSimRequest& req) {
  const DynamicsParams& dyn = require_dynamics(robot);
  ProSetup s;
  s.modules = swhegpro_modules(robot, req.mode, req.rod_mm, req.modules);
  const RimModuleDynamics& rm = *dyn.rim_modules;
  s.speed = req.speed_m_s.value_or(rm.default_speed_m_s);
  if (!std::isfinite(s.speed) || s.speed > kProMaxSpeed_m_s)
    throw InputError("--speed: expected at most " + io::format_number(kProMaxSpeed_m_s) + " m/s, got " + io::format_number(s.speed));
  if (!(s.speed >= min_pro_speed_m_s(robot)))
    throw InputError("--speed: " + io::format_number(s.speed) + " m/s cannot be told from a stall: below " +
                     io::format_number(min_pro_speed_m_s(robot), 4) + " m/s the body advances less than "
                     "stall_min_progress_mm per stall_window_s (robot file), so every run would end \"stalled\"");
  s.duration = req.duration_s.value_or(has_risers(req.terrain) ? kProDefaultClimbDuration_s : kProDefaultDuration_s);
  check_duration(s.duration, kProMaxDuration_s);
  if (!std::isfinite(req.load_kg) || req.load_kg < 0 || req.load_kg > kMaxLoad_kg)
    throw InputError("--load-kg: expected [0, " + io::format_number(kMaxLoad_kg) + "] kg, got " + io::format_number(req.load_kg));
  (void)attitude_stride(dyn.timestep_s);
  const double vmax = max_module_speed_rad_s(robot);
  const double leg = s.modules.rolling_radius_mm;
  if (req.mode == ProMode::Wheel) {
    // Paper, "Wheeled Mode Motion": the differential drive, straight ahead.
    const DriveCommand c = differential_drive(s.speed, 0.0, robot.specs.leg_to_leg_mm * 1e-3, leg * 1e-3,
                                              robot.drive.reduction_ratio, robot.drive.belt_ratio);
    s.wheel_speed = c.left_wheel_rad_s;
    if ((1 + kSteerShare) * s.wheel_speed > vmax)
      throw InputError("--speed: " + io::format_number(s.speed) + " m/s needs up to " + io::format_number((1 + kSteerShare) * s.wheel_speed) +
                       " rad/s at the modules; the motors reach at most " + io::format_number(vmax) + " rad/s");
  } else {
    const LegClock c = pro_clock(rm, req.mode, leg, s.speed);
    if (!named_wave_gait(req.gait)) throw InputError("--gait: expected tripod, ripple or symmetric, got \"" + req.gait + "\"");
    s.schedule = make_gait_schedule(req.gait, c, req.modules);
    // The fastest phase the heading hold can ask for: a side at 1 - kSteerShare of the speed
    // sweeps the least in stance and turns the rest in flight; at 1 + kSteerShare the stance is fastest.
    const double sweep = c.theta_f_rad - c.theta_s_rad;
    const LegClock slow = with_sweep(c, (1 - kSteerShare) * sweep), fast = with_sweep(c, (1 + kSteerShare) * sweep);
    if (const char* why = leg_clock_problem(fast)) throw InputError(std::string("--robot: dynamics/rim_modules/leg_clock: ") + why);
    const double flight = leg_clock_rate_rad_s(slow, slow.stance_s);
    if (std::max(flight, leg_clock_rate_rad_s(fast, 0.0)) > vmax)
      throw InputError("--speed: " + io::format_number(s.speed) + " m/s needs the clock's flight phase at " + io::format_number(flight) +
                       " rad/s (period " + io::format_number(c.period_s, 4) + " s); the motors reach at most " +
                       io::format_number(vmax) + " rad/s");
  }
  return s;
}

/// One run: the model, its ids and the accumulators of the window.
class ProRun {
 public:
  ProRun(const Robot& robot, const SwhegproSimRequest& req, const ProSetup& s, SwhegproSimResult& r)
      : robot_(robot), req_(req), s_(s), r_(r), dyn_(*robot.dynamics) {}
  void run();

 private:
  void build();
  bool in_window(double t, double body_x) const;
  void command(double t);
  bool sample(long step, std::size_t samples_total);
  void accumulate(bool window);
  void finish();

  const Robot& robot_;
  const SwhegproSimRequest& req_;
  const ProSetup& s_;
  SwhegproSimResult& r_;
  const DynamicsParams& dyn_;
  MjModelPtr mp_;
  MjDataPtr dp_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int body_ = 0, qadr_body_ = 0;
  std::vector<int> mod_body_, qadr_, dadr_, act_;
  std::vector<int> geom_module_;
  std::vector<double> qvel_before_, start_angle_;
  std::vector<double> ref_err_;
  // Window accumulators, per motor.
  std::vector<double> pos_power_, net_power_, abs_torque_, err2_;
  std::vector<long> saturated_;
  long window_steps_ = 0;
  double dt_ = 0;
  std::optional<StatusRules> rules_;
  // The heading hold (the operator's role): yaw-rate command and each leg's latched clock.
  double omega_cmd_ = 0, abs_omega_sum_ = 0;
  long omega_steps_ = 0;
  std::vector<long> cycle_;
  std::vector<LegClock> leg_clock_;
};

void ProRun::build() {
  const std::size_t n = s_.modules.module_names.size();
  SwhegproMjcfRequest mreq;
  mreq.mode = req_.mode;
  mreq.modules = req_.modules;
  mreq.rod_mm = req_.rod_mm;
  mreq.terrain = req_.terrain;
  mreq.load_kg = req_.load_kg;
  for (std::size_t i = 0; i < n; ++i)
    mreq.initial_angle_rad.push_back(s_.schedule ? s_.schedule->angle_rad(i, 0.0) + s_.modules.leg_down_angle_rad : 0.0);
  const SwhegproModel model = export_swhegpro_mjcf(robot_, mreq);
  r_.layout = model.layout;
  const SwhegproLayout& L = r_.layout;
  const double travel_mm = kFieldTravelMargin * s_.speed * kProMToMm * s_.duration;
  if (L.terrain.cells > 0 && L.front_x_mm + travel_mm > L.terrain.field_x1_mm)
    throw InputError("--duration: " + io::format_number(s_.duration) + " s at " + io::format_number(s_.speed) + " m/s would run off the " +
                     io::format_number(L.terrain.field_x1_mm - L.terrain.field_x0_mm) + " mm field (dynamics/terrains; at most " +
                     io::format_number((L.terrain.field_x1_mm - L.front_x_mm) / (kFieldTravelMargin * s_.speed * kProMToMm), 4) + " s)");
  mp_ = load_mjcf_string(model.xml, model.files);
  m_ = mp_.get();
  dp_ = make_data(m_);
  d_ = dp_.get();
  body_ = named_id(m_, mjOBJ_BODY, "body");
  qadr_body_ = m_->jnt_qposadr[named_id(m_, mjOBJ_JOINT, "root")];
  mod_body_.resize(n), qadr_.resize(n), dadr_.resize(n), act_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = L.module_names[i];
    mod_body_[i] = named_id(m_, mjOBJ_BODY, name);
    const int j = named_id(m_, mjOBJ_JOINT, "hinge_" + name);
    qadr_[i] = m_->jnt_qposadr[j];
    dadr_[i] = m_->jnt_dofadr[j];
    act_[i] = named_id(m_, mjOBJ_ACTUATOR, "drive_" + name);
    d_->qpos[qadr_[i]] = L.initial_angle_rad[i];
  }
  geom_module_.assign(static_cast<std::size_t>(m_->ngeom), -1);
  for (int g = 0; g < m_->ngeom; ++g)
    for (std::size_t i = 0; i < n; ++i)
      if (m_->body_weldid[m_->geom_bodyid[g]] == mod_body_[i]) geom_module_[static_cast<std::size_t>(g)] = static_cast<int>(i);
  dt_ = m_->opt.timestep;
  r_.motors.resize(n);
  for (std::size_t i = 0; i < n; ++i) r_.motors[i].name = L.module_names[i];
  pos_power_.assign(n, 0), net_power_.assign(n, 0), abs_torque_.assign(n, 0), err2_.assign(n, 0);
  saturated_.assign(n, 0);
  qvel_before_.assign(n, 0), ref_err_.assign(n, 0);
  cycle_.assign(n, std::numeric_limits<long>::min());
  leg_clock_.assign(n, s_.schedule ? s_.schedule->clock : LegClock{});
  start_angle_ = L.initial_angle_rad;
}

bool ProRun::in_window(double t, double body_x) const {
  const TerrainLayout& T = r_.layout.terrain;
  if (T.spec.kind == TerrainKind::Stair) return body_x >= T.riser_x_mm.front() && body_x <= T.riser_x_mm.back();
  return t >= dyn_.rim_modules->settle_time_s - 1e-12;
}

// Paper, "Control": velocity commands in wheel mode, clock-driven positions in legged modes,
// tracked by PD servos (force = ctrl - kp q - kv qdot).
void ProRun::command(double t) {
  const SwhegproLayout& L = r_.layout;
  // Heading hold: omega = -k psi, capped (paper, "Control": the operator's (v, omega) command).
  const double yaw = attitude_of_quaternion(d_->qpos + qadr_body_ + 3).yaw_rad;
  const double cap = kSteerShare * s_.speed / (0.5 * L.track_mm * 1e-3);
  omega_cmd_ = std::clamp(-dyn_.rim_modules->heading_gain_per_s * yaw, -cap, cap);
  abs_omega_sum_ += std::fabs(omega_cmd_), ++omega_steps_;
  r_.max_abs_yaw_rad = std::max(r_.max_abs_yaw_rad, std::fabs(yaw));
  // Each side's share of the speed, as the differential drive's omega_Right / omega_Left.
  const double right = 1 + omega_cmd_ * 0.5 * L.track_mm * 1e-3 / s_.speed, left = 2 - right;
  for (std::size_t i = 0; i < act_.size(); ++i) {
    const double q = d_->qpos[qadr_[i]], w = d_->qvel[dadr_[i]];
    const double share = L.module_names[i][0] == 'R' ? right : left;
    if (s_.schedule) {
      // A leg's stance sweep is latched at its touchdown (the start of its clock cycle), so
      // that its trajectory stays continuous; without a turn command it is the gait table's.
      const GaitSchedule& g = *s_.schedule;
      const double offset = g.offset_s[i];
      const long n = static_cast<long>(std::floor((t - offset) / g.clock.period_s));
      if (n != cycle_[i]) {
        cycle_[i] = n;
        leg_clock_[i] = with_sweep(g.clock, share * (g.clock.theta_f_rad - g.clock.theta_s_rad));
      }
      const double q_ref = leg_clock_angle_rad(leg_clock_[i], t, offset) + L.leg_down_angle_rad;
      const double w_ref = leg_clock_rate_rad_s(leg_clock_[i], t, offset);
      d_->ctrl[act_[i]] = L.kp_nm_per_rad * q_ref + L.kv_nm_s_per_rad * w_ref;
      ref_err_[i] = q - q_ref;
    } else {
      const double w_ref = share * s_.wheel_speed;
      d_->ctrl[act_[i]] = L.kv_nm_s_per_rad * w_ref;
      ref_err_[i] = w - w_ref;
    }
    qvel_before_[i] = w;
  }
}

bool ProRun::sample(long step, std::size_t samples_total) {
  const SwhegproLayout& L = r_.layout;
  const TerrainLayout& T = L.terrain;
  const AttitudeSample a = attitude_of_quaternion(d_->qpos + qadr_body_ + 3);
  r_.attitude.push_back(a);
  r_.body_x_mm.push_back(d_->xpos[3 * body_] * kProMToMm);
  r_.body_z_mm.push_back(d_->xpos[3 * body_ + 2] * kProMToMm);
  r_.max_lateral_drift_mm = std::max(r_.max_lateral_drift_mm, std::fabs(d_->xpos[3 * body_ + 1] * kProMToMm));
  r_.time_s = static_cast<double>(step) * dt_;
  bool goal = false;
  if (has_risers(T.spec)) {
    double rear_x = INFINITY, low_z = INFINITY;
    for (int b : mod_body_) rear_x = std::min(rear_x, d_->xpos[3 * b] * kProMToMm), low_z = std::min(low_z, d_->xpos[3 * b + 2] * kProMToMm);
    int climbed = 0;
    for (int k = 1; k <= T.spec.stair.steps; ++k)
      if (rear_x > T.riser_x_mm[static_cast<std::size_t>(k - 1)] && low_z > k * T.spec.stair.riser_mm) climbed = k;
    r_.steps_climbed = std::max(r_.steps_climbed, climbed);
    goal = climbed == T.spec.stair.steps && rear_x > T.riser_x_mm.back() + L.chain.max_radius_mm;
  }
  if (req_.progress) {
    const std::string label = has_risers(T.spec) ? std::to_string(r_.steps_climbed) + " of " + std::to_string(T.spec.stair.steps) + " steps climbed"
                                                 : io::format_number(r_.body_x_mm.back() - r_.body_x_mm.front(), 4) + " mm travelled";
    req_.progress(r_.attitude.size() - 1, samples_total, label);
  }
  if (!rules_) rules_.emplace(dyn_, T.spec.kind == TerrainKind::Stair ? T.spec.stair.tread_mm : L.chain.max_radius_mm);
  if (rules_->check(a, r_.body_x_mm, goal, has_risers(T.spec) ? "every hub is on the top landing" : "")) {
    r_.status = rules_->status();
    r_.reason = rules_->reason();
    if (r_.status == "climbed") r_.climb_time_s = r_.time_s;
    return true;
  }
  return false;
}

void ProRun::accumulate(bool window) {
  const double limit = r_.layout.wheel_torque_limit_nm;
  for (std::size_t i = 0; i < act_.size(); ++i) {
    const double tau = d_->actuator_force[act_[i]];
    MotorStats& ms = r_.motors[i];
    if (window) {
      const double p = tau * qvel_before_[i];
      pos_power_[i] += std::max(p, 0.0);
      net_power_[i] += p;
      abs_torque_[i] += std::fabs(tau);
      err2_[i] += ref_err_[i] * ref_err_[i];
      ms.peak_abs_torque_nm = std::max(ms.peak_abs_torque_nm, std::fabs(tau));
      ms.max_tracking_error_rad = std::max(ms.max_tracking_error_rad, std::fabs(ref_err_[i]));
      if (std::fabs(tau) >= limit * (1 - 1e-9)) ++saturated_[i];
    }
  }
  if (window) ++window_steps_;
}

void ProRun::run() {
  build();
  const long stride = attitude_stride(dt_);
  const long total_steps = std::lround(std::ceil(s_.duration / dt_ - 1e-9));
  const std::size_t samples_total = static_cast<std::size_t>(total_steps / stride);
  std::vector<char> touching(act_.size());
  for (long step = 0; step <= total_steps; ++step) {
    mj_step1(m_, d_);  // positions, velocities, contacts of this instant
    if (step % stride == 0 && (sample(step, samples_total) || step == total_steps)) break;
    std::fill(touching.begin(), touching.end(), 0);
    for (int c = 0; c < d_->ncon; ++c) {
      int w = geom_module_[static_cast<std::size_t>(d_->contact[c].geom1)];
      if (w < 0) w = geom_module_[static_cast<std::size_t>(d_->contact[c].geom2)];
      if (w >= 0) touching[static_cast<std::size_t>(w)] = 1;
    }
    for (std::size_t i = 0; i < act_.size(); ++i)
      if (touching[i]) r_.motors[i].contact_time_s += dt_;
    const double t = static_cast<double>(step) * dt_;
    command(t);
    const bool window = in_window(t, d_->xpos[3 * body_] * kProMToMm);
    mj_step2(m_, d_);  // actuation, constraint forces, integration
    accumulate(window);
  }
  report_progress(req_.progress, samples_total, samples_total);
  finish();
}

void ProRun::finish() {
  if (r_.status.empty()) {
    if (!rules_) rules_.emplace(dyn_, r_.layout.chain.max_radius_mm);
    rules_->finish(has_risers(r_.layout.terrain.spec) ? "the duration ran out before the top landing" : "the duration ran out");
    r_.status = rules_->status();
    r_.reason = rules_->reason();
  }
  for (int w = 0; w < mjNWARNING; ++w) r_.mujoco_warnings += d_->warning[w].number;
  const SwhegproLayout& L = r_.layout;
  r_.left_field = L.terrain.cells > 0 &&
                  r_.max_lateral_drift_mm + 0.5 * L.track_mm + L.chain.capsule_radius_mm > L.terrain.field_half_width_mm;
  r_.mean_abs_yaw_rate_cmd_rad_s = omega_steps_ ? abs_omega_sum_ / static_cast<double>(omega_steps_) : 0;
  const double steps = static_cast<double>(std::max(1L, window_steps_));
  for (std::size_t i = 0; i < act_.size(); ++i) {
    MotorStats& ms = r_.motors[i];
    ms.mean_power_w = window_steps_ ? pos_power_[i] / steps : 0;
    ms.mean_net_power_w = window_steps_ ? net_power_[i] / steps : 0;
    ms.mean_abs_torque_nm = window_steps_ ? abs_torque_[i] / steps : 0;
    ms.torque_saturated_fraction = window_steps_ ? static_cast<double>(saturated_[i]) / steps : 0;
    ms.rms_tracking_error_rad = window_steps_ ? std::sqrt(err2_[i] / steps) : 0;
    ms.turned_rad = d_->qpos[qadr_[i]] - start_angle_[i];
    r_.mean_power_w += ms.mean_power_w;
  }
  // The window over the 100 Hz samples, by the same rule.
  bool in = false;
  for (std::size_t k = 0; k < r_.attitude.size(); ++k) {
    if (!in_window(static_cast<double>(k) / kAttitudeRate_hz, r_.body_x_mm[k])) continue;
    if (!in) r_.window_from = k, in = true;
    r_.window_to = k + 1;
  }
  if (r_.window_to > r_.window_from + 1) {
    const double secs = static_cast<double>(r_.window_to - 1 - r_.window_from) / kAttitudeRate_hz;
    r_.mean_speed_m_s = (r_.body_x_mm[r_.window_to - 1] - r_.body_x_mm[r_.window_from]) * 1e-3 / secs;
    if (r_.mean_speed_m_s > 0)
      r_.specific_resistance = specific_resistance(r_.mean_power_w, r_.layout.total_mass_kg, r_.mean_speed_m_s);
  }
  r_.period_samples = s_.schedule ? static_cast<std::size_t>(std::lround(s_.schedule->clock.period_s * kAttitudeRate_hz))
                                  : static_cast<std::size_t>(std::lround(kAttitudeRate_hz * kPi / s_.wheel_speed));
}

}  // namespace

// Issue 20: the paper's SWhegPro experiments ("Wheels Number Selection", "SWhegPro
// Performance") in MuJoCo; model and rules in docs/paper-notes.md section 18.
SwhegproSimResult simulate_swhegpro(const Robot& robot, const SwhegproSimRequest& req) {
  const ProSetup s = validate_pro(robot, req);
  SwhegproSimResult r;
  r.speed_cmd_m_s = s.speed;
  r.duration_s = s.duration;
  r.wheel_speed_cmd_rad_s = s.wheel_speed;
  r.schedule = s.schedule;
  r.gait = s.schedule ? req.gait : "";
  ProRun run(robot, req, s, r);
  run.run();
  return r;
}

nlohmann::json swhegpro_summary_json(const Robot& robot, const SwhegproSimResult& r) {
  const SwhegproLayout& L = r.layout;
  const TerrainLayout& T = L.terrain;
  nlohmann::json smooth = nullptr;
  if (r.window_to > r.window_from + 1 && r.period_samples >= 2) {
    std::vector<AttitudeSample> window(r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_from),
                                       r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_to));
    io::SmoothnessRequest sr;
    sr.yaw = YawReference::LinearTrend;
    sr.yaw_name = "trend";
    sr.period_samples = r.period_samples;
    sr.period_source = r.schedule ? "gait_period" : "half_turn";
    if (T.spec.kind != TerrainKind::Step) sr.slope_deg = rad_to_deg(T.slope_rad);
    sr.rate_hz = kAttitudeRate_hz;
    smooth = io::smoothness_report_json(window, sr);
    smooth["window"] = {r.window_from, r.window_to};
  }
  nlohmann::json motors = nlohmann::json::array();
  for (const auto& m : r.motors) {
    const bool legged = r.schedule.has_value();
    motors.push_back({{"name", m.name},
                      {"mean_power_w", m.mean_power_w},
                      {"mean_net_power_w", m.mean_net_power_w},
                      {"mean_abs_torque_nm", m.mean_abs_torque_nm},
                      {"peak_abs_torque_nm", m.peak_abs_torque_nm},
                      {"torque_saturated_fraction", m.torque_saturated_fraction},
                      {legged ? "rms_tracking_error_deg" : "rms_speed_error_rad_s",
                       legged ? rad_to_deg(m.rms_tracking_error_rad) : m.rms_tracking_error_rad},
                      {legged ? "max_tracking_error_deg" : "max_speed_error_rad_s",
                       legged ? rad_to_deg(m.max_tracking_error_rad) : m.max_tracking_error_rad},
                      {"turned_deg", rad_to_deg(m.turned_rad)},
                      {"contact_time_s", m.contact_time_s}});
  }
  nlohmann::json gait = nullptr;
  if (r.schedule) {
    const GaitSchedule& g = *r.schedule;
    nlohmann::json ph = nlohmann::json::object();
    for (std::size_t k = 0; k < g.legs.size(); ++k) ph[g.legs[k]] = g.phase_cycles[k];
    gait = {{"gait", g.gait},
            {"clock_mode", g.clock.mode == LegMode::RHex ? "rhex" : "swheg"},
            {"period_s", g.clock.period_s},
            {"stance_s", g.clock.stance_s},
            {"duty_factor", g.clock.stance_s / g.clock.period_s},
            {"theta_s_deg", rad_to_deg(g.clock.theta_s_rad)},
            {"theta_f_deg", rad_to_deg(g.clock.theta_f_rad)},
            {"stance_speed_deg_s", rad_to_deg(leg_clock_rate_rad_s(g.clock, 0.0))},
            {"flight_speed_deg_s", rad_to_deg(leg_clock_rate_rad_s(g.clock, g.clock.stance_s))},
            {"phase_offsets_cycles", ph}};
  }
  const double travelled = r.body_x_mm.empty() ? 0 : r.body_x_mm.back() - r.body_x_mm.front();
  nlohmann::json settings = {
      {"robot", robot.name},
      {"robot_source", robot.source},
      {"robot_sha256", robot.sha256},
      {"mode", pro_mode_name(L.mode)},
      {"modules", L.modules},
      {"rod_mm", {L.rod_mm[0], L.rod_mm[1]}},
      {"opening_deg", {rad_to_deg(L.opening_rad[0]), rad_to_deg(L.opening_rad[1])}},
      {"speed_m_s", r.speed_cmd_m_s},
      {"wheel_speed_rad_s", r.schedule ? nlohmann::json(nullptr) : nlohmann::json(r.wheel_speed_cmd_rad_s)},
      {"load_kg", L.payload_kg},
      {"duration_s", r.duration_s},
      {"attitude_rate_hz", kAttitudeRate_hz},
      {"module_pitch_mm", L.module_pitch_mm},
      {"track_mm", L.track_mm},
      {"wheel_torque_limit_nm", L.wheel_torque_limit_nm},
      {"servo", {{"kind", L.servo}, {"kp_nm_per_rad", L.kp_nm_per_rad}, {"kv_nm_s_per_rad", L.kv_nm_s_per_rad}}},
      {"rims", {{"arc_chords", L.chain.arc_chords},
                {"capsule_radius_mm", L.chain.capsule_radius_mm},
                {"max_outline_deviation_mm", L.chain.max_deviation_mm},
                {"max_radius_mm", L.chain.max_radius_mm},
                {"rolling_radius_mm", L.rolling_radius_mm}}},
      {"dynamics", io::robot_to_json(robot)["dynamics"]}};
  return {{"status", r.status},
          {"reason", r.reason},
          {"time_s", r.time_s},
          {"steps_climbed", r.steps_climbed},
          {"climb_time_s", r.climb_time_s ? nlohmann::json(*r.climb_time_s) : nlohmann::json(nullptr)},
          {"travelled_mm", travelled},
          {"heading", {{"gain_per_s", robot.dynamics->rim_modules->heading_gain_per_s},
                       {"max_abs_yaw_deg", rad_to_deg(r.max_abs_yaw_rad)},
                       {"mean_abs_yaw_rate_command_rad_s", r.mean_abs_yaw_rate_cmd_rad_s},
                       {"max_lateral_drift_mm", r.max_lateral_drift_mm},
                       {"left_field", r.left_field}}},
          {"samples", r.attitude.size()},
          {"smoothness", smooth},
          {"speed", {{"commanded_m_s", r.speed_cmd_m_s}, {"mean_m_s", r.mean_speed_m_s}}},
          {"power", {{"mean_w", r.mean_power_w},
                     {"mass_kg", L.total_mass_kg},
                     {"specific_resistance", r.specific_resistance ? nlohmann::json(*r.specific_resistance) : nlohmann::json(nullptr)},
                     {"definition", "sum over the motors of the mean positive mechanical power tau omega at the modules over the "
                                    "smoothness window; SR = P / (M g v) with v the body's mean forward speed there"}}},
          {"motors", motors},
          {"gait", gait},
          {"terrain", terrain_summary_json(T)},
          {"mujoco", {{"version", mujoco_version_string()}, {"version_number", mujoco_version_number()}, {"warnings", r.mujoco_warnings}}},
          {"settings", settings}};
}

}  // namespace wheelleg::sim
