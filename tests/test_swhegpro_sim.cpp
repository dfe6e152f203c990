// SWhegPro in MuJoCo (issue 20; docs/paper-notes.md section 18): the model against the exact
// outline and the robot file, the terrains, the gait schedule the legged modes track, power
// and SR, determinism, errors, and the SWheg logs as a consistency comparison.
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "test_support.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/closed_forms.hpp"
#include "wheelleg/models/gait.hpp"
#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/sim/mjcf_export.hpp"
#include "wheelleg/sim/mujoco_load.hpp"
#include "wheelleg/sim/swhegpro_mjcf.hpp"
#include "wheelleg/sim/swhegpro_simulate.hpp"
#include "wheelleg/sim/terrain.hpp"
#include "wheelleg/studies/outlines.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

using wheelleg::test_support::pro_robot;
namespace {

using wheelleg::test_support::expect_input_error;

double total_body_mass(const mjModel* m) {
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  return mass;
}

sim::SwhegproSimResult short_run(sim::ProMode mode, const std::string& terrain, double duration, int modules = 6) {
  sim::SwhegproSimRequest q;
  q.mode = mode;
  q.terrain = sim::parse_terrain(terrain, "--terrain");
  q.duration_s = duration;
  q.modules = modules;
  return sim::simulate_swhegpro(pro_robot(), q);
}

}  // namespace

// Each half-rim is a capsule chain of the exact S-leg outline that `export outline --robot
// swhegpro --rod L` draws: every chain vertex lies on one of its arcs, the deviation stays
// within the chord tolerance, and the chain's reach is the outline's plus the capsule.
TEST(SwhegproMjcf, HalfRimsAreCapsuleChainsOfTheExactOutline) {
  for (sim::ProMode mode : {sim::ProMode::Wheel, sim::ProMode::RHex, sim::ProMode::SWheg}) {
    const sim::SwhegproLayout L = sim::swhegpro_modules(pro_robot(), mode, std::nullopt, 6);
    const Outline o0 = robot_outline(pro_robot(), std::nullopt, L.rod_mm[0]);  // both rods at half-rim 0's length
    const Outline o1 = robot_outline(pro_robot(), std::nullopt, L.rod_mm[1]);
    ASSERT_EQ(o0.arcs.size(), 2u);
    const planar::Arc rim0 = o0.arcs[0].arc, rim1 = o1.arcs[1].arc;
    ASSERT_EQ(L.chain.pieces.size(), 2 * L.rim0_pieces);
    for (std::size_t k = 0; k < L.chain.pieces.size(); ++k) {
      const planar::Arc& a = k < L.rim0_pieces ? rim0 : rim1;
      for (planar::Vec2 v : {L.chain.pieces[k].a, L.chain.pieces[k].b}) EXPECT_LT(planar::distance(v, a), 1e-9) << k;
    }
    const double tol = pro_robot().dynamics->outline_max_chord_deviation_mm;
    EXPECT_GT(L.chain.max_deviation_mm, 0.0);
    EXPECT_LE(L.chain.max_deviation_mm, tol);
    // The chord sagitta bound r (1 - cos(t / 2)) at the arcs' radius, checked by hand.
    const double chord = rim0.sweep_rad / static_cast<double>(L.rim0_pieces);
    EXPECT_NEAR(L.chain.max_deviation_mm, rim0.radius_mm * (1 - std::cos(chord / 2)), 1e-6);
    EXPECT_NEAR(L.chain.max_radius_mm, L.outline_max_radius_mm + L.chain.capsule_radius_mm, tol);
    EXPECT_EQ(L.chain.capsule_radius_mm, pro_robot().dynamics->rim_modules->rim_capsule_radius_mm);
  }
}

// Legged modes open to the table's 130 mm maximum radius unless --rod says otherwise; wheel
// mode is the closed rim; RHex mode opens one half-rim only.
TEST(SwhegproMjcf, OpeningsFollowTheModeAndTheSpecification) {
  const sim::SwhegproLayout w = sim::swhegpro_modules(pro_robot(), sim::ProMode::Wheel, std::nullopt, 6);
  const sim::SwhegproLayout r = sim::swhegpro_modules(pro_robot(), sim::ProMode::RHex, std::nullopt, 6);
  const sim::SwhegproLayout s = sim::swhegpro_modules(pro_robot(), sim::ProMode::SWheg, std::nullopt, 6);
  const double closed = pro_robot().pro->closed_rod_mm;
  EXPECT_EQ(w.rod_mm[0], closed);
  EXPECT_EQ(w.rod_mm[1], closed);
  EXPECT_NEAR(w.opening_rad[0], 0.0, 1e-12);
  EXPECT_NEAR(s.outline_max_radius_mm, pro_robot().specs.max_radius_mm, 1e-6);
  EXPECT_EQ(r.rod_mm[0], s.rod_mm[0]);
  EXPECT_EQ(r.rod_mm[1], closed);
  EXPECT_EQ(s.rod_mm[1], s.rod_mm[0]);
  // q_down turns half-rim 0's farthest point (on the line from the hub through its arc's
  // centre) straight below the hub.
  for (const auto* L : {&r, &s}) {
    const planar::Arc a = robot_outline(pro_robot(), std::nullopt, L->rod_mm[0]).arcs[0].arc;
    const double dir = std::atan2(a.centre.y, a.centre.x);
    ASSERT_TRUE(a.contains_angle(dir));
    const planar::Vec2 down = planar::rotate(a.point_at(dir), -L->leg_down_angle_rad);
    EXPECT_NEAR(down.x, 0.0, 1e-9);
    EXPECT_NEAR(-down.y, L->outline_max_radius_mm, 1e-6);
  }
  // --rod opens to another length inside the stroke.
  const sim::SwhegproLayout wide = sim::swhegpro_modules(pro_robot(), sim::ProMode::SWheg, 125.0, 6);
  EXPECT_GT(wide.outline_max_radius_mm, s.outline_max_radius_mm);
}

// MuJoCo's summed body masses are the table's total (six modules) or the body plus four
// modules, plus any load; hubs at hip_to_hip_mm along x and leg_to_leg_mm across.
TEST(SwhegproMjcf, MassesSumToTheSpecificationAndModulesSitAtTheRobotFilesSpacing) {
  const RobotSpecs& sp = pro_robot().specs;
  for (int modules : {4, 6})
    for (double load : {0.0, 12.0}) {
      sim::SwhegproMjcfRequest req;
      req.modules = modules;
      req.load_kg = load;
      const sim::SwhegproModel model = sim::export_swhegpro_mjcf(pro_robot(), req);
      sim::MjModelPtr m = sim::load_mjcf_string(model.xml);
      const double body = sp.total_mass_kg - sp.drive_motor_count * sp.module_mass_kg;
      EXPECT_NEAR(total_body_mass(m.get()), (modules == 6 ? sp.total_mass_kg : body + modules * sp.module_mass_kg) + load, 1e-9);
      EXPECT_NEAR(model.layout.total_mass_kg, total_body_mass(m.get()), 1e-9);
      EXPECT_EQ(m->nu, modules);
      sim::MjDataPtr d = sim::make_data(m.get());
      mj_forward(m.get(), d.get());
      const std::vector<std::string> names = leg_names(modules);
      EXPECT_EQ(model.layout.module_names, names);
      auto hub = [&](const std::string& name, int axis) { return d->xpos[3 * mj_name2id(m.get(), mjOBJ_BODY, name.c_str()) + axis] * 1e3; };
      EXPECT_NEAR(hub("RF", 0) - hub("RR", 0), (modules / 2 - 1) * sp.hip_to_hip_mm, 1e-9);
      EXPECT_NEAR(hub("LF", 1) - hub("RF", 1), sp.leg_to_leg_mm, 1e-9);
      if (modules == 6) {
        EXPECT_NEAR(hub("LF", 0) - hub("LM", 0), sp.hip_to_hip_mm, 1e-9);
      }
      const double limit = sim::wheel_torque_limit_nm(pro_robot().drive);
      for (int a = 0; a < m->nu; ++a) EXPECT_NEAR(m->actuator_forcerange[2 * a + 1], limit, 1e-8);
      if (load > 0) {
        EXPECT_NEAR(model.layout.payload_height_mm, load / (1600.0 * sp.body_length_mm * sp.body_width_mm * 1e-9), 1e-9);
      }
    }
}

// The six-wheeled SWhegPro3 the paper compares: neighbouring axles at the four-wheeler's
// hip-to-hip distance, the same body mass, two more modules.
TEST(MjcfExport, SixWheeledSwhegpro3) {
  const Robot p3 = io::load_robot("swhegpro3");
  sim::MjcfRequest req;
  req.modules = 6;
  const sim::MjcfModel model = sim::export_mjcf(p3, req);
  sim::MjModelPtr m = sim::load_mjcf_string(model.xml);
  EXPECT_NEAR(total_body_mass(m.get()), p3.specs.total_mass_kg + 2 * p3.specs.module_mass_kg, 1e-9);
  EXPECT_EQ(m->nu, 6);
  EXPECT_DOUBLE_EQ(model.layout.wheelbase_mm, 2 * p3.specs.hip_to_hip_mm);
  EXPECT_NEAR(model.layout.hub_xy_mm[0].x - model.layout.hub_xy_mm[2].x, p3.specs.hip_to_hip_mm, 1e-9);
  req.wheelbase_mm = 600;  // 300 mm between neighbouring axles: the wheels would overlap
  expect_input_error([&] { sim::export_mjcf(p3, req); }, "--wheelbase");
  req = {};
  req.modules = 5;
  expect_input_error([&] { sim::export_mjcf(p3, req); }, "--modules");
}

TEST(Terrain, SpellingsParseAndPrintBack) {
  for (const char* t : {"flat", "grass", "pebbles:7", "uneven:4294967295", "stair:300:120:3", "step:175", "step:17.5"}) {
    const sim::TerrainSpec s = sim::parse_terrain(t, "--terrain");
    EXPECT_EQ(sim::terrain_text(s), t);
  }
  EXPECT_EQ(sim::terrain_text(sim::parse_terrain("uneven", "--terrain")), "uneven:1");
  for (const char* bad : {"", "hills", "flat:1", "uneven:-1", "uneven:4294967296", "uneven:1:2", "stair:300:120", "stair:300:120:0",
                          "stair:300:120:21", "stair:300:1200:3", "stair:0:120:3", "stair:300:120:2.5", "step:", "step:0", "step:nan",
                          "step:inf", "step:0x10", " flat"})
    expect_input_error([&] { sim::parse_terrain(bad, "--terrain"); }, "--terrain");
}

// Heights of a seeded field: the same for a seed on every call, different for another seed,
// inside [0, max), and uniform (mean max/2, RMS about the mean max/sqrt(12)).
TEST(Terrain, FieldHeightsAreSeededUniformAndBounded) {
  const auto a = sim::field_heights_mm(1, 20000, 40), b = sim::field_heights_mm(1, 20000, 40), c = sim::field_heights_mm(2, 20000, 40);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double mean = 0, var = 0;
  for (double h : a) {
    EXPECT_GE(h, 0.0);
    EXPECT_LT(h, 40.0);
    mean += h;
  }
  mean /= static_cast<double>(a.size());
  for (double h : a) var += (h - mean) * (h - mean);
  const double rms = std::sqrt(var / static_cast<double>(a.size()));
  // Standard errors for 20000 uniform draws: 0.08 mm for the mean, 0.06 mm for the RMS.
  EXPECT_NEAR(mean, 20.0, 0.5);
  EXPECT_NEAR(rms, 40.0 / std::sqrt(12.0), 0.5);
  // The first draw of std::mt19937_64(1) is fixed by the standard (so are the heights).
  EXPECT_NEAR(a[0], static_cast<double>(std::mt19937_64(1)() >> 11) * 0x1.0p-53 * 40.0, 0);
}

TEST(Terrain, ScenesHoldWhatTheSpecAsks) {
  sim::SwhegproMjcfRequest req;
  req.terrain = sim::parse_terrain("uneven:3", "--terrain");
  const sim::SwhegproModel u = sim::export_swhegpro_mjcf(pro_robot(), req);
  const RoughField& f = pro_robot().dynamics->terrains->uneven;
  const sim::TerrainLayout& T = u.layout.terrain;
  const std::size_t nx = static_cast<std::size_t>(std::ceil(f.length_mm / f.cell_mm)) + 1, ny = static_cast<std::size_t>(std::ceil(f.width_mm / f.cell_mm)) + 1;
  EXPECT_EQ(T.cells, nx * ny);
  EXPECT_LE(T.highest_mm, f.height_max_mm);
  EXPECT_NEAR(T.field_x1_mm - T.field_x0_mm, f.length_mm, 1e-9);
  EXPECT_NEAR(u.layout.initial_body_z_mm, T.highest_mm + 1.0 + u.layout.chain.lowest_point_mm, 1e-6);
  ASSERT_EQ(u.files.size(), 1u);
  sim::MjModelPtr m = sim::load_mjcf_string(u.xml, u.files);
  ASSERT_EQ(m->nhfield, 1);
  EXPECT_EQ(static_cast<std::size_t>(m->hfield_nrow[0]), ny);
  EXPECT_EQ(static_cast<std::size_t>(m->hfield_ncol[0]), nx);
  // The surface MuJoCo builds passes through every grid point at the generated height: probe
  // a few by rays from above (point k = i ny + j, i along x, j across).
  const std::vector<double> h = sim::field_heights_mm(3, nx * ny, f.height_max_mm);
  sim::MjDataPtr d = sim::make_data(m.get());
  mj_forward(m.get(), d.get());
  const int field = mj_name2id(m.get(), mjOBJ_GEOM, "field");
  const mjtByte groups[6] = {1, 1, 1, 1, 1, 1};
  for (std::size_t i : {std::size_t{3}, std::size_t{10}, nx - 4})
    for (std::size_t j : {std::size_t{1}, ny / 2, ny - 2}) {
      const double px = T.field_x0_mm + static_cast<double>(i) * f.cell_mm, py = -0.5 * f.width_mm + static_cast<double>(j) * f.cell_mm;
      const mjtNum from[3] = {px * 1e-3, py * 1e-3, 1.0}, dir[3] = {0, 0, -1};
      int hit = -1;
      const mjtNum dist = mj_ray(m.get(), d.get(), from, dir, groups, 1, mj_name2id(m.get(), mjOBJ_BODY, "body"), &hit);
      if (hit != field) continue;  // a module above this point
      EXPECT_NEAR((1.0 - dist) * 1e3, h[i * ny + j], 1e-3) << i << "," << j;  // float elevations: micrometres
    }
  req.terrain = sim::parse_terrain("stair:300:120:3", "--terrain");
  const sim::SwhegproModel s = sim::export_swhegpro_mjcf(pro_robot(), req);
  ASSERT_EQ(s.layout.terrain.riser_x_mm.size(), 3u);
  EXPECT_NEAR(s.layout.terrain.riser_x_mm[1] - s.layout.terrain.riser_x_mm[0], 300.0, 1e-9);
  EXPECT_NEAR(s.layout.terrain.riser_x_mm[0], s.layout.front_x_mm + pro_robot().dynamics->approach_gap_mm, 1e-9);
  EXPECT_NEAR(s.layout.terrain.slope_rad, std::atan2(120.0, 300.0), 1e-12);
  req.terrain = sim::parse_terrain("grass", "--terrain");
  sim::MjModelPtr g = sim::load_mjcf_string(sim::export_swhegpro_mjcf(pro_robot(), req).xml);
  const int ground = mj_name2id(g.get(), mjOBJ_GEOM, "ground");
  EXPECT_EQ(g->geom_condim[ground], 6);
  EXPECT_NEAR(g->geom_friction[3 * ground], pro_robot().dynamics->terrains->grass_friction_coefficient, 1e-12);
  EXPECT_NEAR(g->geom_friction[3 * ground + 2], pro_robot().dynamics->terrains->grass_rolling_resistance_mm * 1e-3, 1e-12);
}

// The legged modes track exactly the schedule `wheelleg gait` tabulates: the run's clock and
// phases are make_gait_schedule's for the clock the robot file and the speed give, and the
// PD servo keeps each module within a few degrees of it.
TEST(SwhegproSim, LeggedModesTrackTheGaitSchedule) {
  const sim::SwhegproSimResult r = short_run(sim::ProMode::SWheg, "flat", 2.5);
  ASSERT_TRUE(r.schedule);
  const RimModuleDynamics& rm = *pro_robot().dynamics->rim_modules;
  LegClock c;
  c.mode = LegMode::SWheg;
  c.theta_s_rad = rm.swheg_clock.theta_s_rad;
  c.theta_f_rad = rm.swheg_clock.theta_f_rad;
  c.stance_s = r.layout.rolling_radius_mm * 1e-3 * (c.theta_f_rad - c.theta_s_rad) / r.speed_cmd_m_s;
  c.period_s = c.stance_s / rm.swheg_clock.duty_factor;
  const GaitSchedule g = make_gait_schedule("tripod", c, 6);
  EXPECT_EQ(r.schedule->phase_cycles, g.phase_cycles);
  EXPECT_NEAR(r.schedule->clock.period_s, g.clock.period_s, 1e-12);
  EXPECT_NEAR(r.schedule->clock.stance_s, g.clock.stance_s, 1e-12);
  for (double t : {0.0, 0.37, 1.11}) EXPECT_EQ(r.schedule->angle_rad(2, t), g.angle_rad(2, t));
  for (std::size_t k = 0; k < r.motors.size(); ++k) {
    const auto& m = r.motors[k];
    EXPECT_LT(rad_to_deg(m.rms_tracking_error_rad), 3.0) << m.name;
    // Each module turned as far as its clock (pi per period in SWheg mode), to a few degrees.
    EXPECT_NEAR(m.turned_rad, g.angle_rad(k, r.time_s) - g.angle_rad(k, 0.0), deg_to_rad(5.0)) << m.name;
  }
  EXPECT_EQ(r.mujoco_warnings, 0);
}

// Wheel mode on flat ground rolls at the differential drive's speed: the body's mean speed is
// the commanded one within 3 % (the rims' 2 mm gaps and the soft contact's sink shorten the
// rolling radius by about 1 %).
TEST(SwhegproSim, WheelModeRollsAtTheDifferentialDriveSpeed) {
  const sim::SwhegproSimResult r = short_run(sim::ProMode::Wheel, "flat", 3.0);
  const DriveCommand c = differential_drive(r.speed_cmd_m_s, 0, pro_robot().specs.leg_to_leg_mm * 1e-3, r.layout.rolling_radius_mm * 1e-3,
                                            pro_robot().drive.reduction_ratio, pro_robot().drive.belt_ratio);
  EXPECT_DOUBLE_EQ(r.wheel_speed_cmd_rad_s, c.left_wheel_rad_s);
  EXPECT_NEAR(r.mean_speed_m_s, r.speed_cmd_m_s, 0.03 * r.speed_cmd_m_s);
  EXPECT_EQ(r.status, "duration_reached");
}

// SR is the paper's P / (M g v) of the summary's own power, mass and speed (two formulations
// of one number), and the positive power is at least the net one for every motor.
TEST(SwhegproSim, SpecificResistanceIsThePapersFormulaOfTheMechanicalPower) {
  const sim::SwhegproSimResult r = short_run(sim::ProMode::RHex, "flat", 2.5);
  ASSERT_TRUE(r.specific_resistance);
  EXPECT_NEAR(*r.specific_resistance, specific_resistance(r.mean_power_w, r.layout.total_mass_kg, r.mean_speed_m_s), 1e-12);
  EXPECT_NEAR(*r.specific_resistance, r.mean_power_w / (r.layout.total_mass_kg * kGravity_m_s2 * r.mean_speed_m_s), 1e-12);
  double sum = 0;
  for (const auto& m : r.motors) {
    EXPECT_GE(m.mean_power_w, m.mean_net_power_w - 1e-12) << m.name;
    EXPECT_GE(m.mean_power_w, 0.0);
    sum += m.mean_power_w;
  }
  EXPECT_NEAR(sum, r.mean_power_w, 1e-9);
}

TEST(SwhegproSim, TwoRunsAreByteIdenticalAndSeedsMatter) {
  auto run = [](const std::string& terrain) {
    const sim::SwhegproSimResult r = short_run(sim::ProMode::RHex, terrain, 1.5);
    return io::dump_json(sim::swhegpro_summary_json(pro_robot(), r)) + io::attitude_log_csv(r.attitude);
  };
  EXPECT_EQ(run("uneven:5"), run("uneven:5"));
  EXPECT_NE(run("uneven:5"), run("uneven:6"));
}

// Progress counts simulated samples up to the total and never changes the result.
TEST(SwhegproSim, ProgressCountsSamplesAndChangesNothing) {
  sim::SwhegproSimRequest q;
  q.duration_s = 1.0;
  std::size_t last = 0, total = 0, calls = 0;
  q.progress = [&](std::size_t done, std::size_t t, const std::string&) {
    EXPECT_GE(done, last);
    EXPECT_LE(done, t);
    last = done, total = t, ++calls;
  };
  const sim::SwhegproSimResult a = sim::simulate_swhegpro(pro_robot(), q);
  q.progress = nullptr;
  const sim::SwhegproSimResult b = sim::simulate_swhegpro(pro_robot(), q);
  EXPECT_EQ(last, total);
  EXPECT_GT(calls, 50u);
  EXPECT_EQ(io::dump_json(sim::swhegpro_summary_json(pro_robot(), a)), io::dump_json(sim::swhegpro_summary_json(pro_robot(), b)));
}

TEST(SwhegproSim, ErrorsNameTheFlag) {
  auto req = [] { return sim::SwhegproSimRequest{}; };
  auto q = req();
  q.speed_m_s = 0;
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--speed");
  q = req();
  q.mode = sim::ProMode::RHex;
  q.speed_m_s = 1.5;  // the clock's flight phase would outrun the motors
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--speed");
  q = req();
  q.duration_s = sim::kProMaxDuration_s + 1;
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--duration");
  // Physical lower bounds (issue 24): one attitude sample, and a speed the stall rule can tell
  // from a stall (20 mm per 3 s in the robot file).
  q = req();
  q.duration_s = 0.5 * sim::kMinDuration_s;
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--duration");
  EXPECT_NEAR(sim::min_pro_speed_m_s(pro_robot()), 0.020 / 3.0, 1e-12);
  q = req();
  q.speed_m_s = 0.99 * sim::min_pro_speed_m_s(pro_robot());
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "stall");
  q = req();
  q.terrain = sim::parse_terrain("uneven", "--terrain");
  q.duration_s = 40;  // off the end of the 3 m field
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--duration");
  q = req();
  q.load_kg = -1;
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--load-kg");
  q = req();
  q.modules = 5;
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--modules");
  q = req();
  q.rod_mm = 140;
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--rod");
  q = req();
  q.mode = sim::ProMode::Wheel;
  q.rod_mm = 120;
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--rod");
  q = req();
  q.gait = "gallop";
  expect_input_error([&] { sim::simulate_swhegpro(pro_robot(), q); }, "--gait");
  expect_input_error([&] { sim::simulate_swhegpro(io::load_robot("swhegpro3"), {}); }, "--robot");
}

// Consistency comparison, not a paper claim (../shared/data/swheg-logs: the predecessor
// SWheg's simulated hexapod on flat ground): the modes rank the same way in its logs and in
// our model. Numbers in docs/paper-notes.md section 18.
TEST(SwhegproSim, ModesRankAsInThePredecessorsSimulatedLogs) {
  const std::filesystem::path dir = std::filesystem::path(WHEELLEG_SHARED_DIR) / "data" / "swheg-logs";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no SWheg logs at " << dir;
  auto logged = [&](const char* name) {
    const io::AttitudeLog log = io::read_attitude_log((dir / name).string());
    const std::vector<double> J = cost_series_rad(log.samples, YawReference::LinearTrend);
    double s = 0;
    for (double j : J) s += j;
    return s / static_cast<double>(J.size());
  };
  const double log_rhex = logged("sim-RhexTripod.csv"), log_swheg = logged("sim-SWhegTripod.csv"), log_wheel = logged("sim-Wheel.csv");
  auto ours = [](sim::ProMode m) {
    const sim::SwhegproSimResult r = short_run(m, "flat", 2.5);
    const std::vector<AttitudeSample> w(r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_from),
                                        r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_to));
    const std::vector<double> J = cost_series_rad(w, YawReference::LinearTrend);
    double s = 0;
    for (double j : J) s += j;
    return s / static_cast<double>(J.size());
  };
  const double rhex = ours(sim::ProMode::RHex), swheg = ours(sim::ProMode::SWheg), wheel = ours(sim::ProMode::Wheel);
  // The same order in both: RHex mode roughest, then wheel mode, SWheg mode steadiest.
  EXPECT_GT(log_rhex, log_wheel);
  EXPECT_GT(log_wheel, log_swheg);
  EXPECT_GT(rhex, wheel);
  EXPECT_GT(wheel, swheg);
}

TEST(Gait, SymmetricAndFourModuleSchedules) {
  const auto sym = wave_gait_phases(*named_wave_gait("symmetric"), 6);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(sym[k], sym[k + 3]) << "left and right in phase";
  EXPECT_EQ(sym[0], sym[2]);
  EXPECT_EQ(sym[1], 0.5);
  const auto trot = wave_gait_phases(*named_wave_gait("tripod"), 4);  // RF RR LF LR
  EXPECT_EQ(trot, (std::vector<double>{0.0, 0.5, 0.5, 0.0}));
  EXPECT_EQ(leg_names(4), (std::vector<std::string>{"RF", "RR", "LF", "LR"}));
  EXPECT_THROW(leg_names(5), std::invalid_argument);
  // The six-module tables are the paper's (Gait.PaperTable) through the vector form too.
  const auto tri = wave_gait_phases(*named_wave_gait("tripod"));
  const auto tri6 = wave_gait_phases(*named_wave_gait("tripod"), 6);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(tri[k], tri6[k]);
}
