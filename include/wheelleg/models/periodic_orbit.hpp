#pragma once
/// @file periodic_orbit.hpp
/// Fixed points of a scalar step-to-step (Poincaré return) map and what an iteration started
/// at a given state does: settle on a stable fixed point, drift without ever settling, or
/// drift into a state whose step cannot be taken (a jam). Model-free: the climb
/// (models/stair_climb.hpp) supplies the map; docs/paper-notes.md §19 documents the method.
///
/// The map P is given as a black box, state -> next state or "undefined" (the step from this
/// state cannot be completed). It must be equivariant under one period p of the state
/// (P(s + p) = P(s) + p: the stair repeats every tread), so g(s) = P(s) - s is p-periodic.
///
/// Method:
///   - Local search from the start state s0 (the climb's approach): iterates of P and
///     secant steps on g until g changes sign between two states; Brent's method on g in
///     that bracket to `xtol` (R. P. Brent, "Algorithms for Minimization without
///     Derivatives", ch. 4). A sign change across a jump of P (|g| not small at the
///     converged bracket) is not a fixed point.
///   - Scan (when the local search does not find a fixed point the start converges to, or
///     when asked): g at `scan_points` states evenly over one period around s0; every sign
///     change between two defined states is refined by Brent.
///   - Multiplier dP/ds at a fixed point: bracketed differences over [s* - h, s*] and
///     [s*, s* + h] (h = derivative_step); the multiplier is their mean (the central
///     difference) and the orbit is stable when both one-sided slopes are below 1 in
///     magnitude; within `marginal_band` of 1 it is marginal. A side where P is undefined or
///     jumps (|dP| > 100 h) is the edge of the states that exist there: the other side's slope
///     alone decides (a fixed point on that edge, reached from the other side).
///   - Fate of s0: "settles" when it converges to a stable, non-marginal fixed point (steps to
///     settle within `settle_tol` from the multiplier: n = ceil(ln(tol / d) / ln|lambda|) after
///     the last computed iterate, at distance d); otherwise the state drifts by g each step:
///     a fast drift (|g| >= period / 16) is reported as such (`fast_drift`: the caller follows
///     its few steps); a slower one is followed over the scanned states in the drift's
///     direction (exactly while a step is longer than the scan spacing): reaching an undefined
///     state is "jams" (after an estimated number of steps, the sum of spacing / |g|), a full
///     period without a fixed point or a jam, or a fixed point that repels (|lambda| > 1 or
///     marginal) is "drifts".
/// Deterministic: the evaluation points are functions of the inputs only. Evaluations are
/// cached by state. Lengths mm. Throws std::invalid_argument on a non-positive period.
#include <functional>
#include <string>
#include <vector>

namespace wheelleg::orbit {

/// One evaluation of the map.
struct MapValue {
  bool defined = false;  ///< false: the step from this state cannot be completed
  double next = 0;       ///< P(s) when defined
};
using StepMap = std::function<MapValue(double)>;

struct FixedPoint {
  double state = 0;
  double multiplier = 0;             ///< dP/ds (central bracketed difference)
  double slope_left = 0, slope_right = 0;  ///< one-sided differences (equal where P is smooth)
  bool stable = false;               ///< both |one-sided slopes| < 1
  bool marginal = false;             ///< |multiplier| within marginal_band of 1
};

enum class Fate { Settles, Drifts, Jams };
/// "settles", "drifts", "jams".
std::string to_string(Fate f);

struct OrbitOptions {
  double period = 0;               ///< of the state (one tread), > 0
  double xtol = 1e-9;              ///< fixed point tolerance
  double derivative_step = 1e-4;   ///< h of the bracketed differences
  double marginal_band = 1e-3;     ///< |lambda| within this of 1: marginal
  double settle_tol = 1e-3;        ///< "settled": within this of the fixed point
  double continuity_tol = 1e-6;    ///< |g| at a converged bracket above this: a jump, not a fixed point
  int scan_points = 32;
  bool scan = false;               ///< always scan (report every fixed point over the period)
  int local_iterations = 12;       ///< iterates / secant steps of the local search
  /// Verdict-only: a fixed point's slopes from states the search already evaluated within
  /// 1e-2 of it on both sides (bracketed differences), unless a slope is within 0.05 of +-1.
  bool reuse_evaluations = false;
};

struct OrbitSearch {
  bool found = false;              ///< s0 settles on a stable, non-marginal fixed point
  Fate fate = Fate::Drifts;
  FixedPoint orbit;                ///< the fixed point s0 settles on (or, if none, the nearest examined)
  bool has_orbit = false;          ///< `orbit` holds a fixed point
  double start_state = 0;
  double drift = 0;                ///< g(s0) = P(s0) - s0 (0 when undefined)
  bool start_defined = false;
  int steps = 0;                   ///< settles: steps from s0 to within settle_tol; jams: steps before the step that jams
  bool steps_exact = false;        ///< `steps` counted by iterating P (else estimated from the map)
  double jam_state = 0;            ///< jams: the state whose step cannot be taken
  int evaluations = 0;
  bool scanned = false;
  /// No fixed point was reached and |g(s0)| >= period / 16: the state crosses a whole period in
  /// at most sixteen steps (fate Drifts); whether it jams on the way the caller follows.
  bool fast_drift = false;
  std::vector<FixedPoint> fixed_points;  ///< every fixed point found, in increasing state
  std::string method;              ///< how the result was obtained, for reports
};

/// Searches the orbit reached from s0. `history` (optional) holds earlier iterates of P that
/// end at s0 (h[i + 1] = P(h[i]), last element s0): they are used as free evaluations.
OrbitSearch find_periodic_orbit(const StepMap& P, double s0, const OrbitOptions& options,
                                const std::vector<double>& history = {});

/// Steps from distance d0 to within tol under multiplier lambda (linear model): 0 when
/// d0 <= tol, 1 when |lambda| is 0 (superstable), ceil(ln(tol / d0) / ln|lambda|) otherwise;
/// -1 when |lambda| >= 1.
int steps_to_within(double d0, double tol, double lambda);

}  // namespace wheelleg::orbit
