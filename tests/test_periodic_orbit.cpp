// Fixed points of a return map and the fate of an iteration (periodic_orbit.hpp) on maps
// whose answer is known by hand: affine (any multiplier), constant drift into a jam, two fixed
// points of a sine, a jump across the diagonal. Iterating each map is the cross-check.
#include <cmath>

#include <gtest/gtest.h>

#include "wheelleg/models/periodic_orbit.hpp"

using namespace wheelleg;
using namespace wheelleg::orbit;

namespace {
constexpr double kP = 300;  // period (a tread)
constexpr double kPi = 3.14159265358979323846;

// Wraps s - c into [-p/2, p/2).
double wrap(double d) { return d - kP * std::floor(d / kP + 0.5); }

// P(s) = s + (lambda - 1) wrap(s - c): affine around c, a jump half a period away.
StepMap affine(double c, double lambda) {
  return [=](double s) { return MapValue{true, s + (lambda - 1) * wrap(s - c)}; };
}

// Iterates P from s until within tol of c, or until it jams / n_max: the number of steps.
int iterate_until(const StepMap& P, double s, double c, double tol, int n_max, bool& jammed) {
  jammed = false;
  for (int n = 0; n < n_max; ++n) {
    if (std::fabs(wrap(s - c)) <= tol) return n;
    const MapValue v = P(s);
    if (!v.defined) return jammed = true, n;
    s = v.next;
  }
  return n_max;
}

OrbitOptions options() {
  OrbitOptions o;
  o.period = kP;
  return o;
}
}  // namespace

TEST(PeriodicOrbit, AffineMapsGiveTheirMultiplierAndSettlingSteps) {
  for (double lambda : {0.6, 0.95, -0.5, -0.9, 0.0, 0.3}) {
    const double c = 123.4;
    const StepMap P = affine(c, lambda);
    const OrbitSearch r = find_periodic_orbit(P, c + 7.0, options());
    ASSERT_TRUE(r.found) << lambda;
    EXPECT_EQ(r.fate, Fate::Settles);
    EXPECT_NEAR(r.orbit.state, c, 1e-8) << lambda;
    EXPECT_NEAR(r.orbit.multiplier, lambda, 1e-6) << lambda;
    EXPECT_TRUE(r.orbit.stable);
    EXPECT_FALSE(r.orbit.marginal);
    bool jammed = false;
    const int n = iterate_until(P, c + 7.0, c, 1e-3, 100000, jammed);
    EXPECT_FALSE(jammed);
    EXPECT_NEAR(r.steps, n, 1) << lambda;  // the linear model is exact up to rounding here
    EXPECT_FALSE(r.scanned) << "a contracting map needs no scan";
    EXPECT_LT(r.evaluations, 20) << lambda;
  }
}

TEST(PeriodicOrbit, MarginalAndUnstableOrbitsAreNotReached) {
  const double c = 50;
  const OrbitSearch m = find_periodic_orbit(affine(c, 0.9995), c + 3, options());
  EXPECT_FALSE(m.found);
  EXPECT_EQ(m.fate, Fate::Drifts);
  ASSERT_TRUE(m.has_orbit);
  EXPECT_TRUE(m.orbit.marginal);
  EXPECT_NEAR(m.orbit.multiplier, 0.9995, 1e-6);
  EXPECT_NEAR(m.drift, (0.9995 - 1) * 3, 1e-12);
  // Repelling: the state runs away to the jump half a period off, where the drift reverses.
  const OrbitSearch u = find_periodic_orbit(affine(c, 1.5), c + 3, options());
  EXPECT_FALSE(u.found);
  EXPECT_EQ(u.fate, Fate::Drifts);
  EXPECT_TRUE(u.scanned);
  ASSERT_EQ(u.fixed_points.size(), 1u);  // the jump's sign change is not a fixed point
  EXPECT_NEAR(u.fixed_points[0].state, c, 1e-8);
  EXPECT_NEAR(u.fixed_points[0].multiplier, 1.5, 1e-6);
  EXPECT_FALSE(u.fixed_points[0].stable);
}

TEST(PeriodicOrbit, DriftIntoAJamIsCountedAndADriftWithoutOneNeverSettles) {
  // Constant drift 0.6 per step; states in [200, 210] (mod the period) cannot be stepped from.
  for (double drift : {0.6, 45.0}) {  // 45: 20, 65, ..., 200 lands in the jam
    const StepMap P = [=](double s) {
      const double m = s - kP * std::floor(s / kP);
      if (m >= 200 && m <= 210) return MapValue{false, 0};
      return MapValue{true, s + drift};
    };
    const OrbitSearch r = find_periodic_orbit(P, 20, options());
    EXPECT_FALSE(r.found);
    bool jammed = false;
    const int n = iterate_until(P, 20, 0, -1, 100000, jammed);  // (tol < 0: until it jams)
    ASSERT_TRUE(jammed);
    if (drift >= kP / 16) {
      // A fast drift crosses the period in a few steps: reported as such, for the caller (the
      // climb) to follow those steps itself.
      EXPECT_EQ(r.fate, Fate::Drifts) << drift;
      EXPECT_TRUE(r.fast_drift);
    } else {
      EXPECT_EQ(r.fate, Fate::Jams) << drift;
      EXPECT_FALSE(r.fast_drift);
      EXPECT_NEAR(r.steps, n, 0.05 * n + 2) << "estimated from the scan";  // 180 / 0.6 = 300 steps
      const double m = r.jam_state - kP * std::floor(r.jam_state / kP);
      EXPECT_GE(m, 200 - 1e-9);
      EXPECT_LE(m, 210 + 1e-9);
    }
    const OrbitSearch free = find_periodic_orbit([=](double s) { return MapValue{true, s + drift}; }, 20, options());
    EXPECT_EQ(free.fate, Fate::Drifts);
    EXPECT_TRUE(free.fixed_points.empty());
  }
  // A slow drift that the scan sees jam a few states ahead, followed exactly to the jam.
  {
    const StepMap P = [](double s) {
      const double m = s - kP * std::floor(s / kP);
      if (m >= 30.5 && m <= 40) return MapValue{false, 0};
      return MapValue{true, s + 15.0};
    };
    const OrbitSearch r = find_periodic_orbit(P, 20, options());
    EXPECT_EQ(r.fate, Fate::Jams);
    EXPECT_TRUE(r.steps_exact);
    EXPECT_EQ(r.steps, 1);  // 20 -> 35 jams
  }
  // A start state whose own step jams.
  const OrbitSearch j = find_periodic_orbit([](double) { return MapValue{false, 0}; }, 5, options());
  EXPECT_EQ(j.fate, Fate::Jams);
  EXPECT_EQ(j.steps, 0);
  EXPECT_FALSE(j.start_defined);
}

TEST(PeriodicOrbit, ScanFindsEveryFixedPointAndTheBasinOfTheStart) {
  // g = A sin(2 pi s / p): s = 0 repels (lambda = 1 + 2 pi A / p), s = p/2 attracts.
  const double A = 20;
  const StepMap P = [=](double s) { return MapValue{true, s + A * std::sin(2 * kPi * s / kP)}; };
  OrbitOptions o = options();
  o.scan = true;
  const OrbitSearch r = find_periodic_orbit(P, 0.3 * kP, o);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.orbit.state, 0.5 * kP, 1e-7);
  const double k = 2 * kPi * A / kP;
  EXPECT_NEAR(r.orbit.multiplier, 1 - k, 1e-6);
  ASSERT_EQ(r.fixed_points.size(), 2u);
  int stable = 0;
  for (const auto& f : r.fixed_points) {
    stable += f.stable;
    const double lam = std::fabs(std::remainder(f.state, kP)) < 1e-6 ? 1 + k : 1 - k;
    EXPECT_NEAR(f.multiplier, lam, 1e-6) << f.state;
  }
  EXPECT_EQ(stable, 1);
  // Without the scan the same orbit comes from the local search alone, in fewer evaluations.
  const OrbitSearch q = find_periodic_orbit(P, 0.3 * kP, options());
  ASSERT_TRUE(q.found);
  EXPECT_NEAR(q.orbit.state, r.orbit.state, 1e-8);
  EXPECT_LT(q.evaluations, r.evaluations);
  // Earlier iterates are free evaluations and do not change the answer.
  const double s_prev = 0.25 * kP, s0 = P(s_prev).next;
  const OrbitSearch h = find_periodic_orbit(P, s0, options(), {s_prev, s0});
  ASSERT_TRUE(h.found);
  EXPECT_NEAR(h.orbit.state, r.orbit.state, 1e-8);
  // Deterministic.
  const OrbitSearch again = find_periodic_orbit(P, 0.3 * kP, o);
  EXPECT_EQ(again.orbit.state, r.orbit.state);
  EXPECT_EQ(again.evaluations, r.evaluations);
}

TEST(PeriodicOrbit, StepsToWithin) {
  EXPECT_EQ(steps_to_within(1e-4, 1e-3, 0.5), 0);
  EXPECT_EQ(steps_to_within(1.0, 1e-3, 0.5), 10);  // 0.5^10 = 9.8e-4
  EXPECT_EQ(steps_to_within(1.0, 1e-3, 0.0), 1);
  EXPECT_EQ(steps_to_within(1.0, 1e-3, -0.5), 10);
  EXPECT_EQ(steps_to_within(1.0, 1e-3, 1.0), -1);
}
