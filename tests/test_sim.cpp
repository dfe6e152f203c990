// MuJoCo export and simulation (issue 11; docs/paper-notes.md section 14).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "test_support.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/sim/hub_path.hpp"
#include "wheelleg/sim/mjcf_export.hpp"
#include "wheelleg/sim/mujoco_load.hpp"
#include "wheelleg/sim/simulate.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

using wheelleg::test_support::pro3_robot;
namespace {

using wheelleg::test_support::expect_input_error;

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("wheelleg_test_sim_" + name);
}

}  // namespace

TEST(MjcfExport, LoadsAndMassHubsAndTrackMatchTheRobotFile) {
  for (double wheelbase : {460.0, 510.0, 560.0}) {
    sim::MjcfRequest req;
    req.wheelbase_mm = wheelbase;
    req.stair = sim::StairScene{300, 160, 6};
    const sim::MjcfModel model = sim::export_mjcf(pro3_robot(), req);
    sim::MjModelPtr m = sim::load_mjcf_string(model.xml);
    ASSERT_TRUE(m);
    double mass = 0;
    for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
    EXPECT_NEAR(mass, pro3_robot().specs.total_mass_kg, 1e-9);
    sim::MjDataPtr d = sim::make_data(m.get());
    mj_forward(m.get(), d.get());
    auto hub = [&](const char* name, int axis) {
      const int id = mj_name2id(m.get(), mjOBJ_BODY, name);
      EXPECT_GE(id, 0) << name;
      return d->xpos[3 * id + axis] * 1e3;
    };
    EXPECT_NEAR(hub("wheel_front_left", 0) - hub("wheel_rear_left", 0), wheelbase, 1e-9);
    EXPECT_NEAR(hub("wheel_front_right", 0) - hub("wheel_rear_right", 0), wheelbase, 1e-9);
    EXPECT_NEAR(hub("wheel_front_left", 1) - hub("wheel_front_right", 1), pro3_robot().specs.leg_to_leg_mm, 1e-9);
    EXPECT_NEAR(hub("wheel_rear_left", 1) - hub("wheel_rear_right", 1), pro3_robot().specs.leg_to_leg_mm, 1e-9);
    EXPECT_EQ(m->nu, 4);
    // Actuator torque limit = Kt * I_max * reduction * belt * efficiency (robot file drive train).
    const auto& dt = pro3_robot().drive;
    const double limit = dt.motor_torque_constant_nm_per_a * dt.motor_current_limit_a * dt.reduction_ratio * dt.belt_ratio *
                         dt.gearbox_efficiency;
    for (int a = 0; a < m->nu; ++a) {
      EXPECT_NEAR(m->actuator_forcerange[2 * a + 1], limit, 1e-8);
      EXPECT_NEAR(m->actuator_forcerange[2 * a], -limit, 1e-8);
    }
    EXPECT_NEAR(m->geom_friction[0], pro3_robot().contact.friction_coefficient, 1e-12);
  }
  // Default wheelbase: the robot file's hip_to_hip_mm.
  EXPECT_DOUBLE_EQ(sim::export_mjcf(pro3_robot(), {}).layout.wheelbase_mm, pro3_robot().specs.hip_to_hip_mm);
}

TEST(MjcfExport, SpokeChainDeviationIsTheChordSagitta) {
  for (double x : {10.0, 30.0, 50.0}) {
    const sim::SpokeChain c = sim::pro3_spoke_chain(pro3_robot(), x);
    const double r2 = pro3_robot().pro3->r2_mm;
    const double sweep = pro3_robot().pro3->L_arc_mm / r2;
    const double sagitta = r2 * (1 - std::cos(sweep / c.arc_chords / 2));
    // The chords' vertices lie on the arc, so the largest gap is a chord's sagitta (sampled
    // exactly at the chord midpoints); the links are exact.
    EXPECT_NEAR(c.max_deviation_mm, sagitta, 1e-9) << x;
    EXPECT_LE(c.max_deviation_mm, pro3_robot().dynamics->outline_max_chord_deviation_mm);
    EXPECT_EQ(c.pieces.size(), static_cast<std::size_t>(3 * (c.arc_chords + 1)));
  }
}

TEST(MjcfExport, ErrorsNameTheFlag) {
  sim::MjcfRequest req;
  req.wheelbase_mm = 100;
  expect_input_error([&] { sim::export_mjcf(pro3_robot(), req); }, "--wheelbase");
  req = {};
  req.extension_mm = 80;
  expect_input_error([&] { sim::export_mjcf(pro3_robot(), req); }, "--extension");
  req = {};
  req.stair = sim::StairScene{300, 160, sim::kMaxStairSteps + 1};
  expect_input_error([&] { sim::export_mjcf(pro3_robot(), req); }, "--stair");
  req.stair = sim::StairScene{300, -1, 3};
  expect_input_error([&] { sim::export_mjcf(pro3_robot(), req); }, "--stair");
  expect_input_error([&] { sim::export_mjcf(io::load_robot("swhegpro"), {}); }, "--robot");
}

// Free fall (no ground): MuJoCo's semi-implicit Euler gives v_n = -g n dt exactly and
// z_n = z_0 - g dt^2 n (n + 1) / 2; the continuous 1/2 g t^2 differs from it by g t dt / 2.
TEST(Simulate, FreeFallMatchesGravity) {
  sim::MjcfRequest req;
  req.ground = false;
  sim::MjModelPtr m = sim::load_mjcf_string(sim::export_mjcf(pro3_robot(), req).xml);
  sim::MjDataPtr d = sim::make_data(m.get());
  const double z0 = d->qpos[2], dt = m->opt.timestep;
  const int n = 300;
  for (int i = 0; i < n; ++i) mj_step(m.get(), d.get());
  EXPECT_NEAR(d->qacc[2], -kGravity_m_s2, 1e-9);
  EXPECT_NEAR(d->qvel[2], -kGravity_m_s2 * n * dt, 1e-9);
  EXPECT_NEAR(d->qpos[2] - z0, -kGravity_m_s2 * dt * dt * n * (n + 1) / 2, 1e-9);
  const double t = n * dt;
  EXPECT_NEAR(d->qpos[2] - z0, -0.5 * kGravity_m_s2 * t * t, kGravity_m_s2 * t * dt / 2 + 1e-9);
  EXPECT_NEAR(d->qvel[0], 0.0, 1e-12);  // no horizontal drift, no rotation
  EXPECT_NEAR(d->qvel[4], 0.0, 1e-12);
}

// Flat ground: a rigid shape rolling without slip on a line advances one convex-hull
// perimeter per revolution, so the hub's speed is omega * P_hull / (2 pi). Measured from the
// hub travel per hinge angle over whole spoke pitches after a 1 s start. Tolerance 2 %:
// the soft contact (a few mm of penetration under 17.65 kg, about 1 % of the 0.19 m mean
// radius) and slip at each tip touchdown shorten the stride; a larger error would mean the
// geometry or the drive is wrong.
TEST(Simulate, FlatGroundRollingSpeedMatchesTheWheelGeometry) {
  sim::SimRequest req;
  req.stair = {300, 160, 0};
  req.duration_s = 8;
  req.speed_rad_s = 2;
  const sim::SimResult r = sim::simulate(pro3_robot(), req);
  ASSERT_EQ(r.status, "duration_reached") << r.reason;
  const double pitch = 2 * kPi / 3;
  const std::size_t from = 100;
  const double phi0 = r.front_wheel_angle_rad[from];
  std::size_t to = from;
  for (std::size_t i = from; i < r.front_wheel_angle_rad.size(); ++i)
    if (std::floor((r.front_wheel_angle_rad[i] - phi0) / pitch) > std::floor((r.front_wheel_angle_rad[to] - phi0) / pitch)) to = i;
  const double turned = r.front_wheel_angle_rad[to] - phi0;
  ASSERT_GT(turned, 4 * pitch);
  const double predicted_mm_per_rad = r.layout.chain.hull_perimeter_mm / (2 * kPi);
  const double measured_mm_per_rad = (r.body_x_mm[to] - r.body_x_mm[from]) / turned;
  std::printf("flat rolling: measured %.4f mm/rad, hull prediction %.4f mm/rad, ratio %.5f\n", measured_mm_per_rad,
              predicted_mm_per_rad, measured_mm_per_rad / predicted_mm_per_rad);
  EXPECT_NEAR(measured_mm_per_rad / predicted_mm_per_rad, 1.0, 0.02)
      << "measured " << measured_mm_per_rad << " mm/rad, predicted " << predicted_mm_per_rad;
  // The servo holds the commanded speed on the flat within 5 %.
  const double seconds = static_cast<double>(to - from) / sim::kAttitudeRate_hz;
  EXPECT_NEAR(turned / seconds, 2.0, 0.1);
  EXPECT_EQ(r.mujoco_warnings, 0);
}

TEST(Simulate, LogCostColumnIsTheSwhegCostOnEveryRow) {
  sim::SimRequest req;
  req.stair = {300, 160, 2};
  req.duration_s = 4;
  const sim::SimResult r = sim::simulate(pro3_robot(), req);
  const auto path = temp_path("log.csv");
  {
    std::ofstream out(path);
    out << io::attitude_log_csv(r.attitude);
  }
  const io::AttitudeLog log = io::read_attitude_log(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(log.samples.size(), r.attitude.size());
  ASSERT_EQ(log.logged_cost.size(), r.attitude.size());
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const auto& s = log.samples[i];
    EXPECT_NEAR(log.logged_cost[i], 1000.0 * (s.pitch_rad * s.pitch_rad + s.roll_rad * s.roll_rad), 1e-12) << i;
    EXPECT_EQ(s.pitch_rad, r.attitude[i].pitch_rad) << i;  // shortest round-trip numbers
  }
  EXPECT_EQ(r.attitude.size(), static_cast<std::size_t>(std::lround(r.time_s * sim::kAttitudeRate_hz)) + 1);
}

TEST(Simulate, TwoRunsAreByteIdentical) {
  sim::SimRequest req;
  req.stair = {300, 160, 2};
  req.duration_s = 4;
  const sim::SimResult a = sim::simulate(pro3_robot(), req), b = sim::simulate(pro3_robot(), req);
  EXPECT_EQ(io::dump_json(sim::simulation_summary_json(pro3_robot(), a)), io::dump_json(sim::simulation_summary_json(pro3_robot(), b)));
  EXPECT_EQ(io::attitude_log_csv(a.attitude), io::attitude_log_csv(b.attitude));
}

TEST(Simulate, ClimbsThePaperStairFullyOpened) {
  sim::SimRequest req;
  req.stair = {300, 160, 6};
  const sim::SimResult r = sim::simulate(pro3_robot(), req);
  EXPECT_EQ(r.status, "climbed") << r.reason;
  EXPECT_EQ(r.steps_climbed, 6);
  ASSERT_TRUE(r.climb_time_s.has_value());
  EXPECT_EQ(r.mujoco_warnings, 0);
  const nlohmann::json j = sim::simulation_summary_json(pro3_robot(), r);
  // Same shape as `wheelleg smoothness --json`.
  ASSERT_TRUE(j["smoothness"].is_object());
  for (const char* k : {"J", "cycles", "deviation", "samples", "window", "status", "rate_hz", "yaw_reference"})
    EXPECT_TRUE(j["smoothness"].contains(k)) << k;
  for (const char* k : {"mean_deg", "rms_deg", "min_deg", "max_deg"}) EXPECT_TRUE(j["smoothness"]["J"].contains(k)) << k;
  EXPECT_EQ(j["mujoco"]["version_number"], mj_version());
  EXPECT_EQ(j["wheels"].size(), 4u);
  for (const auto& w : j["wheels"])
    EXPECT_LE(w["peak_abs_torque_nm"].get<double>(), r.layout.wheel_torque_limit_nm * (1 + 1e-9));
}

TEST(Simulate, RiserFarBeyondTheSpokesDoesNotClimb) {
  sim::SimRequest req;
  req.stair = {400, 450, 1};
  req.duration_s = 10;
  const sim::SimResult r = sim::simulate(pro3_robot(), req);
  EXPECT_NE(r.status, "climbed");
  EXPECT_EQ(r.steps_climbed, 0);
}

TEST(Simulate, InvalidSettingsNameTheFlag) {
  auto run = [](sim::SimRequest req) { return [req] { sim::simulate(pro3_robot(), req); }; };
  sim::SimRequest req;
  req.speed_rad_s = 1000;  // beyond the motors' no-load speed at the wheel
  expect_input_error(run(req), "--speed");
  req = {};
  req.speed_rad_s = std::nan("");
  expect_input_error(run(req), "--speed");
  req = {};
  req.duration_s = sim::kMaxDuration_s + 1;
  expect_input_error(run(req), "--duration");
  req = {};
  req.stair.steps = sim::kMaxStairSteps + 1;
  expect_input_error(run(req), "--steps");
  req = {};
  req.stair.tread_mm = INFINITY;
  expect_input_error(run(req), "--tread");
  req = {};
  req.stair.riser_mm = 0;
  expect_input_error(run(req), "--riser");
  req = {};
  req.wheelbase_mm = 300;
  expect_input_error(run(req), "--wheelbase");
  req = {};
  req.extension_mm = -1;
  expect_input_error(run(req), "--extension");
  expect_input_error([] { sim::simulate(io::load_robot("swhegpro"), {}); }, "--robot");
}

// Hub paths (kinematics against dynamics): a staircase-shaped periodic reference, one riser
// and one tread per cycle. The same staircase lifted by d lies exactly d from it both ways
// (every lifted tread point is d above its tread; the riser feet are d from the lifted
// path), so the Hausdorff distance is d; the reference itself is at distance 0.
TEST(HubPath, DistanceToAPeriodicPathByHand) {
  const double L = 300, H = 160, d = 5;
  sim::PeriodicPath ref;
  ref.period = {L, H};
  ref.cycle = {{0, 0}, {0, H}, {L, H}};
  auto staircase = [&](double lift, int cycles) {
    std::vector<planar::Vec2> path;
    for (int k = 0; k < cycles; ++k)
      for (int i = 0; i < 30; ++i) {
        // the riser in 10 samples, the tread in 20
        const planar::Vec2 p = i < 10 ? planar::Vec2{0, H * i / 10.0} : planar::Vec2{L * (i - 10) / 20.0, H};
        path.push_back({p.x + k * L, p.y + k * H + lift});
      }
    return path;
  };
  const sim::PathDifference same = sim::compare_to_periodic(staircase(0, 4), ref);
  ASSERT_TRUE(same.available);
  EXPECT_NEAR(same.max_mm, 0, 1e-9);
  EXPECT_GE(same.whole_cycles, 2);
  const sim::PathDifference lifted = sim::compare_to_periodic(staircase(d, 4), ref);
  ASSERT_TRUE(lifted.available);
  EXPECT_NEAR(lifted.to_reference_max_mm, d, 1e-9);
  EXPECT_NEAR(lifted.from_reference_max_mm, d, 1e-9);
  EXPECT_NEAR(lifted.max_mm, d, 1e-9);
  EXPECT_GT(lifted.to_reference_mean_mm, 0);
  EXPECT_LE(lifted.to_reference_mean_mm, d + 1e-9);
  // Shorter than one whole cycle: nothing to compare.
  const std::vector<planar::Vec2> one = staircase(0, 1);
  const std::vector<planar::Vec2> short_path(one.begin(), one.begin() + 20);
  EXPECT_FALSE(sim::compare_to_periodic(short_path, ref).available);
  EXPECT_THROW(sim::compare_to_periodic(short_path, {{{0, 0}}, {L, H}}), std::invalid_argument);
}

// The simulated hub paths: one per module, one sample per attitude sample, and at the start
// (body level, released 1 mm above the ground) each hub where the layout puts it, to the
// MJCF's 10 significant digits of metres (below 1e-7 mm here).
TEST(Simulate, HubPathsAreRecordedPerModule) {
  sim::SimRequest req;
  req.stair = {300, 160, 2};
  req.duration_s = 0.5;
  const sim::SimResult r = sim::simulate(pro3_robot(), req);
  ASSERT_EQ(r.hub_path_mm.size(), r.layout.wheel_names.size());
  for (std::size_t i = 0; i < r.hub_path_mm.size(); ++i) {
    ASSERT_EQ(r.hub_path_mm[i].size(), r.attitude.size());
    EXPECT_NEAR(r.hub_path_mm[i][0].x, r.body_x_mm[0] + r.layout.hub_xy_mm[i].x, 1e-7);
    EXPECT_NEAR(r.hub_path_mm[i][0].y, r.layout.initial_hub_height_mm, 1e-7);
  }
}
