// The friction contact model of the climb (docs/paper-notes.md §15): hand-worked force
// balances, kinematics against finite differences, each contact transition on a real stair,
// direct force checks at sampled instants, the rigid model against today's reference output,
// and the steady-state rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "test_support.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/sha256.hpp"
#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/models/climb/motion.hpp"
#include "wheelleg/models/climb/steady.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/climb_table.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;
using planar::Vec2;

using wheelleg::test_support::pro3_robot;
using wheelleg::test_support::pro3_chain_robot;
namespace {
climb::Scene::Frame frame(Vec2 point, Vec2 normal) {
  return {point, normal, {normal.y, -normal.x}};
}
ClimbResult friction_climb(double L, double H, double x, std::optional<double> mu = std::nullopt,
                           const Robot& r = pro3_chain_robot()) {
  return climb_at(r, L, H, x, ContactModel::Friction, mu);
}
double deg(double d) { return deg_to_rad(d); }
}  // namespace

// ---------------------------------------------------------------- the force balance, by hand

TEST(ClimbContact, TreadContactNeedsNoFrictionAndLiftsByItsLever) {
  // A contact 100 mm ahead of and 150 mm below the hub on a tread: F = (0, W), no push.
  const climb::LoadCase lc{"front", 40.0, 20.0};
  const auto b = climb::stick_balance({0, 0}, frame({100, -150}, {0, 1}), 0.6, lc);
  ASSERT_TRUE(b.admissible);
  EXPECT_DOUBLE_EQ(b.push_n, 0.0);
  EXPECT_DOUBLE_EQ(b.friction_ratio, 0.0);
  EXPECT_DOUBLE_EQ(b.normal_n[0], 40.0);
  EXPECT_NEAR(b.torque_nmm, 100.0 * 40.0, 1e-9);  // tau = W (c_x - h_x)
}

TEST(ClimbContact, NosingTiltedBeyondTheConeNeedsAPush) {
  // Normal tilted 40 deg back from vertical: alone, F = (0, W) needs tan 40 / 0.6 = 1.398.
  // The least push that reaches the cone edge: P = W tan(40 deg - atan 0.6) = 6.3635 N.
  const double beta = deg(40), mu = 0.6, W = 40.0;
  const Vec2 n{-std::sin(beta), std::cos(beta)};
  const climb::LoadCase lc{"front", W, 20.0};
  const auto b = climb::stick_balance({0, 0}, frame({100, -150}, n), mu, lc);
  ASSERT_TRUE(b.admissible);
  const double P = W * std::tan(beta - std::atan(mu));
  EXPECT_NEAR(b.push_n, P, 1e-9);
  EXPECT_NEAR(P, 6.3613, 1e-4);
  EXPECT_NEAR(b.friction_ratio, 1.0, 1e-12);
  // The least reachable ratio is at the push limit (W tan 40 = 33.6 N would zero it):
  // F = (-20, 40): F.n = 20 sin 40 + 40 cos 40, F.t = -20 cos 40 + 40 sin 40.
  const double fn = 20 * std::sin(beta) + W * std::cos(beta), ft = -20 * std::cos(beta) + W * std::sin(beta);
  EXPECT_NEAR(b.needed_ratio, ft / (mu * fn), 1e-12);
  EXPECT_NEAR(b.needed_ratio, 0.3981, 1e-4);
  // F = (-P, W): tau = 100 W - (-150)(-P) = 4000 - 150 P.
  EXPECT_NEAR(b.torque_nmm, 100.0 * W - 150.0 * P, 1e-9);
  // Without the push (limit 0) it cannot stick: the ratio it would need is tan 40 / mu.
  const auto c = climb::stick_balance({0, 0}, frame({100, -150}, n), mu, {"front", W, 0.0});
  EXPECT_FALSE(c.admissible);
  EXPECT_NEAR(c.needed_ratio, std::tan(beta) / mu, 1e-12);
}

TEST(ClimbContact, RiserFaceAloneCannotCarryTheWheel) {
  // F = (-P, W) on a vertical face: F.n = P, F.t = W; sticking needs P >= W / mu, but the
  // body pushes at most mu W_other: W <= mu^2 W_other, false for mu < 1 and equal shares.
  const auto b = climb::stick_balance({0, 0}, frame({150, -50}, {-1, 0}), 0.6, {"front", 40.0, 24.0});
  EXPECT_FALSE(b.admissible);
  EXPECT_NEAR(b.needed_ratio, 40.0 / (0.6 * 24.0), 1e-12);
  // With mu = 1.2 and a push limit of 1.2 * 40 N it holds: P = W / mu = 33.33 N.
  const auto h = climb::stick_balance({0, 0}, frame({150, -50}, {-1, 0}), 1.2, {"front", 40.0, 48.0});
  ASSERT_TRUE(h.admissible);
  EXPECT_NEAR(h.push_n, 40.0 / 1.2, 1e-9);
}

TEST(ClimbContact, DoubleSlideIntoTheRiserFootByHand) {
  // Arc on the tread slipping backwards (friction forwards), tip on the riser sliding down
  // (friction upwards), no push: 0.6 N1 - N2 = 0, N1 + 0.6 N2 = W.
  const double mu = 0.6, W = 40.0;
  const auto tread = frame({-50, -200}, {0, 1});
  const auto riser = frame({150, -60}, {-1, 0});
  const auto b = climb::slide_balance({0, 0}, tread, -1.0, riser, -1.0, mu, {"front", W, 20.0});
  ASSERT_TRUE(b.admissible);
  EXPECT_NEAR(b.push_n, 0.0, 1e-12);
  const double N1 = W / (1 + mu * mu), N2 = mu * N1;
  EXPECT_NEAR(b.normal_n[0], N1, 1e-9);
  EXPECT_NEAR(b.normal_n[1], N2, 1e-9);
  // tau = cross(c1, F1) + cross(c2, F2), F1 = N1 (mu, 1), F2 = N2 (-1, mu).
  const double tau = (-50 * N1 - (-200) * mu * N1) + (150 * mu * N2 - (-60) * (-N2));
  EXPECT_NEAR(b.torque_nmm, tau, 1e-9);
  EXPECT_DOUBLE_EQ(b.friction_ratio, 1.0);
}

TEST(ClimbContact, LoadsFromTheRobotFileByHand) {
  const double S = std::atan2(160.0, 300.0);
  const climb::WheelLoads L = climb::pro3_wheel_loads(pro3_robot(), S, 510.0);
  const double sprung = 17.65 - 4 * 1.15, shift = 85.0 * std::tan(S) / 510.0;
  const double wf = (sprung * (0.5 - shift) / 2 + 1.15) * 9.81, wr = (sprung * (0.5 + shift) / 2 + 1.15) * 9.81;
  ASSERT_EQ(L.cases.size(), 2u);
  EXPECT_NEAR(L.cases[0].weight_n, wf, 1e-9);
  EXPECT_NEAR(L.cases[1].weight_n, wr, 1e-9);
  EXPECT_NEAR(wf, 37.60, 0.01);
  EXPECT_NEAR(wr, 48.98, 0.01);
  EXPECT_NEAR(L.cases[0].push_limit_n, 0.6 * wr, 1e-9);  // the other axle's traction
  EXPECT_NEAR(L.cases[1].push_limit_n, 0.6 * wf, 1e-9);
  EXPECT_NEAR(L.torque_limit_nmm, 0.01562 * 20 * 39 * 1 * 0.9 * 1000, 1e-6);
  EXPECT_DOUBLE_EQ(L.mu, 0.6);
  EXPECT_DOUBLE_EQ(climb::pro3_wheel_loads(pro3_robot(), S, 510.0, 0.8).mu, 0.8);
}

// ---------------------------------------------------------------- kinematics vs finite differences

TEST(ClimbContact, DoubleSlideVelocityMatchesTheClosedFormHubByFiniteDifferences) {
  // A tip on a riser face and an arc on a tread, solved in closed form at each angle.
  const Pro3Wheel w = make_pro3_wheel(*pro3_chain_robot().pro3, 45.0);
  StairProfile st;
  st.tread_mm = 300, st.riser_mm = 120, st.steps = 3, st.approach_mm = 500, st.landing_mm = 800;
  const climb::Scene scene{climb::wheel_features(w), build_stair(st)};
  // Place the wheel: arc 1 tangent to tread 1 (segment 2), tip of spoke 1 on riser 2 (segment 3).
  const climb::ContactPair arc{climb::PairKind::CircleLine, 1, 2, 1};
  const climb::ContactPair tip{climb::PairKind::VertexLine, 3, 3, 1};  // vertex 3 = spoke 1's tip
  ASSERT_EQ(scene.wheel_part(tip), WheelPart::Tip);
  const std::array<SlideConstraint, 2> c{slide_constraint(scene, arc), slide_constraint(scene, tip)};
  int checked = 0;
  for (double theta = -3.0; theta < 3.0; theta += 0.05) {
    Vec2 h, hp, hm;
    if (!solve_slide_hub(c, theta, 1, h) || !solve_slide_hub(c, theta + 1e-6, 1, hp) ||
        !solve_slide_hub(c, theta - 1e-6, 1, hm))
      continue;
    // The wheel turns clockwise: d/dphi = -d/dtheta.
    const Vec2 fd = (-0.5e6) * (hp - hm);
    const climb::WheelPose pose{h, theta};
    Vec2 v;
    ASSERT_TRUE(climb::double_slide_velocity(h, scene.frame(pose, arc), scene.frame(pose, tip), v));
    EXPECT_NEAR(v.x, fd.x, 1e-5 * (1 + std::fabs(fd.x)));
    EXPECT_NEAR(v.y, fd.y, 1e-5 * (1 + std::fabs(fd.y)));
    // Both gaps stay closed along the closed-form path.
    EXPECT_NEAR(scene.gap(pose, arc), 0.0, 1e-9);
    EXPECT_NEAR(scene.gap(pose, tip), 0.0, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(ClimbContact, StickVelocityIsTheRotationAboutTheContact) {
  const Vec2 hub{10, 200}, c{60, 0};
  const Vec2 v = climb::stick_velocity(hub, c);
  // The contact point's own velocity is zero, and the hub moves perpendicular to c - hub.
  const Vec2 u = climb::point_velocity(hub, v, c);
  EXPECT_NEAR(planar::norm(u), 0.0, 1e-12);
  EXPECT_NEAR(planar::dot(v, c - hub), 0.0, 1e-9);
  EXPECT_GT(v.x, 0);  // clockwise about a point below: forward
}

// ---------------------------------------------------------------- transitions on real stairs

namespace {
bool has_phase(const ClimbResult& c, MotionKind m, const std::string& kind) {
  for (const auto& p : c.phases)
    if (p.motion == m && (kind.empty() || p.contact.kind() == kind || p.contact2.kind() == kind)) return true;
  return false;
}
}  // namespace

TEST(ClimbContact, TreadToNosingOnATypicalStair) {
  // 300 x 160 fully opened: the arc rolls on a tread, then hooks the next nosing.
  const ClimbResult c = friction_climb(300, 160, 50);
  ASSERT_EQ(c.verdict(), "ok") << c.reason;
  bool seen = false;
  for (std::size_t i = 1; i < c.phases.size(); ++i)
    seen = seen || (c.phases[i - 1].contact.stair_part == StairPart::Tread &&
                    c.phases[i].contact.kind() == "arc_on_nosing");
  EXPECT_TRUE(seen);
  EXPECT_EQ(c.riser_contacts, 0);
  EXPECT_DOUBLE_EQ(c.slip_mm, 0.0);
}

TEST(ClimbContact, RiserSlipIntoTheFootOnC1) {
  // C1 at the paper's T_Aim extension: the tip meets the riser face, slides down it with the
  // arc skidding on the tread, then pivots in the riser's foot.
  const ClimbResult c = friction_climb(300, 120, 41.73);
  ASSERT_EQ(c.verdict(), "ok") << c.reason;
  EXPECT_GT(c.riser_contacts, 0);
  EXPECT_GT(c.slip_mm, 10.0);
  EXPECT_DOUBLE_EQ(c.max_friction_ratio, 1.0);  // a sliding contact uses all its friction
  EXPECT_TRUE(has_phase(c, MotionKind::DoubleSlide, "tip_on_riser"));
  EXPECT_DOUBLE_EQ(c.riser_clearance_mm, 0.0);
  // The same stair under the rigid rule jams on that riser face.
  StairProfile st;
  st.tread_mm = 300, st.riser_mm = 120, st.steps = 12;
  const ClimbResult r = simulate_climb(make_pro3_wheel(*pro3_chain_robot().pro3, 41.73), st);
  EXPECT_EQ(r.status, "cannot_climb");
  EXPECT_EQ(r.jam, "riser_face");
}

TEST(ClimbContact, NosingToRiserStickWithHighFriction) {
  // With mu = 1.2 a riser face can hold the wheel (W <= mu^2 W_other): the wheel pivots on a
  // point of the riser face.
  const ClimbResult c = friction_climb(300, 120, 41.73, 1.2);
  EXPECT_TRUE(has_phase(c, MotionKind::Pivot, "tip_on_riser") || has_phase(c, MotionKind::Roll, "arc_on_riser"))
      << c.verdict() << " " << c.reason;
}

TEST(ClimbContact, JamByTorque) {
  // The same climb with a motor a fifth as strong stops on the torque limit, and says where.
  ClimbOptions o = pro3_climb_options(pro3_robot(), 300, 160);
  o.loads.torque_limit_nmm = 0.2 * o.loads.torque_limit_nmm;
  StairProfile st;
  st.tread_mm = 300, st.riser_mm = 160, st.steps = 8;
  const ClimbResult c = simulate_climb(make_pro3_wheel(*pro3_robot().pro3, 50), st, o);
  ASSERT_EQ(c.status, "cannot_climb");
  EXPECT_EQ(c.jam, "torque");
  EXPECT_NE(c.reason.find("motor limit"), std::string::npos) << c.reason;
  EXPECT_GT(c.where_x_mm, -1e3);
}

TEST(ClimbContact, EveryCannotClimbNamesReasonAndPlace) {
  for (auto [L, H, x] : {std::tuple{340.0, 165.0, 50.0}, std::tuple{300.0, 80.0, 31.876}, std::tuple{300.0, 450.0, 50.0}}) {
    const ClimbResult c = friction_climb(L, H, x);
    if (c.status != "cannot_climb") continue;
    EXPECT_FALSE(c.reason.empty());
    EXPECT_FALSE(c.jam.empty());
    EXPECT_NE(c.reason.find("step"), std::string::npos) << c.reason;
  }
}

// ---------------------------------------------------------------- direct force checks

TEST(ClimbContact, StickAndSlipAgreeWithADirectForceCheck) {
  // At sampled instants of every phase: a sticking contact's force F = (-P, W) lies in its
  // friction cone for some |P| <= P_max (a brute-force scan of P); a double slide's normal
  // forces, solved here with Eigen for the push the model chose, are >= 0, and its slip
  // directions agree with the contact points' motion between two instants.
  for (auto [L, H, x] : {std::tuple{300.0, 120.0, 41.73}, std::tuple{300.0, 160.0, 50.0}, std::tuple{260.0, 165.0, 50.0}}) {
    const ClimbResult c = friction_climb(L, H, x);
    const climb::Scene scene{climb::wheel_features(c.wheel), build_stair(c.stair)};
    int sticks = 0, slides = 0;
    for (const auto& ph : c.phases) {
      if (ph.motion == MotionKind::Drop) continue;
      for (int i = 1; i < 4; ++i) {
        const double d = (ph.phi_end_rad - ph.phi_start_rad) * i / 4.0;
        const PhasePose p = pose_at(ph, d);
        const climb::WheelPose wp{p.hub, p.theta_rad};
        if (ph.motion != MotionKind::DoubleSlide) {
          const auto f = scene.frame(wp, ph.pair);
          for (const auto& lc : c.loads.cases) {
            bool ok = false;
            for (int k = -2000; k <= 2000 && !ok; ++k) {
              const double P = lc.push_limit_n * k / 2000.0;
              const Vec2 F{-P, lc.weight_n};
              const double fn = planar::dot(F, f.normal), ft = planar::dot(F, f.tangent);
              ok = fn > 0 && std::fabs(ft) <= c.loads.mu * fn * (1 + 1e-3) + 1e-9;
            }
            EXPECT_TRUE(ok) << L << "x" << H << " " << ph.contact.kind() << " at " << rad_to_deg(ph.phi_start_rad + d);
          }
          ++sticks;
        } else {
          const auto fa = scene.frame(wp, ph.pair), fb = scene.frame(wp, ph.pair2);
          const Vec2 ga = fa.normal - (ph.slip_sign[0] * c.loads.mu) * fa.tangent;
          const Vec2 gb = fb.normal - (ph.slip_sign[1] * c.loads.mu) * fb.tangent;
          for (const auto& lc : c.loads.cases) {
            const auto b = climb::slide_balance(p.hub, fa, ph.slip_sign[0], fb, ph.slip_sign[1], c.loads.mu, lc);
            Eigen::Matrix2d A;
            A << ga.x, gb.x, ga.y, gb.y;
            const Eigen::Vector2d N = A.colPivHouseholderQr().solve(Eigen::Vector2d(-b.push_n, lc.weight_n));
            EXPECT_GE(N(0), -1e-6);
            EXPECT_GE(N(1), -1e-6);
          }
          // Slip direction: the stair-side contact point moves against the material slip.
          const PhasePose q = pose_at(ph, d + 1e-5);
          const climb::WheelPose wq{q.hub, q.theta_rad};
          const Vec2 v = (1.0 / 1e-5) * (q.hub - p.hub);
          for (int k = 0; k < 2; ++k) {
            const auto& pr = k == 0 ? ph.pair : ph.pair2;
            const auto f0 = scene.frame(wp, pr);
            const double s = planar::dot(f0.tangent, climb::point_velocity(p.hub, v, f0.point));
            EXPECT_GT(s * ph.slip_sign[static_cast<std::size_t>(k)], -1e-6);
            (void)wq;
          }
          ++slides;
        }
      }
    }
    EXPECT_GT(sticks, 0);
    if (H == 120.0) {
      EXPECT_GT(slides, 0);
    }
  }
}

// ---------------------------------------------------------------- rigid model = today's results

TEST(ClimbContact, RigidModelReproducesTheReferenceTrajectoriesExactly) {
  // SHA-256 of `wheelleg climb --csv` (48 steps, the no-slip rule) before the friction model
  // was added, for stairs across the map and four extensions on C1, under the chain reading
  // those climbs were made with (unchanged by issue 18's general climb features).
  struct Ref {
    double L, H, x;
    const char* sha;
  };
  const Ref refs[] = {
      {240, 135, 50, "20e00551384fcab5b289eac2378a1d81cda340a85a2b357f91531b73935d4984"},
      {260, 165, 50, "b327ad39340b3e6bc1d86160e7869a66dbc7c00779ee17fdb334cbdba5d65c21"},
      {280, 170, 50, "a4ebdf02579d8d8d0a8f8bad741b392bf88e63c311d2f526486383e9c83fa89b"},
      {300, 120, 50, "1b1d2afaa8aeb5fc28ba53a4357844539d4d2246d2eb53610ef6d682696fb28d"},
      {300, 150, 50, "98f9a84bf651e3e76e56f2c2e305cefd2a4cd73f872c0d8524954c7526dfb0b0"},
      {300, 160, 50, "61e9d698aecfc5a86c4267a290de025f74df634d3a92478bddd9393b580b95d8"},
      {300, 80, 50, "e9ce528e81712843555268f217dc9b393b2525ddc02db6ce89f79732c0ab3385"},
      {310, 150, 50, "4aab53a780e605da47ce4f4e9af12a13ae0ee130684cf8d1c1d3b5004f8e9920"},
      {320, 140, 50, "ffb9fa6364938f09a41708cd2804a1c842c08e667a9e525bb6895b75f1aed054"},
      {340, 165, 50, "4f051598c8c5b355f087cbb0a6bd75725bfebb1a551e87451765640337fe03c8"},
      {450, 80, 50, "2953c5f06a38dc55485e6c9c6be1d7d58b3eaaca984a29a7522283761e45bd32"},
      {300, 120, 10, "53f125e5803d033235d8c84a1a18a1e81da1d8a69b96f4226f8dbf68d309e83b"},
      {300, 120, 30, "22d4d605f8a4253fc4b30a8cffe2f818e8255c31b27f948678c011277ae1cbdb"},
      {300, 120, 31.88, "ccb2096fc8e99bc72f3d47b5b567e7a2c5bf41642f7d9dbe2c5f6162753fcc20"},
      {300, 120, 41.73, "0b15befbbbfb360c657b058be4dd770052b01fbf211d58a9dfa1b8f7f722c924"},
  };
  for (const Ref& r : refs) {
    StairProfile st;
    st.tread_mm = r.L, st.riser_mm = r.H, st.steps = 48;
    ClimbOptions o;
    o.contact = ContactModel::Rigid;
    const ClimbResult c = simulate_climb(make_pro3_wheel(*pro3_chain_robot().pro3, r.x), st, o);
    EXPECT_EQ(io::sha256_hex(climb_csv(c, std::nullopt)), r.sha) << r.L << " x " << r.H << " at " << r.x;
  }
}

// ---------------------------------------------------------------- steady state

TEST(ClimbContact, SteadyStateIsJudgedPhysicallyAndSimulatedUntilReached) {
  // 310 x 150 used to end "no_steady_state" with 3e-6 mm of drift at step 48, and 320 x 140
  // needed 67 steps: with the 1 um tolerance and simulation until steady both settle.
  for (auto [L, H] : {std::pair{310.0, 150.0}, std::pair{320.0, 140.0}}) {
    for (ContactModel m : {ContactModel::Rigid, ContactModel::Friction}) {
      StairProfile st;
      st.tread_mm = L, st.riser_mm = H, st.steps = kClimbStepCap;
      const ClimbResult c = simulate_climb(make_pro3_wheel(*pro3_chain_robot().pro3, 50), st,
                                           pro3_climb_options(pro3_chain_robot(), L, H, m));
      EXPECT_EQ(c.verdict(), "ok") << L << "x" << H << " " << to_string(m) << " drift " << c.drift_mm;
      EXPECT_LE(c.steady_residual_mm, kSteadyTolerance_mm);
      EXPECT_LT(c.steps_simulated, kClimbStepCap);
      // Stopped early: the hub is far from the landing.
      EXPECT_LT(c.samples.back().hub.x, (kClimbStepCap - 2) * L);
    }
  }
  // The check itself: a trajectory that repeats exactly passes, one that creeps does not.
  auto exact = [](double phi) { return Vec2{300.0 * phi / (2 * kPi / 3), 160.0 * phi / (2 * kPi / 3)}; };
  auto creep = [&](double phi) { return exact(phi) + Vec2{0.01 * phi, 0}; };
  EXPECT_TRUE(climb::repeats_over_two_cycles(exact, 20.0, 0.01, 300, 160, 1e-3, 2 * kPi / 3));
  EXPECT_FALSE(climb::repeats_over_two_cycles(creep, 20.0, 0.01, 300, 160, 1e-3, 2 * kPi / 3));
}

TEST(ClimbContact, NoPenetrationAtEveryOutputStepWithFriction) {
  for (const Robot* r : {&pro3_chain_robot(), &pro3_robot()})
  for (auto [L, H, x] : {std::tuple{300.0, 120.0, 41.73}, std::tuple{300.0, 160.0, 50.0}, std::tuple{300.0, 80.0, 50.0},
                         std::tuple{260.0, 165.0, 45.0}, std::tuple{300.0, 80.0, 31.876}, std::tuple{300.0, 120.0, 0.0}}) {
    if (r == &pro3_chain_robot() && x < 1) continue;  // the chain reading has no wheel at x = 0
    const ClimbResult c = friction_climb(L, H, x, std::nullopt, *r);
    double worst = -1e300, worst_phi = 0;
    for (const auto& s : c.samples) {
      const WorldWheel ww = wheel_in_world(c.wheel, s.hub, s.theta_rad);
      auto check = [&](Vec2 p) {
        const double h = std::min(stair_height_mm(c.stair, p.x - 1e-7), stair_height_mm(c.stair, p.x + 1e-7));
        if (p.x >= -c.stair.approach_mm && h - p.y > worst) worst = h - p.y, worst_phi = s.phi_rad;
      };
      for (const auto& a : ww.arcs)
        for (int i = 0; i <= 200; ++i) check(a.point_at(a.start_rad + a.sweep_rad * i / 200.0));
      for (const auto& l : ww.links)
        for (int i = 0; i <= 50; ++i) check(l.a + (i / 50.0) * (l.b - l.a));
    }
    EXPECT_LE(worst, 1e-6) << L << " x " << H << " at " << x << ", wheel angle " << rad_to_deg(worst_phi) << " "
                           << r->pro3->reading.name;
  }
}

TEST(ClimbContact, PeriodicAdvanceOnceSteadyWithFriction) {
  for (const Robot* r : {&pro3_chain_robot(), &pro3_robot()})
  for (auto [L, H, x] : {std::tuple{300.0, 120.0, 41.73}, std::tuple{300.0, 160.0, 50.0}}) {
    const ClimbResult c = friction_climb(L, H, x, std::nullopt, *r);
    ASSERT_TRUE(c.steady) << c.reason;
    const double third = 2 * kPi / 3;
    for (double phi = c.steady_phi_start_rad; phi + third <= c.steady_phi_end_rad; phi += 0.01) {
      const Vec2 d = c.hub_at(phi + third) - c.hub_at(phi);
      EXPECT_NEAR(d.x, L, kSteadyTolerance_mm);
      EXPECT_NEAR(d.y, H, kSteadyTolerance_mm);
    }
  }
}

// ---------------------------------------------------------------- the pivoted reading (§17)

TEST(ClimbContact, PivotedWheelOnThePaperStairs) {
  // docs/paper-notes.md §17: under the pivoted spokes C2 climbs and settles at T_Aim (the chain
  // reading wedged there), fully opened it never settles; B1 and C1 climb and settle fully
  // opened; the hub plate is part of the outline the stair may touch.
  const ClimbResult c2_aim = friction_climb(300, 80, 31.876, std::nullopt, pro3_robot());
  EXPECT_EQ(c2_aim.verdict(), "ok") << c2_aim.reason;
  const ClimbResult c2_open = friction_climb(300, 80, 50, std::nullopt, pro3_robot());
  EXPECT_EQ(c2_open.verdict(), "no_steady_state") << c2_open.reason;
  EXPECT_EQ(friction_climb(340, 165, 50, std::nullopt, pro3_robot()).verdict(), "ok");
  EXPECT_EQ(friction_climb(300, 120, 50, std::nullopt, pro3_robot()).verdict(), "ok");
  EXPECT_EQ(friction_climb(300, 80, 31.876, std::nullopt, pro3_chain_robot()).verdict(), "cannot_climb");
  // The nearly closed wheel (x = 0, a 124 mm rim) on C1's 120 mm risers: it gets up every
  // step by slipping and never settles.
  const ClimbResult closed = friction_climb(300, 120, 0.0, std::nullopt, pro3_robot());
  EXPECT_EQ(closed.verdict(), "no_steady_state") << closed.reason;
  EXPECT_GT(closed.slip_mm, 1000.0);
}

TEST(ClimbContact, NoPenetrationOverTheStairMapUnderBothReadings) {
  // Friction climbs over treads 240-450 mm, risers 80-165 mm and five extensions (20 steps
  // each, 120 climbs per reading): no part of the wheel ever enters the stair by more than
  // 1e-6 mm at an output step. Before issue 18's two fixes of the sampled searches (an arc
  // dipping below a face next to its own end vertex resting on it, and an arc sliding on a
  // nosing turning tangent to one of the nosing's faces) the same scan with treads every 30 mm
  // and 20 steps found the pivoted wheel inside the stair in 102 of 240 climbs, by up to
  // 100 mm, and the chain reading's in one of 192 (7.2 mm); after them in none.
  for (const Robot* r : {&pro3_robot(), &pro3_chain_robot()}) {
    int climbs = 0;
    for (double L = 240; L <= 450; L += 70)
      for (double H = 80; H <= 165; H += 17)
        for (double x : {0.0, 10.0, 25.0, 40.0, 50.0}) {
          if (r == &pro3_chain_robot() && x < 1) continue;
          StairProfile st;
          st.tread_mm = L, st.riser_mm = H, st.steps = 8;
          const ClimbResult c = simulate_climb(make_pro3_wheel(*r->pro3, x), st,
                                               pro3_climb_options(*r, L, H, ContactModel::Friction, std::nullopt, false));
          double worst = -1e300;
          for (const auto& s : c.samples) {
            const WorldWheel ww = wheel_in_world(c.wheel, s.hub, s.theta_rad);
            auto check = [&](Vec2 p) {
              const double h = std::min(stair_height_mm(c.stair, p.x - 1e-7), stair_height_mm(c.stair, p.x + 1e-7));
              if (p.x >= -c.stair.approach_mm) worst = std::max(worst, h - p.y);
            };
            for (const auto& a : ww.arcs)
              for (int i = 0; i <= 100; ++i) check(a.point_at(a.start_rad + a.sweep_rad * i / 100.0));
            for (const auto& l : ww.links)
              for (int i = 0; i <= 20; ++i) check(l.a + (i / 20.0) * (l.b - l.a));
          }
          EXPECT_LE(worst, 1e-6) << L << " x " << H << " at " << x << " " << r->pro3->reading.name;
          ++climbs;
        }
    EXPECT_GT(climbs, 70);
  }
}

// ---------------------------------------------------------------- table verdicts

TEST(ClimbTable, SmallTablesClimbEveryCell) {
  const SpanInverse inv(*pro3_robot().pro3);
  RodTableSpec spec;
  spec.tread = {290.0, 5.0, 3};
  spec.riser = {140.0, 5.0, 3};
  const ClimbTable t = build_climb_table(pro3_robot(), inv, spec, ContactModel::Friction, std::nullopt, 2);
  for (const auto& c : t.cells) EXPECT_TRUE(c.climbed);
  EXPECT_EQ(t.check_cells, 0u);
}

TEST(ClimbTable, ProgressCountsEveryCellOnceAndNeverChangesTheMap) {
  // A synthetic verdict field (a disc that does not climb inside an ok plane), cheap to
  // evaluate, over a grid large enough for the quadtree and its check climbs.
  const std::size_t nt = 61, nr = 47;
  auto cell = [](std::size_t i, std::size_t j) {
    ClimbCell c;
    const double di = static_cast<double>(i) - 30, dj = static_cast<double>(j) - 20;
    c.code = di * di + dj * dj < 120 ? 2 : 0;
    c.climbed = true;
    c.clearance_mm = static_cast<float>(i + 2 * j);
    return c;
  };
  std::vector<std::size_t> done;
  std::size_t total = 0;
  const ProgressFn record = [&](std::size_t d, std::size_t t, const std::string&) {
    done.push_back(d);
    total = t;
  };
  const ClimbTable quiet = build_verdict_map(nt, nr, cell, 2, 8);
  const ClimbTable seen = build_verdict_map(nt, nr, cell, 2, 8, record);
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(total, nt * nr + kClimbTableCheckCells);
  EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
  EXPECT_EQ(done.back(), total);
  EXPECT_LT(done[done.size() / 2], total);  // it moves during the work, not only at the end
  EXPECT_EQ(seen.climbs, quiet.climbs);
  for (std::size_t k = 0; k < quiet.cells.size(); ++k) {
    EXPECT_EQ(seen.cells[k].code, quiet.cells[k].code);
    EXPECT_EQ(seen.cells[k].clearance_mm, quiet.cells[k].clearance_mm);
  }
}

TEST(ClimbTable, QuadtreeVerdictsAgreeWithFullClimbs) {
  // A 13 x 13 grid over the A range, lattice stride 4: every cell against its own full climb.
  const SpanInverse inv(*pro3_robot().pro3);
  RodTableSpec spec;
  spec.tread = {240.0, 5.0, 13};
  spec.riser = {135.0, 2.5, 13};
  const ClimbTable t = build_climb_table(pro3_robot(), inv, spec, ContactModel::Friction, std::nullopt, 2, 4);
  ASSERT_EQ(t.cells.size(), 169u);
  EXPECT_LT(t.climbs, 169u + kClimbTableCheckCells);  // fewer climbs than cells + check
  const ClimbableStroke stroke = climbable_stroke(pro3_robot());
  std::size_t interpolated = 0, mismatches = 0;
  for (std::size_t i = 0; i < 13; ++i)
    for (std::size_t j = 0; j < 13; ++j) {
      RodStatus st;
      const double L = spec.tread.at(i), H = spec.riser.at(j);
      const double x = std::clamp(inv.extension_for_stair(L, H, st), stroke.lo_mm, stroke.hi_mm);
      // The table's detail: the approach and the orbit's steady cycle (the verdict is the same
      // at every detail; the clearance leaves out the transient between them).
      const ClimbResult c = climb_at(pro3_robot(), L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::Steady);
      const ClimbCell& cell = t.cells[i * 13 + j];
      if (cell.climbed) {  // climbed cells are exact
        EXPECT_EQ(cell.code, climb_code(c.verdict())) << L << " x " << H;
        EXPECT_NEAR(cell.clearance_mm, c.riser_clearance_mm, 1e-4);
      } else {
        ++interpolated;
        mismatches += cell.code != climb_code(c.verdict()) ? 1 : 0;
      }
    }
  // Interpolated cells are not guaranteed: isolated stairs that do not climb (here 295 x 147.5)
  // can hide inside a settled block. They are rare, and the table's own check reports them.
  EXPECT_GT(interpolated, 0u);
  EXPECT_LE(static_cast<double>(mismatches), 0.05 * static_cast<double>(interpolated));
  EXPECT_EQ(t.check_mismatches > 0, mismatches > 0);
  // Same bytes at any thread count.
  const ClimbTable t1 = build_climb_table(pro3_robot(), inv, spec, ContactModel::Friction, std::nullopt, 1, 4);
  for (std::size_t k = 0; k < t.cells.size(); ++k) {
    EXPECT_EQ(t.cells[k].code, t1.cells[k].code);
    EXPECT_EQ(t.cells[k].clearance_mm, t1.cells[k].clearance_mm);
  }
}

// ---------------------------------------------------------------- objectives vs a dense scan

TEST(ClimbPlan, ObjectivesAgreeWithADenseScan) {
  // C1: every 1 mm of the climbable stroke, climbed; NLopt's multistart must do at least as
  // well as the best scanned extension (to the scan's own resolution). Under the chain reading
  // (most of its partly opened climbs settle quickly; under the pivoted reading many run the
  // whole 150 steps without settling, which makes the scan minutes long).
  const Robot& robot = pro3_chain_robot();
  const ClimbableStroke s = climbable_stroke(robot);
  double best_clear = -1, best_pitch = 1e9;
  for (double x = std::ceil(s.lo_mm); x <= s.hi_mm + 1e-9; x += 1.0) {
    const ClimbResult c = climb_at(robot, 300, 120, x);
    if (c.verdict() != "ok") continue;
    best_clear = std::max(best_clear, c.riser_clearance_mm);
    const PitchMetrics p = pitch_metrics(c, robot.specs.hip_to_hip_mm);
    if (p.available) best_pitch = std::min(best_pitch, p.pitch_rmse_deg);
  }
  ASSERT_GE(best_clear, 0.0);
  const ExtensionChoice clear = choose_extension(robot, 300, 120, RodObjective::Clearance);
  const ExtensionChoice pitch = choose_extension(robot, 300, 120, RodObjective::Pitch);
  ASSERT_EQ(clear.status, "ok");
  ASSERT_EQ(pitch.status, "ok");
  EXPECT_EQ(clear.climb.status, "ok");
  EXPECT_EQ(pitch.climb.status, "ok");
  EXPECT_GE(clear.objective_value, best_clear - 1e-6);
  EXPECT_LE(pitch.objective_value, best_pitch + 0.05);
  EXPECT_NEAR(pitch.pitch.pitch_rmse_deg, pitch.objective_value, 1e-9);
  EXPECT_GT(clear.solver.evaluations, 0);
  EXPECT_NE(clear.solver.algorithm.find("BOBYQA"), std::string::npos);
  // A stair no extension climbs says so.
  EXPECT_EQ(choose_extension(robot, 340, 165, RodObjective::Clearance).status, "no_climbing_extension");
  // plan's shared climbs (ExtensionClimbMemo) give both objectives exactly the choices made
  // without them, and the memo serves its own stair only.
  ExtensionClimbMemo memo;
  for (const ExtensionChoice* alone : {&clear, &pitch}) {
    const ExtensionChoice shared = choose_extension(robot, 300, 120, alone->objective, ContactModel::Friction,
                                                    std::nullopt, 0, ClimbDetail::Full, &memo);
    EXPECT_EQ(shared.extension_mm, alone->extension_mm);
    EXPECT_EQ(shared.objective_value, alone->objective_value);
    EXPECT_EQ(shared.solver.evaluations, alone->solver.evaluations);
    EXPECT_EQ(shared.climb.status, alone->climb.status);
  }
  EXPECT_FALSE(memo.by_extension_mm.empty());
  EXPECT_THROW(choose_extension(robot, 300, 121, RodObjective::Pitch, ContactModel::Friction, std::nullopt, 0,
                                ClimbDetail::Full, &memo),
               std::invalid_argument);
  // The multistart on two threads (as plan runs it), with and without a memo: the same choice,
  // value, solver report and climb as on one.
  ExtensionClimbMemo memo2;
  for (const ExtensionChoice* alone : {&clear, &pitch})
    for (ExtensionClimbMemo* m : {static_cast<ExtensionClimbMemo*>(nullptr), &memo2}) {
      const ExtensionChoice two = choose_extension(robot, 300, 120, alone->objective, ContactModel::Friction, std::nullopt,
                                                   0, ClimbDetail::Full, m, 2);
      EXPECT_EQ(two.extension_mm, alone->extension_mm);
      EXPECT_EQ(two.objective_value, alone->objective_value);
      EXPECT_EQ(two.solver.evaluations, alone->solver.evaluations);
      EXPECT_EQ(two.solver.status, alone->solver.status);
      EXPECT_EQ(two.climb.status, alone->climb.status);
      EXPECT_EQ(two.climb.least_clearance_mm, alone->climb.least_clearance_mm);
    }
}

// Regression (sanitizer build, badinput `climb --tread=1e-320`): a tread so small that every
// position is infinitely many steps away gives a verdict, with no out-of-range float-to-int
// conversion (undefined behaviour, a UBSan error) in the step bookkeeping.
TEST(ClimbBounds, DenormalTreadGivesAVerdict) {
  for (double L : {1e-320, 1e-300, 1e-9}) {
    const ClimbResult c = climb_at(pro3_robot(), L, 160.0, pro3_robot().pro3->stroke_max_mm);
    EXPECT_FALSE(c.verdict().empty()) << L;
    EXPECT_GE(c.steps_simulated, 0) << L;
  }
  EXPECT_EQ(climb::clamped_int(std::floor(-INFINITY)), -1000000000);
  EXPECT_EQ(climb::clamped_int(std::ceil(INFINITY)), 1000000000);
  EXPECT_EQ(climb::clamped_int(std::nan("")), 0);
  EXPECT_EQ(climb::clamped_int(-3.0), -3);
}

TEST(ClimbBounds, AWheelSpinningInPlaceStopsAfterThreeRevolutions) {
  // The nearly closed pivoted wheel on B1 (340 x 165): its tips slip on the first nosing turn
  // after turn. The local guard ends it after three revolutions without a quarter tread of
  // progress (it used to spin about 2e5 deg to the stair-wide cap): the same status and jam.
  const ClimbResult c = climb_at(pro3_robot(), 340, 165, 3.125);
  EXPECT_EQ(c.verdict(), "cannot_climb");
  EXPECT_EQ(c.jam, "no_progress");
  EXPECT_NE(c.reason.find("spins in place"), std::string::npos) << c.reason;
  ASSERT_FALSE(c.phases.empty());
  const double turned = c.phases.back().phi_end_rad;
  EXPECT_GT(turned, 6 * M_PI);
  EXPECT_LT(turned, 6 * M_PI + 2 * M_PI * 4);  // the approach and the first step take little
  // A wheel that climbs is not stopped by it: at 28.125 mm it reaches the landing (drifting,
  // no_steady_state), fully opened it settles.
  EXPECT_EQ(climb_at(pro3_robot(), 340, 165, 28.125).status, "ok");
  EXPECT_EQ(climb_at(pro3_robot(), 340, 165, 50).verdict(), "ok");
}

// WheelFeatures::arc_covers (cross products, atan2 only near an end) against the offset test it
// replaces, contains_angle(atan2(d)), on every arc of the pivoted wheel at three extensions plus
// a full circle and a half circle: random directions, directions within 1e-6 rad of each end and
// of each end's opposite, at both tolerances the climb uses, and the zero vector.
TEST(ClimbContact, ArcCoversEqualsTheOffsetTestOfTheAngle) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-4 * kPi, 4 * kPi), near(-1e-6, 1e-6), len(1e-3, 500);
  int checked = 0;
  for (double x : {0.0, 25.0, 50.0}) {
    climb::WheelFeatures f = climb::wheel_features(pro3_wheel_for(test_support::pro3_robot(), x));
    for (const planar::Arc extra : {planar::Arc{{0, 0}, 50, 1.0, 2 * kPi}, planar::Arc{{3, -2}, 80, -2.5, kPi}}) {
      f.arcs.push_back(extra);
      f.arc_start_dir.push_back(planar::unit(extra.start_rad));
      f.arc_end_dir.push_back(planar::unit(extra.start_rad + extra.sweep_rad));
    }
    for (int k = 0; k < static_cast<int>(f.arcs.size()); ++k) {
      const planar::Arc& a = f.arcs[static_cast<std::size_t>(k)];
      std::vector<double> probes;
      for (int i = 0; i < 400; ++i) probes.push_back(angle(rng));
      for (double end : {a.start_rad, a.start_rad + a.sweep_rad})
        for (double base : {end, end + kPi})
          for (int i = 0; i < 50; ++i) probes.push_back(base + near(rng));
      for (double th : probes)
        for (double tol : {0.0, 1e-9}) {
          const planar::Vec2 d = len(rng) * planar::unit(th);
          ASSERT_EQ(f.arc_covers(k, d, tol), a.contains_angle(std::atan2(d.y, d.x), tol))
              << "arc " << k << " at x = " << x << ", angle " << th << ", tol " << tol;
          ++checked;
        }
      for (double tol : {0.0, 1e-9}) EXPECT_EQ(f.arc_covers(k, {0, 0}, tol), a.contains_angle(std::atan2(0.0, 0.0), tol));
    }
  }
  EXPECT_GT(checked, 10000);
}

// ClimbDetail::SteadyWhereOk and VerdictOk stop a climb once it cannot be "ok" (a fast drift):
// over the stroke on 300 x 160 (cannot_climb, fast drifts, a climb the simulation decides,
// ok climbs) and on B-range stairs, ok-ness is the same as at Steady and Verdict, and an ok
// climb's clearance and pitch are Steady's to the bit.
TEST(ClimbPlan, StoppingWhereNotOkKeepsEveryOkClimb) {
  const Robot& robot = pro3_robot();
  int fast_drifts = 0, oks = 0;
  for (const auto& [L, H] : std::vector<std::pair<double, double>>{{300, 160}, {400, 150}, {450, 165}})
    for (double x = 0; x <= 50; x += 2.5) {
      const ClimbResult full = climb_at(robot, L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::Steady);
      const ClimbResult part = climb_at(robot, L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::SteadyWhereOk);
      const ClimbResult ok_only = climb_at(robot, L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::VerdictOk);
      const bool ok = full.verdict() == "ok";
      EXPECT_EQ(part.verdict() == "ok", ok) << L << " x " << H << " at " << x;
      EXPECT_EQ(ok_only.verdict() == "ok", ok) << L << " x " << H << " at " << x;
      fast_drifts += full.orbit.fast_drift;
      if (full.orbit.fast_drift) {
        EXPECT_LT(part.phases.size(), full.phases.size()) << L << " x " << H << " at " << x;
      }
      if (!ok) continue;
      ++oks;
      EXPECT_EQ(part.riser_clearance_mm, full.riser_clearance_mm);
      EXPECT_EQ(pitch_metrics(part, 510).pitch_rmse_deg, pitch_metrics(full, 510).pitch_rmse_deg);
    }
  EXPECT_GT(fast_drifts, 0);  // the stop was exercised
  EXPECT_GT(oks, 0);
}

// ClimbOptions::proven_skips (docs/paper-notes.md §19.2) against doing all the work: on random
// A/B/C stairs at x*, fully opened and nearly closed, full climbs (every phase, statistic and
// the clearance) and the orbit are the same to the bit.
TEST(ClimbContact, ProvenSkipsChangeNoResult) {
  const Robot& robot = pro3_robot();
  std::mt19937_64 rng(1921);
  std::uniform_real_distribution<double> ac_tread(240, 300), b_tread(300.5, 450), ab_riser(135, 165), c_riser(80, 134.5);
  int slides = 0;
  for (int i = 0; i < 24; ++i) {
    const int box = i % 3;
    const double L = box == 1 ? b_tread(rng) : ac_tread(rng), H = box == 2 ? c_riser(rng) : ab_riser(rng);
    for (double x : {50.0, 41.0, 30.0}) {
      const Pro3Wheel wheel = pro3_wheel_for(robot, x);
      StairProfile st;
      st.tread_mm = L, st.riser_mm = H, st.steps = 20;
      ClimbOptions o = pro3_climb_options(robot, L, H, ContactModel::Friction, std::nullopt, true);
      const ClimbResult fast = simulate_climb(wheel, st, o);
      o.proven_skips = false;
      const ClimbResult all = simulate_climb(wheel, st, o);
      const std::string where = std::to_string(L) + " x " + std::to_string(H) + " at " + std::to_string(x);
      ASSERT_EQ(fast.phases.size(), all.phases.size()) << where;
      for (std::size_t k = 0; k < fast.phases.size(); ++k) {
        EXPECT_EQ(fast.phases[k].phi_end_rad, all.phases[k].phi_end_rad) << where << ", phase " << k;
        EXPECT_EQ(fast.phases[k].slip_mm, all.phases[k].slip_mm) << where << ", phase " << k;
        EXPECT_EQ(fast.phases[k].max_torque_nmm, all.phases[k].max_torque_nmm) << where << ", phase " << k;
      }
      EXPECT_EQ(fast.verdict(), all.verdict()) << where;
      EXPECT_EQ(fast.orbit.fixed_point_mm, all.orbit.fixed_point_mm) << where;
      EXPECT_EQ(fast.orbit.evaluations, all.orbit.evaluations) << where;
      EXPECT_EQ(fast.riser_clearance_mm, all.riser_clearance_mm) << where;
      EXPECT_EQ(fast.riser_clearance_step, all.riser_clearance_step) << where;
      EXPECT_EQ(fast.slip_mm, all.slip_mm) << where;
      slides += fast.slide_phases;
    }
  }
  EXPECT_GT(slides, 0);  // the double-slide blocks were exercised
}
