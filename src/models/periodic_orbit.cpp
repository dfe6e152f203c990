// Fixed points of a scalar return map and the fate of an iteration (see periodic_orbit.hpp;
// docs/paper-notes.md §19).
#include "wheelleg/models/periodic_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "wheelleg/roots.hpp"

namespace wheelleg::orbit {

std::string to_string(Fate f) {
  switch (f) {
    case Fate::Settles: return "settles";
    case Fate::Drifts: return "drifts";
    case Fate::Jams: return "jams";
  }
  return "?";
}

int steps_to_within(double d0, double tol, double lambda) {
  if (!(d0 > tol)) return 0;
  const double l = std::fabs(lambda);
  if (!(l < 1)) return -1;
  if (l < 1e-300) return 1;
  const double n = std::ceil(std::log(tol / d0) / std::log(l));
  return n > 1e9 ? 1000000000 : static_cast<int>(n);
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxSteps = 1000000000;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

int clamp_steps(double n) { return !(n < kMaxSteps) ? kMaxSteps : static_cast<int>(std::ceil(std::max(n, -1e9))); }  // NaN: the cap

struct Searcher {
  const StepMap& P;
  const OrbitOptions& o;
  OrbitSearch& out;
  std::map<double, MapValue> cache;
  // The scan: states base + i * spacing, i = 0 .. N - 1, and g there (NaN: undefined).
  double base = 0, spacing = 0;
  std::vector<double> grid_g;

  MapValue eval(double s) {
    const auto it = cache.find(s);
    if (it != cache.end()) return it->second;
    ++out.evaluations;
    MapValue v = P(s);
    if (v.defined && !std::isfinite(v.next)) v.defined = false;
    cache.emplace(s, v);
    return v;
  }
  double g(double s) {
    const MapValue v = eval(s);
    return v.defined ? v.next - s : kNaN;
  }

  // Brent on g over a sign change: false when the bracket holds an undefined state or a jump.
  bool refine(double a, double ga, double b, double gb, double& root) {
    if (ga == 0) return root = a, true;
    if (gb == 0) return root = b, true;
    const BrentResult r = brent_root([&](double s) { return g(s); }, a, b, ga, gb, o.xtol);
    if (!r.ok || !(std::fabs(r.f_root) <= o.continuity_tol)) return false;
    root = r.root;
    return true;
  }

  // A side whose step changes P by more than a Lipschitz map could (|dP/ds| > 100) is a jump:
  // the edge of the states that exist there (e.g. a tip pressed on a riser face, beyond which
  // the wheel would rest a step higher), not a slope.
  bool jump(const MapValue& a, const MapValue& b, double ds) const {
    return a.defined && b.defined && std::fabs(b.next - a.next) > 100 * ds;
  }

  // The nearest evaluated state on one side of s (dir -1: below, +1: above) within
  // [1e-6, reach] of it.
  bool cached_neighbour(double s, int dir, double reach, double& at, MapValue& v) const {
    const auto it = cache.lower_bound(s);
    if (dir > 0) {
      for (auto j = it; j != cache.end() && j->first - s <= reach; ++j)
        if (j->first - s >= 1e-6) return at = j->first, v = j->second, true;
    } else {
      for (auto j = std::make_reverse_iterator(it); j != cache.rend() && s - j->first <= reach; ++j)
        if (s - j->first >= 1e-6) return at = j->first, v = j->second, true;
    }
    return false;
  }

  // Verdict-only slopes from states already evaluated (see OrbitOptions::reuse_evaluations):
  // both sides within 1e-2, clear of |lambda| = 1; or one side within 1 mm with a slope in
  // [0, 0.9]: a map that contracts without changing sides never visits the other side.
  bool reused_slopes(double s, const MapValue& m, double& la, MapValue& l, double& ra, MapValue& r) const {
    auto clear = [](double k) { return std::fabs(std::fabs(k) - 1) > 0.05 && std::fabs(k) < 100; };
    const bool hl = cached_neighbour(s, -1, 1e-2, la, l) && l.defined, hr = cached_neighbour(s, +1, 1e-2, ra, r) && r.defined;
    if (hl && hr) return clear((m.next - l.next) / (s - la)) && clear((r.next - m.next) / (ra - s));
    for (int dir : {-1, 1}) {
      double a = 0;
      MapValue v;
      if (!cached_neighbour(s, dir, 1.0, a, v) || !v.defined) continue;
      const double k = (v.next - m.next) / (a - s);
      if (k >= 0 && k <= 0.9) {
        (dir < 0 ? la : ra) = a, (dir < 0 ? l : r) = v;
        (dir < 0 ? r : l).defined = false;
        return true;
      }
    }
    return false;
  }

  FixedPoint characterise(double s) {
    FixedPoint f;
    f.state = s;
    const double h = o.derivative_step;
    const MapValue m = eval(s);
    double la = s - h, ra = s + h;
    MapValue l, r;
    // Verdict-only: the bracketed differences over states the search already evaluated near s,
    // unless they come near |lambda| = 1, where the +-h differences decide.
    const bool reused = o.reuse_evaluations && reused_slopes(s, m, la, l, ra, r);
    if (!reused) {
      la = s - h, ra = s + h;
      l = eval(la), r = eval(ra);
    }
    if (jump(l, m, s - la)) l.defined = false;
    if (jump(m, r, ra - s)) r.defined = false;
    f.slope_left = l.defined ? (m.next - l.next) / (s - la) : kNaN;
    f.slope_right = r.defined ? (r.next - m.next) / (ra - s) : kNaN;
    if (l.defined && r.defined) f.multiplier = (r.next - l.next) / (ra - la);
    else f.multiplier = l.defined ? f.slope_left : r.defined ? f.slope_right : kNaN;
    const bool any = l.defined || r.defined;
    f.stable = any && (!l.defined || std::fabs(f.slope_left) < 1) && (!r.defined || std::fabs(f.slope_right) < 1);
    f.marginal = std::fabs(std::fabs(f.multiplier) - 1) <= o.marginal_band;
    return f;
  }
  void add_fixed_point(const FixedPoint& f) {
    for (const auto& e : out.fixed_points)
      if (std::fabs(e.state - f.state) <= 1e3 * o.xtol) return;
    out.fixed_points.push_back(f);
    std::sort(out.fixed_points.begin(), out.fixed_points.end(),
              [](const FixedPoint& a, const FixedPoint& b) { return a.state < b.state; });
  }

  // The approach settles on f from the true iterate s_j, j steps after s0.
  void settle(const FixedPoint& f, double s_j, int j, bool exact) {
    out.found = true;
    out.fate = Fate::Settles;
    out.orbit = f;
    out.has_orbit = true;
    const int n = steps_to_within(std::fabs(s_j - f.state), o.settle_tol, f.multiplier);
    out.steps = j + std::max(0, n);
    out.steps_exact = exact && n == 0;
  }

  // The fixed point found at `root` decides the local search: s0 settles on it when it is
  // stable, not marginal, and the true path of P contracts towards it (from the last true
  // iterate t, k steps after s0, to its image).
  bool accept(double root, double t, double gt, int k) {
    const FixedPoint f = characterise(root);
    add_fixed_point(f);
    out.orbit = f, out.has_orbit = true;
    if (!f.stable || f.marginal) return false;
    const double t1 = t + gt;
    if (!(std::fabs(t - root) <= o.settle_tol || std::fabs(t1 - root) < std::fabs(t - root))) return false;
    settle(f, t1, k + 1, false);
    return true;
  }

  // Local search from s0: true iterates of P, accelerated by secant steps on g where they
  // predict the root ahead (a secant point past a jump or in a jam falls back to iterating),
  // until g vanishes or changes sign; Brent there. True when s0 settles on the fixed point.
  bool local(double s_prev, double g_prev, bool have_prev) {
    double t = out.start_state, gt = out.drift;  // the last true iterate, k steps after s0
    int k = 0;
    double sp = s_prev, gp = g_prev, sc = t, gc = gt;
    bool hp = have_prev;
    for (int it = 0; it < o.local_iterations; ++it) {
      if (std::fabs(gc) <= o.xtol) return accept(sc, t, gt, k);
      if (hp && (gp > 0) != (gc > 0)) {
        double root = 0;
        if (refine(sp, gp, sc, gc, root)) return accept(root, t, gt, k);
        hp = false;  // a jump or a jam between them: go on along the true path
        sc = t, gc = gt;
      }
      if (hp && gc != gp) {
        const double sn = sc - gc * (sc - sp) / (gc - gp);
        if (std::isfinite(sn) && (sn - sc) * gc > 0 && std::fabs(sn - out.start_state) <= 0.5 * o.period) {
          const double gn = g(sn);
          if (std::isfinite(gn) && (std::fabs(gn) < std::fabs(gc) || (gn > 0) != (gc > 0))) {
            sp = sc, gp = gc, sc = sn, gc = gn;
            continue;
          }
        }
      }
      const double tn = t + gt, gtn = g(tn);
      if (!std::isfinite(gtn)) return false;  // the true path jams: drift_fate finds it again, exactly
      sp = t, gp = gt, hp = true;
      t = tn, gt = gtn, ++k;
      sc = t, gc = gt;
    }
    return false;
  }

  void scan(double centre) {
    out.scanned = true;
    const int N = std::max(4, o.scan_points);
    spacing = o.period / N;
    base = centre - 0.5 * o.period;
    grid_g.assign(static_cast<std::size_t>(N), kNaN);
    for (int i = 0; i < N; ++i) grid_g[static_cast<std::size_t>(i)] = g(base + i * spacing);
    for (int i = 0; i < N; ++i) {
      const double a = base + i * spacing, b = a + spacing;
      const double ga = grid_g[static_cast<std::size_t>(i)];
      // g is periodic: the last interval ends at the first state plus one period.
      const double gb = i + 1 < N ? grid_g[static_cast<std::size_t>(i + 1)] : g(b);
      if (!std::isfinite(ga) || !std::isfinite(gb) || (ga != 0 && gb != 0 && (ga > 0) == (gb > 0))) continue;
      double root = 0;
      if (refine(a, ga, b, gb, root)) add_fixed_point(characterise(root));
    }
  }

  // g at grid index i of the periodic scan (any integer i).
  double grid_at(long i) const {
    const long N = static_cast<long>(grid_g.size());
    return grid_g[static_cast<std::size_t>(((i % N) + N) % N)];
  }
  // A fixed point strictly after t, up to p (in the direction dir), in any period.
  const FixedPoint* fixed_between(double t, double p, int dir) const {
    const FixedPoint* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& f : out.fixed_points) {
      const double m = std::floor((t - f.state) / o.period);
      for (double k : {m, m + 1, m + 2}) {
        const double fs = f.state + k * o.period, d = (fs - t) * dir;
        if (d > 0 && d <= (p - t) * dir && d < best_d) best = &f, best_d = d;
      }
    }
    return best;
  }

  // Exact iteration from t towards an edge at p of the scanned states (undefined, or a jump).
  // True when it decided the fate: the path comes to rest on a fixed point at the edge (a
  // superstable reset, e.g. a tip stopped by a riser face), or jams; false when it passes the
  // edge and the drift goes on (the caller then calls it a drift).
  bool edge_fate(double t, double gt, double p, int dir, double est) {
    // In double first: a drift gt near zero makes the ratio far beyond int (UB to convert).
    const int max_steps = static_cast<int>(std::min(200.0, std::ceil(std::fabs(p - t) / std::fabs(gt)) + 8));
    double s = t, gs = gt;
    for (int n = 0; n < max_steps; ++n) {
      if (std::fabs(gs) <= o.xtol) {
        const FixedPoint f = characterise(s);
        add_fixed_point(f);
        out.orbit = f, out.has_orbit = true;
        if (!f.stable || f.marginal) return false;
        out.found = true, out.fate = Fate::Settles, out.steps = clamp_steps(est + n), out.steps_exact = false;
        return true;
      }
      const double sn = s + gs, gn = g(sn);
      if (!std::isfinite(gn)) {
        out.fate = Fate::Jams, out.jam_state = sn, out.steps_exact = false, out.steps = clamp_steps(est + n + 1);
        return true;
      }
      if ((sn - p) * dir > 0 && (gn > 0) != (dir > 0)) return false;  // past the edge, drifting back
      s = sn, gs = gn;
    }
    return false;
  }

  // The state drifts by g each step: exactly while the step is longer than the scan spacing,
  // then over the scanned states in the drift's direction.
  void drift_fate() {
    const int N = static_cast<int>(grid_g.size());
    double s = out.start_state, gs = out.drift;
    int n = 0;
    while (std::fabs(gs) > spacing && n < N + 2) {
      s += gs, ++n;
      gs = g(s);
      if (!std::isfinite(gs)) {
        out.fate = Fate::Jams, out.steps = n, out.steps_exact = true, out.jam_state = s;
        return;
      }
    }
    if (gs == 0) {
      const FixedPoint f = characterise(s);
      add_fixed_point(f);
      if (f.stable && !f.marginal) return settle(f, s, n, false);
      out.fate = Fate::Drifts, out.orbit = f, out.has_orbit = true;
      return;
    }
    const int dir = gs > 0 ? 1 : -1;
    double est = n, t = s, gt = gs;
    for (int k = 0; k <= N; ++k) {
      const double pos = (t - base) / spacing;
      const long i = dir > 0 ? static_cast<long>(std::floor(pos)) + 1 : static_cast<long>(std::ceil(pos)) - 1;
      const double p = base + static_cast<double>(i) * spacing, gp = grid_at(i);
      if (const FixedPoint* f = fixed_between(t, p, dir)) {
        out.orbit = *f, out.has_orbit = true;
        if (f->stable && !f->marginal) {
          out.found = true, out.fate = Fate::Settles;
          const int m = steps_to_within(std::fabs(t - (f->state + std::round((t - f->state) / o.period) * o.period)),
                                        o.settle_tol, f->multiplier);
          out.steps = clamp_steps(est + std::max(0, m));
          out.steps_exact = false;
          return;
        }
        out.fate = Fate::Drifts;
        return;
      }
      if (!std::isfinite(gp) || (gp > 0) != (dir > 0)) {
        // Undefined states ahead, or the drift reverses across a jump: what happens at the edge
        // is found by iterating exactly from t, whose path has the fate of s0's (P is
        // monotone between the scanned states: the paths interleave).
        if (edge_fate(t, gt, p, dir, est)) return;
        out.fate = Fate::Drifts;
        return;
      }
      est += 0.5 * std::fabs(p - t) * (1 / std::fabs(gt) + 1 / std::fabs(gp));
      t = p, gt = gp;
    }
    out.fate = Fate::Drifts;  // a whole period without a fixed point or a jam
  }
};

}  // namespace

OrbitSearch find_periodic_orbit(const StepMap& P, double s0, const OrbitOptions& o, const std::vector<double>& history) {
  if (!(o.period > 0) || !std::isfinite(o.period)) throw std::invalid_argument("find_periodic_orbit: period must be > 0");
  OrbitSearch out;
  out.start_state = s0;
  Searcher S{P, o, out, {}, 0, 0, {}};
  // Earlier iterates are free evaluations: P(h[i]) = h[i + 1].
  for (std::size_t i = 0; i + 1 < history.size(); ++i) S.cache.emplace(history[i], MapValue{true, history[i + 1]});
  const double g0 = S.g(s0);
  out.start_defined = std::isfinite(g0);
  out.method = "fixed points of g(s) = P(s) - s by Brent's method to " + num(o.xtol) +
               " mm; dP/ds by bracketed differences over +-" + num(o.derivative_step) + " mm";
  if (!out.start_defined) {
    out.fate = Fate::Jams, out.steps = 0, out.steps_exact = true, out.jam_state = s0;
    return out;
  }
  out.drift = g0;
  // The approach's previous iterate, when given, is a free point for the first secant step.
  const bool have_prev = history.size() >= 2;
  const double sm = have_prev ? history[history.size() - 2] : 0;
  const bool settled = S.local(sm, s0 - sm, have_prev);
  if (settled && !o.scan) {
    out.method += "; local search (iterates and secant steps from the approach)";
    return out;
  }
  // A fast drift (a sixteenth of the period per step or more) crosses the period in at most
  // sixteen steps: no fixed point holds it. Whether it jams on the way is for the caller to
  // follow (the climb simulates those steps); with `scan` the period is scanned for the report.
  if (!settled && std::fabs(g0) >= o.period / 16) {
    out.fate = Fate::Drifts, out.fast_drift = true;
    out.method += "; a fast drift, " + num(std::fabs(g0)) + " mm per step";
    if (o.scan) S.scan(s0), out.method += "; scan of " + std::to_string(S.grid_g.size()) + " states over one period";
    out.fate = Fate::Drifts, out.found = false;
    return out;
  }
  const OrbitSearch local = out;
  S.scan(s0);
  out.method += "; scan of " + std::to_string(S.grid_g.size()) + " states over one period";
  if (settled) {
    out.found = local.found, out.fate = local.fate, out.orbit = local.orbit, out.has_orbit = true;
    out.steps = local.steps, out.steps_exact = local.steps_exact;
    return out;
  }
  out.found = false, out.fate = Fate::Drifts, out.has_orbit = false;
  S.drift_fate();
  return out;
}

}  // namespace wheelleg::orbit
