// Event search of the climb (see climb/events.hpp): closed-form pivot events, the
// Lipschitz branch-and-bound of rolling phases, and the sampled bracket of the others.
#include "wheelleg/models/climb/events.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "wheelleg/units.hpp"

namespace wheelleg::climb {

using planar::Vec2;

namespace {
constexpr double kGapEps = 1e-9;     // mm: touching pairs count as free up to this overlap
constexpr double kWindowRad = 0.5;   // root search window
constexpr double kLeafRad = 1e-4;    // branch-and-bound leaf width
constexpr double kRootTolRad = 1e-13;

Vec2 to_world(const PhasePose& p, Vec2 b) { return p.to_world(b); }
Vec2 to_body(const PhasePose& p, Vec2 w) { return p.to_body(w); }

// Bisection for a sign change of f on [lo, hi] (f(lo) > 0 >= f(hi)).
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  while (hi - lo > kRootTolRad) {
    const double m = 0.5 * (lo + hi);
    if (f(m) > 0) lo = m; else hi = m;
  }
  return hi;
}

// First d in [a, b] where f (positive = free) crosses to <= 0 at a point accepted by
// `valid`. f must be V-Lipschitz in d. Branch-and-bound: an interval whose end values
// satisfy |f(lo)| + |f(hi)| > V (hi - lo) holds no root. Leaves of width kLeafRad are
// resolved by bisection on a sign change, or on a quadratic dip below zero.
struct RootSearch {
  const std::function<double(double)>& f;
  const std::function<bool(double)>& valid;
  double V;
  double found = kInf;

  bool leaf(double lo, double hi, double flo, double fhi) {
    if (flo > 0 && fhi <= 0) {
      const double r = bisect(f, lo, hi);
      if (valid(r)) { found = r; return true; }
      return false;
    }
    if (flo > 0 && fhi > 0) {
      const double m = 0.5 * (lo + hi), fm = f(m);
      if (fm <= 0) {
        const double r = bisect(f, lo, m);
        if (valid(r)) { found = r; return true; }
        return false;
      }
      // Quadratic through the three values; its minimum, if inside and below zero.
      const double h = 0.5 * (hi - lo);
      const double a2 = (flo - 2 * fm + fhi) / (2 * h * h), a1 = (fhi - flo) / (2 * h);
      if (a2 > 0) {
        const double t = -a1 / (2 * a2);
        if (std::fabs(t) < h && f(m + t) <= 0) {
          const double r = bisect(f, lo, m + t);
          if (valid(r)) { found = r; return true; }
        }
      }
    }
    return false;
  }
  bool run(double lo, double hi, double flo, double fhi) {
    if (std::fabs(flo) + std::fabs(fhi) > V * (hi - lo) * (1 + 1e-9) + 1e-12) return false;
    if (hi - lo <= kLeafRad) return leaf(lo, hi, flo, fhi);
    const double m = 0.5 * (lo + hi), fm = f(m);
    if (run(lo, m, flo, fm)) return true;
    return run(m, hi, fm, fhi);
  }
};

// `g` is the raw gap (positive = free). Pairs touching at `a` (|g| tiny, e.g. the contact
// just left) get their shift widened so that only a further approach counts.
double first_root(const std::function<double(double)>& g, const std::function<bool(double)>& valid,
                  double a, double b, double V) {
  const double ga = g(a);
  const double shift = (ga <= kGapEps && ga >= -1e-6) ? kGapEps - ga + kGapEps : kGapEps;
  const std::function<double(double)> f = [&](double d) { return g(d) + shift; };
  RootSearch s{f, valid, V};
  s.run(a, b, f(a), f(b));
  return s.found;
}

// A gap of the form g(d) = A + B d + C cos d + D sin d (a vertex, or an arc's centre, on a
// face's line while the wheel rolls: docs/paper-notes.md §19, "speed"). The first d in
// [w0, w1] where g + shift crosses from > 0 to <= 0 at a point accepted by `valid`, with the
// shift rule of first_root. F' = B + R cos(d + phi) (R = |(C, D)|, phi = atan2(C, D)) vanishes
// at d = -phi +- acos(-B / R) + 2 k pi, so F is monotone between those critical points: each
// piece holds at most one crossing, found by bisection to kRootTolRad like the branch-and-
// bound's leaves. Exact: no graze is missed, however shallow.
struct Trig {
  double A, B, C, D;
  double operator()(double d) const { return A + B * d + C * std::cos(d) + D * std::sin(d); }
};
template <typename Valid>
double first_root_trig(const Trig& g, const Valid& valid, double w0, double w1, bool skip_open = true) {
  const double ga = g(w0);
  const double shift = (ga <= kGapEps && ga >= -1e-6) ? kGapEps - ga + kGapEps : kGapEps;
  const Trig F{g.A + shift, g.B, g.C, g.D};
  const double R = std::hypot(g.C, g.D);
  // No root where F stays positive over the whole window: |F''| = |C cos d + D sin d| <= R, so
  // F >= F(w0) + F'(w0) t - R t^2 / 2 (t = d - w0), a concave bound whose least value on the
  // window is at an end. Clear of zero by 1e-6 mm (far above round-off), the search below would
  // find no sign change: the same answer without it.
  if (skip_open) {
    const double W = w1 - w0, f0 = ga + shift, df0 = g.B - g.C * std::sin(w0) + g.D * std::cos(w0);
    if (std::min(f0, f0 + df0 * W - 0.5 * R * W * W) > 1e-6) return kInf;
  }
  // Critical points inside (w0, w1), in order.
  double cuts[8];
  int nc = 0;
  if (R > 0 && std::fabs(g.B) < R) {
    const double phi = std::atan2(g.C, g.D), a = std::acos(-g.B / R);
    for (const double base : {-phi + a, -phi - a}) {
      const double k0 = std::ceil((w0 - base) / (2 * kPi)), k1 = std::floor((w1 - base) / (2 * kPi));
      for (double k = k0; k <= k1 && nc < 6; k += 1) {
        const double c = base + 2 * kPi * k;
        if (c > w0 && c < w1) cuts[nc++] = c;
      }
    }
    // At most six values: an insertion sort (std::sort's introsort draws a false -Warray-bounds
    // from GCC 12 on a buffer this small).
    for (int i = 1; i < nc; ++i)
      for (int j = i; j > 0 && cuts[j - 1] > cuts[j]; --j) std::swap(cuts[j - 1], cuts[j]);
  }
  cuts[nc++] = w1;
  double lo = w0, flo = F(w0);
  for (int i = 0; i < nc; ++i) {
    const double hi = cuts[i], fhi = F(hi);
    if (flo > 0 && fhi <= 0) {
      double a = lo, b = hi;
      while (b - a > kRootTolRad) {
        const double m = 0.5 * (a + b);
        if (F(m) > 0) a = m; else b = m;
      }
      if (valid(b)) return b;
    }
    lo = hi, flo = fhi;
  }
  return kInf;
}

// h(d) = a0 + a1 d + a2 d^2 + (b0 + b1 d) cos d + (c0 + c1 d) sin d: the corner pairs' gaps
// while the wheel rolls, in a form whose second derivative is bounded in closed form
// (docs/paper-notes.md §19, "speed"). `first_root_poly` is a branch-and-bound like RootSearch,
// pruning with second-order bounds: on [lo, hi] of width w, h >= h(lo) + h'(lo) t - M t^2 / 2
// (and the same from hi), M >= |h''| there; a concave lower bound positive at both ends proves
// no root. Intervals where h is monotone (h'(lo) + M w < 0) are bisected directly; leaves of
// width kLeafRad as RootSearch does. Decisions depend only on signs of h, a positive multiple
// of the pair's gap plus its shift, so the roots bisected are those of the gap itself.
struct TrigPoly {
  double a0 = 0, a1 = 0, a2 = 0, b0 = 0, b1 = 0, c0 = 0, c1 = 0;
  double value(double d) const {
    return a0 + d * (a1 + a2 * d) + (b0 + b1 * d) * std::cos(d) + (c0 + c1 * d) * std::sin(d);
  }
  void value_slope(double d, double& v, double& dv) const {
    const double c = std::cos(d), s = std::sin(d);
    v = a0 + d * (a1 + a2 * d) + (b0 + b1 * d) * c + (c0 + c1 * d) * s;
    dv = a1 + 2 * a2 * d + b1 * c - (b0 + b1 * d) * s + c1 * s + (c0 + c1 * d) * c;
  }
  // |h''| <= 2|a2| + 2|b1| + |b0| + |b1||d| + 2|c1| + |c0| + |c1||d| for |d| <= dm.
  double curvature_bound(double lo, double hi) const {
    const double dm = std::max(std::fabs(lo), std::fabs(hi));
    return (2 * std::fabs(a2) + 2 * std::fabs(b1) + std::fabs(b0) + std::fabs(b1) * dm + 2 * std::fabs(c1) +
            std::fabs(c0) + std::fabs(c1) * dm) * (1 + 1e-12) + 1e-12;
  }
};
template <typename Valid>
struct PolyRootSearch {
  const TrigPoly& h;
  const Valid& valid;
  double found = kInf;

  double bisect_h(double lo, double hi) const {
    while (hi - lo > kRootTolRad) {
      const double m = 0.5 * (lo + hi);
      if (h.value(m) > 0) lo = m; else hi = m;
    }
    return hi;
  }
  bool accept(double r) {
    if (!valid(r)) return false;
    found = r;
    return true;
  }
  bool leaf(double lo, double hi, double hlo, double hhi) {
    if (hlo > 0 && hhi <= 0) return accept(bisect_h(lo, hi));
    if (hlo > 0 && hhi > 0) {
      const double m = 0.5 * (lo + hi), hm = h.value(m);
      if (hm <= 0) return accept(bisect_h(lo, m));
      const double w = 0.5 * (hi - lo);
      const double a2 = (hlo - 2 * hm + hhi) / (2 * w * w), a1 = (hhi - hlo) / (2 * w);
      if (a2 > 0) {
        const double t = -a1 / (2 * a2);
        if (std::fabs(t) < w && h.value(m + t) <= 0) return accept(bisect_h(lo, m + t));
      }
    }
    return false;
  }
  bool run(double lo, double hi, double hlo, double dlo, double hhi, double dhi) {
    const double w = hi - lo, M = h.curvature_bound(lo, hi);
    const double bend = 0.5 * M * w * w;
    if (hlo > 0 && hlo + std::min(0.0, dlo * w) - bend > 0) return false;  // positive throughout
    if (hhi > 0 && hhi - std::max(0.0, dhi * w) - bend > 0 && hlo > 0) return false;
    if (dlo - M * w > 0) return false;  // increasing: no crossing from > 0 to <= 0
    // Never positive (a convex upper bound <= 0 at both ends): no crossing from > 0 either.
    if (hlo <= 0 && hlo + std::max(0.0, dlo * w) + bend <= 0) return false;
    if (hhi <= 0 && hhi - std::min(0.0, dhi * w) + bend <= 0 && hlo <= 0) return false;
    if (w <= kLeafRad) return leaf(lo, hi, hlo, hhi);
    if (hlo > 0 && hhi <= 0 && dlo + M * w < 0) return accept(bisect_h(lo, hi));  // one crossing
    const double m = 0.5 * (lo + hi);
    double hm, dm;
    h.value_slope(m, hm, dm);
    if (run(lo, m, hlo, dlo, hm, dm)) return true;
    return run(m, hi, hm, dm, hhi, dhi);
  }
};
template <typename Valid>
double first_root_poly(const TrigPoly& h, const Valid& valid, double w0, double w1) {
  PolyRootSearch<Valid> s{h, valid};
  double h0, d0, h1, d1;
  h.value_slope(w0, h0, d0);
  h.value_slope(w1, h1, d1);
  s.run(w0, w1, h0, d0, h1, d1);
  return s.found;
}

}  // namespace

ContactPair pair_of(const Event& e) {
  switch (e.kind) {
    case EvKind::VertexSeg: return {PairKind::VertexLine, e.a, e.b, 1};
    case EvKind::ArcSeg:
    case EvKind::Tangent: return {PairKind::CircleLine, e.a, e.b, 1};
    case EvKind::CornerArc: return {PairKind::CornerCircle, e.a, e.b, e.side};
    case EvKind::CornerLink: return {PairKind::CornerLine, e.a, e.b, e.side};
    default: break;
  }
  return {PairKind::VertexLine, -1, -1, 1};
}

EvKind kind_of(PairKind k) {
  switch (k) {
    case PairKind::VertexLine: return EvKind::VertexSeg;
    case PairKind::CircleLine: return EvKind::ArcSeg;
    case PairKind::CornerCircle: return EvKind::CornerArc;
    case PairKind::CornerLine: return EvKind::CornerLink;
  }
  return EvKind::VertexSeg;
}

// Gap functions (positive = free), at pose p.
double EventSearch::gap_vertex_seg(const PhasePose& p, int v, int s) const {
  const auto& q = geom.segs[static_cast<std::size_t>(s)];
  return planar::dot(q.n, to_world(p, body.vertices[static_cast<std::size_t>(v)].b) - q.seg.a);
}
bool EventSearch::in_seg(const StairSeg& q, Vec2 w) const {
  const double t = planar::dot(q.e, w - q.seg.a);
  return t >= -1e-7 && t <= q.len + 1e-7;
}
double EventSearch::gap_arc_seg(const PhasePose& p, int k, int s) const {
  const auto& q = geom.segs[static_cast<std::size_t>(s)];
  const auto& arc = body.arcs[static_cast<std::size_t>(k)];
  const Vec2 c = to_world(p, arc.centre);
  return planar::dot(q.n, c - q.seg.a) - arc.radius_mm;
}
bool EventSearch::arc_seg_valid(const PhasePose& p, int k, int s) const {
  const auto& q = geom.segs[static_cast<std::size_t>(s)];
  const auto& arc = body.arcs[static_cast<std::size_t>(k)];
  const Vec2 c = to_world(p, arc.centre);
  if (!in_seg(q, c - arc.radius_mm * q.n)) return false;
  const Vec2 dir = planar::rotate_cs(-1.0 * q.n, p.cos_theta, -p.sin_theta);
  return body.arc_covers(k, dir, 1e-9);
}
double EventSearch::gap_corner_arc(const PhasePose& p, int c, int k) const {
  const Vec2 kb = to_body(p, geom.corners[static_cast<std::size_t>(c)].p);
  const auto& arc = body.arcs[static_cast<std::size_t>(k)];
  return planar::norm(kb - arc.centre) - arc.radius_mm;
}
bool EventSearch::corner_arc_valid(const PhasePose& p, int c, int k) const {
  const Vec2 kb = to_body(p, geom.corners[static_cast<std::size_t>(c)].p);
  const auto& arc = body.arcs[static_cast<std::size_t>(k)];
  return body.arc_covers(k, kb - arc.centre, 1e-9);
}
double EventSearch::gap_corner_link(const PhasePose& p, int c, int k) const {
  const Vec2 kb = to_body(p, geom.corners[static_cast<std::size_t>(c)].p);
  const planar::Segment& link = body.links[static_cast<std::size_t>(k)];
  return planar::cross(link.b - link.a, kb - link.a) / link_len[static_cast<std::size_t>(k)];
}
bool EventSearch::corner_link_valid(const PhasePose& p, int c, int k) const {
  const Vec2 kb = to_body(p, geom.corners[static_cast<std::size_t>(c)].p);
  const planar::Segment& link = body.links[static_cast<std::size_t>(k)];
  const double l = link_len[static_cast<std::size_t>(k)];
  const double t = planar::dot(link.b - link.a, kb - link.a) / l;
  return t >= -1e-7 && t <= l + 1e-7;
}

// Signed gap of a contact pair of kind `kind` (positive = free).
double EventSearch::pair_gap(const PhasePose& p, EvKind kind, int a, int b, int side) const {
  switch (kind) {
    case EvKind::VertexSeg: return gap_vertex_seg(p, a, b);
    case EvKind::ArcSeg:
    case EvKind::Tangent: return gap_arc_seg(p, a, b);
    case EvKind::CornerArc: return side * gap_corner_arc(p, b, a);
    case EvKind::CornerLink: return side * gap_corner_link(p, b, a);
    default: return 1.0;
  }
}

bool EventSearch::is_current(EvKind kind, int a, int b) const {
  auto same_kind = [](EvKind x, EvKind y) {
    auto norm_kind = [](EvKind k) { return k == EvKind::Tangent ? EvKind::ArcSeg : k; };
    return norm_kind(x) == norm_kind(y);
  };
  return same_kind(kind, cur_kind) && a == cur_a && b == cur_b;
}

// Pivot phases in closed form. Every point turns clockwise about the pivot P on a circle:
// W(d) = P + rho (cos(psi0 - d), sin(psi0 - d)). Each contact condition is then
// A cos(x) = B or A sin(x) = B in the rotation d (paper's no-slip assumption, section
// "Wheelbase Identification"); the first valid crossing in (0, limit] is kept.
template <typename Consider>
void EventSearch::closed_form_pivot_events(const ClimbPhase& ph, const PhasePose& p0, double limit,
                              Consider&& consider) const {
  const Vec2 P = ph.pivot;
  const double two_pi = 2 * kPi;
  auto norm_d = [&](double d) {
    d = planar::wrap_2pi(d);
    return d > two_pi - 1e-12 ? 0.0 : d;
  };
  const double reach = 2.0 * body.r_max + 1.0;
  const int n_arcs = static_cast<int>(body.arcs.size()), n_links = static_cast<int>(body.links.size());
  // Decreasing crossing of g(d) = k0 + rho cos(psi0 - d - nu): the solution with
  // sin(psi0 - d - nu) < 0, i.e. psi0 - d - nu = -acos(c).
  auto line_crossing = [&](Vec2 w0, Vec2 n, Vec2 a, double offset) -> double {
    const Vec2 v = w0 - P;
    const double rho = planar::norm(v);
    if (rho < 1e-12) return kInf;
    const double c = (offset - planar::dot(n, P - a)) / rho;
    if (c < -1 || c > 1) return kInf;
    const double psi0 = std::atan2(v.y, v.x), nu = std::atan2(n.y, n.x);
    const double d = norm_d(psi0 - nu + std::acos(c));
    // A pair touching now and separating has its decreasing root a full turn away.
    if (d < 1e-12 && planar::dot(n, w0 - a) - offset > -kGapEps &&
        std::sin(psi0 - nu) >= 0) return kInf;
    return d;
  };
  for (int sgi = 0; sgi < static_cast<int>(geom.segs.size()); ++sgi) {
    const auto& q = geom.segs[static_cast<std::size_t>(sgi)];
    if (planar::distance(P, q.seg) > reach) continue;
    for (int v = 0; v < static_cast<int>(body.vertices.size()); ++v) {
      if (is_current(EvKind::VertexSeg, v, sgi)) continue;
      const double d = line_crossing(to_world(p0, body.vertices[static_cast<std::size_t>(v)].b), q.n, q.seg.a, 0.0);
      if (d <= limit && in_seg(q, to_world(pose_at(ph, d), body.vertices[static_cast<std::size_t>(v)].b)))
        consider({d, EvKind::VertexSeg, v, sgi, 1});
    }
    for (int k = 0; k < n_arcs; ++k) {
      if (cur_kind == EvKind::CornerArc && k == cur_a) {
        const auto& c = geom.corners[static_cast<std::size_t>(cur_b)];
        if (sgi == c.tread || sgi == c.riser) continue;  // touchdown handled above
      }
      // An arc's own end vertex pivoting on a face: the arc's touchdown is the Tangent event.
      if (cur_kind == EvKind::VertexSeg && sgi == cur_b && body.vertices[static_cast<std::size_t>(cur_a)].arc == k)
        continue;
      const auto& arc = body.arcs[static_cast<std::size_t>(k)];
      const double d = line_crossing(to_world(p0, arc.centre), q.n, q.seg.a, arc.radius_mm);
      if (d <= limit && arc_seg_valid(pose_at(ph, d), k, sgi)) consider({d, EvKind::ArcSeg, k, sgi, 1});
    }
  }
  for (int ci = 0; ci < static_cast<int>(geom.corners.size()); ++ci) {
    const Vec2 K = geom.corners[static_cast<std::size_t>(ci)].p;
    if (planar::norm(K - P) > reach) continue;
    const Vec2 D = P - K;
    const double delta = planar::norm(D), beta = std::atan2(D.y, D.x);
    // Arcs and links interleaved (arc k, then link k): the order in which equal roots are kept.
    for (int k = 0; k < std::max(n_arcs, n_links); ++k) {
      // Corner on the arc's circle: |C(d) - K| = r with C(d) on a circle about P (r: this
      // arc's radius): delta rho cos(theta - beta) = (r^2 - delta^2 - rho^2) / 2, theta = psi_c - d.
      if (k < n_arcs && !is_current(EvKind::CornerArc, k, ci) && delta > 1e-12) {
        const auto& arc = body.arcs[static_cast<std::size_t>(k)];
        const Vec2 v = to_world(p0, arc.centre) - P;
        const double rho = planar::norm(v), psic = std::atan2(v.y, v.x);
        if (rho > 1e-12) {
          const double r = arc.radius_mm;
          const double c = (r * r - delta * delta - rho * rho) / (2 * delta * rho);
          if (c >= -1 && c <= 1) {
            const double g0 = gap_corner_arc(p0, ci, k);
            for (double sgn : {1.0, -1.0}) {
              double d = norm_d(psic - (beta + sgn * std::acos(c)));
              if (d < 1e-12 && std::fabs(g0) < 1e-9) continue;  // the touch we start from
              if (d <= limit && corner_arc_valid(pose_at(ph, d), ci, k)) {
                consider({d, EvKind::CornerArc, k, ci, g0 >= 0 ? 1 : -1});
              }
            }
          }
        }
      }
      // Corner on the link's line (body frame, through the link's start a along e): the corner
      // turns counter-clockwise about the pivot's body point p, K(d) = p + R(d) w, and
      // cross(e, p - a + R(d) w) = 0 is |w| sin(omega + d - epsilon) = -cross(e, p - a).
      if (k < n_links && !is_current(EvKind::CornerLink, k, ci)) {
        const planar::Segment& link = body.links[static_cast<std::size_t>(k)];
        const Vec2 e0 = link.b - link.a;
        const Vec2 e = (1.0 / planar::norm(e0)) * e0;
        const Vec2 pb = to_body(p0, P), w = to_body(p0, K) - pb;
        const double wl = planar::norm(w);
        if (wl > 1e-12) {
          const double sv = -planar::cross(e, pb - link.a) / wl;
          if (sv >= -1 && sv <= 1) {
            const double om = std::atan2(w.y, w.x), ep = std::atan2(e.y, e.x);
            const double g0 = gap_corner_link(p0, ci, k);
            const double a0 = std::asin(sv);
            for (double x : {a0, kPi - a0}) {
              double d = norm_d(x - om + ep);
              if (d < 1e-12 && std::fabs(g0) < 1e-9) continue;
              if (d <= limit && corner_link_valid(pose_at(ph, d), ci, k))
                consider({d, EvKind::CornerLink, k, ci, g0 >= 0 ? 1 : -1});
            }
          }
        }
      }
    }
  }
}

// One window [w0, w1] of the root-isolated search: the pose at its start, the general speed
// bound V and, while rolling, the per-pair bounds of the body's vertices and arc centres.
struct EventSearch::Window {
  double w0 = 0, w1 = 0, V = 0;
  PhasePose pw;
  const std::vector<double>& v_vertex;
  const std::vector<double>& v_arc;
  double cos_start = 1, sin_start = 0;  // of ph.theta_start_rad, computed once per phase
};

void EventSearch::keep_earliest(Event& best, const Event& e) {
  if (e.d < best.d - 1e-12) best = e;
}

// Closed-form events of the current contact: rolling off the end of the arc or of the face;
// while pivoting, an arc through the pivot becoming tangent to a segment through it.
void EventSearch::current_contact_events(const ClimbPhase& ph, const PhasePose& p0, Event& best) const {
  if ((ph.motion == MotionKind::Roll)) {
    // The contact runs counter-clockwise along the arc at 1 rad per rad of rotation.
    const auto& arc = body.arcs[static_cast<std::size_t>(cur_a)];
    const auto& q = geom.segs[static_cast<std::size_t>(cur_b)];
    const Vec2 dir = planar::rotate_cs(-1.0 * q.n, p0.cos_theta, -p0.sin_theta);
    // A whole circle (the hub plate) has no end to roll off.
    if (!body.closed_arc(cur_a)) {
      double off = arc.offset_of(std::atan2(dir.y, dir.x));
      if (off > arc.sweep_rad + 1e-9) off = 0;  // numerically just before the start
      keep_earliest(best, {std::max(0.0, arc.sweep_rad - off), EvKind::ArcEnd, cur_a, cur_b, 1});
    }
    // The contact runs along the face at the arc's radius per rad.
    const Vec2 c0 = to_world(p0, arc.centre);
    const double t = planar::dot(q.e, c0 - arc.radius_mm * q.n - q.seg.a);
    keep_earliest(best, {std::max(0.0, (q.len - t) / arc.radius_mm), EvKind::SegEnd, cur_a, cur_b, 1});
    return;
  }
  // Pivot: an arc through the pivot becomes tangent to a segment through the pivot when
  // the direction (arc centre - pivot), which turns clockwise at 1 rad/rad, is the
  // segment's normal.
  auto tangency = [&](int k, int s) {
    const Vec2 c = to_world(p0, body.arcs[static_cast<std::size_t>(k)].centre);
    const Vec2 v = c - ph.pivot;
    const Vec2 n = geom.segs[static_cast<std::size_t>(s)].n;
    double d = planar::wrap_2pi(std::atan2(v.y, v.x) - std::atan2(n.y, n.x));
    if (d > 2 * kPi - 1e-10) d = 0;
    // Only when the arc continues counter-clockwise from the pivot point (it will then
    // roll forward): the pivot is not the arc's counter-clockwise end.
    const auto& arc = body.arcs[static_cast<std::size_t>(k)];
    const Vec2 pb = to_body(p0, ph.pivot) - arc.centre;
    const double off = arc.offset_of(std::atan2(pb.y, pb.x));
    const bool at_ccw_end = std::fabs(off - arc.sweep_rad) < 1e-9;
    if (!at_ccw_end) keep_earliest(best, {d, EvKind::Tangent, k, s, 1});
  };
  if (cur_kind == EvKind::CornerArc) {
    const auto& c = geom.corners[static_cast<std::size_t>(cur_b)];
    tangency(cur_a, c.tread);
    tangency(cur_a, c.riser);
  } else if (cur_kind == EvKind::VertexSeg) {
    const auto& v = body.vertices[static_cast<std::size_t>(cur_a)];
    if (v.arc >= 0) tangency(v.arc, cur_b);
  }
}

// A bound on |d gap / d d| of one pair over the window (derivation in events.hpp).
// Generally 3 R + 2 (V). While rolling, the wheel turns at 1 rad/rad about the rolling
// contact ic, and a body point b is |R (b - c_roll) + r_c n| <= |b - c_roll| + r_c from ic
// for all d (c_roll, r_c: the rolling arc's centre, body frame, and radius); a fixed corner
// K moves in the body frame at |K - ic|, and ic moves at r_c per rad. Pruning with a smaller
// valid bound visits fewer intervals and finds the same first root (the same leaves are
// bisected).
double EventSearch::lipschitz(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b) const {
  if (ph.motion != MotionKind::Roll) return w.V;
  double v = w.V;
  if (kind == EvKind::VertexSeg) v = w.v_vertex[static_cast<std::size_t>(a)];
  else if (kind == EvKind::ArcSeg || kind == EvKind::CornerArc) v = w.v_arc[static_cast<std::size_t>(a)];
  else if (kind == EvKind::CornerLink)
    v = (planar::norm(geom.corners[static_cast<std::size_t>(b)].p - w.pw.ic) + ph.roll_radius_mm * (w.w1 - w.w0)) *
            (1 + 1e-9) +
        1e-9;
  return std::min(w.V, v);
}

// Rolling, a vertex or an arc against a face: the vertex or the arc's centre q moves as
// c0 + r d u + R(theta0 - d)(q - c_b), so its height over the face's line is
// A + B d + C cos d + D sin d (first_root_trig).
double EventSearch::rolling_trig_root(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b) const {
  auto roll_trig = [&](Vec2 q_body, const StairSeg& q, double offset) {
    const Vec2 q0 = planar::rotate_cs(q_body - ph.arc_centre_body, w.cos_start, w.sin_start);
    return Trig{planar::dot(q.n, ph.roll_centre_start - q.seg.a) - offset,
                ph.roll_radius_mm * planar::dot(q.n, ph.roll_dir), planar::dot(q.n, q0), planar::cross(q.n, q0)};
  };
  const auto& q = geom.segs[static_cast<std::size_t>(b)];
  if (kind == EvKind::VertexSeg) {
    const Vec2 vb = body.vertices[static_cast<std::size_t>(a)].b;
    return first_root_trig(roll_trig(vb, q, 0.0), [&](double x) { return in_seg(q, to_world(pose_at(ph, x), vb)); }, w.w0, w.w1,
                           proven_skips);
  }
  const auto& arc = body.arcs[static_cast<std::size_t>(a)];
  return first_root_trig(roll_trig(arc.centre, q, arc.radius_mm), [&](double x) { return arc_seg_valid(pose_at(ph, x), a, b); },
                         w.w0, w.w1, proven_skips);
}

// Rolling, a corner against an arc or a link: the gap is a polynomial in d, cos d and sin d
// (first_root_poly).
double EventSearch::rolling_poly_root(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b, int side) const {
  const Vec2 K = geom.corners[static_cast<std::size_t>(b)].p;
  const Vec2 U = K - ph.roll_centre_start, u = ph.roll_dir;
  const double r = ph.roll_radius_mm;
  // The pair's raw gap at the window start decides its shift, as in first_root.
  const PhasePose pw0 = pose_at(ph, w.w0);
  TrigPoly h;
  if (kind == EvKind::CornerArc) {
    const auto& arc = body.arcs[static_cast<std::size_t>(a)];
    const double ga = side * gap_corner_arc(pw0, b, a);
    const double shift = (ga <= kGapEps && ga >= -1e-6) ? kGapEps - ga + kGapEps : kGapEps;
    // |K - c_k(d)|^2 with c_k(d) = c0 + r d u + R(-d) q0 (q0: the arc's centre from the
    // rolling centre, world, at d = 0); f <= 0  <=>  side (|K - c_k|^2 - (r_k - side shift)^2) <= 0.
    const Vec2 q0 = planar::rotate_cs(arc.centre - ph.arc_centre_body, w.cos_start, w.sin_start);
    const double re = arc.radius_mm - side * shift;
    h = {side * (planar::dot(U, U) + planar::dot(q0, q0) - re * re), side * (-2 * r * planar::dot(U, u)), side * r * r,
         side * (-2 * planar::dot(U, q0)), side * (2 * r * planar::dot(u, q0)), side * (-2 * planar::cross(U, q0)),
         side * (2 * r * planar::cross(u, q0))};
    return first_root_poly(h, [&](double x) { return corner_arc_valid(pose_at(ph, x), b, a); }, w.w0, w.w1);
  }
  const planar::Segment& link = body.links[static_cast<std::size_t>(a)];
  const Vec2 e = link.b - link.a;
  const double el = link_len[static_cast<std::size_t>(a)];
  const double ga = side * gap_corner_link(pw0, b, a);
  const double shift = (ga <= kGapEps && ga >= -1e-6) ? kGapEps - ga + kGapEps : kGapEps;
  // |e| (gap + shift): cross(e, c_b - a) + cross(R(-d) e0, U - r d u), e0 = R(theta0) e.
  const Vec2 e0 = planar::rotate_cs(e, w.cos_start, w.sin_start);
  h = {side * planar::cross(e, ph.arc_centre_body - link.a) + shift * el, 0, 0, side * planar::cross(e0, U),
       side * (-r * planar::cross(e0, u)), side * planar::dot(e0, U), side * (-r * planar::dot(e0, u))};
  return first_root_poly(h, [&](double x) { return corner_link_valid(pose_at(ph, x), b, a); }, w.w0, w.w1);
}

// Any phase, any pair: the Lipschitz branch-and-bound on the pair's gap (first_root).
double EventSearch::bounded_root(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b, int side) const {
  std::function<double(double)> f;
  std::function<bool(double)> valid;
  if (kind == EvKind::VertexSeg) {
    f = [&, a, b](double d) { return gap_vertex_seg(pose_at(ph, d), a, b) ; };
    valid = [&, a, b](double d) {
      return in_seg(geom.segs[static_cast<std::size_t>(b)],
                    to_world(pose_at(ph, d), body.vertices[static_cast<std::size_t>(a)].b));
    };
  } else if (kind == EvKind::ArcSeg) {
    f = [&, a, b](double d) { return gap_arc_seg(pose_at(ph, d), a, b) ; };
    valid = [&, a, b](double d) { return arc_seg_valid(pose_at(ph, d), a, b); };
  } else if (kind == EvKind::CornerArc) {
    f = [&, a, b, side](double d) { return side * gap_corner_arc(pose_at(ph, d), b, a) ; };
    valid = [&, a, b](double d) { return corner_arc_valid(pose_at(ph, d), b, a); };
  } else {
    f = [&, a, b, side](double d) { return side * gap_corner_link(pose_at(ph, d), b, a) ; };
    valid = [&, a, b](double d) { return corner_link_valid(pose_at(ph, d), b, a); };
  }
  return first_root(f, valid, w.w0, w.w1, lipschitz(ph, w, kind, a, b));
}

// The first new contact of one pair in the window, kept when earliest (the pair in force is
// left out).
void EventSearch::pair_event(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b, int side, Event& best) const {
  if (is_current(kind, a, b)) return;
  if (proven_skips && ph.motion == MotionKind::Roll) {
    // A gap that cannot close within the window at the pair's speed bound (`lipschitz`, from
    // the window's start pose, 1e-6 mm clear) has no root there: the closed forms below would
    // find none.
    double g0 = 0;
    switch (kind) {
      case EvKind::VertexSeg: g0 = gap_vertex_seg(w.pw, a, b); break;
      case EvKind::ArcSeg: g0 = gap_arc_seg(w.pw, a, b); break;
      case EvKind::CornerArc: g0 = side * gap_corner_arc(w.pw, b, a); break;
      case EvKind::CornerLink: g0 = side * gap_corner_link(w.pw, b, a); break;
      default: g0 = -kInf;
    }
    if (g0 - lipschitz(ph, w, kind, a, b) * (w.w1 - w.w0) > 1e-6) return;
  }
  double d = kInf;
  if (ph.motion == MotionKind::Roll && (kind == EvKind::VertexSeg || kind == EvKind::ArcSeg)) d = rolling_trig_root(ph, w, kind, a, b);
  else if (ph.motion == MotionKind::Roll && (kind == EvKind::CornerArc || kind == EvKind::CornerLink))
    d = rolling_poly_root(ph, w, kind, a, b, side);
  else d = bounded_root(ph, w, kind, a, b, side);
  if (d < kInf) keep_earliest(best, {d, kind, a, b, side});
}

// Every pair within reach of the hub at the window start: vertices and arcs against faces,
// then corners against arcs and links.
void EventSearch::window_events(const ClimbPhase& ph, const Window& w, Event& best) const {
  const PhasePose& pw = w.pw;
  const double reach = 1.5 * body.r_max + 1.0;
  for (int s = 0; s < static_cast<int>(geom.segs.size()); ++s) {
    const auto& q = geom.segs[static_cast<std::size_t>(s)];
    if (planar::distance(pw.hub, q.seg) > reach) continue;
    for (int v = 0; v < static_cast<int>(body.vertices.size()); ++v) {
      // The rolling arc's own ends meet its line only at the closed-form ArcEnd event.
      if ((ph.motion == MotionKind::Roll) && s == cur_b && body.vertices[static_cast<std::size_t>(v)].arc == cur_a)
        continue;
      pair_event(ph, w, EvKind::VertexSeg, v, s, 1, best);
    }
    for (int k = 0; k < static_cast<int>(body.arcs.size()); ++k) {
      // Tangency of the pivoting arc to the pivot's own segments is closed-form above.
      if (!(ph.motion == MotionKind::Roll) && cur_kind == EvKind::CornerArc && k == cur_a) {
        const auto& c = geom.corners[static_cast<std::size_t>(cur_b)];
        if (s == c.tread || s == c.riser) continue;
      }
      if (!(ph.motion == MotionKind::Roll) && cur_kind == EvKind::VertexSeg && s == cur_b &&
          body.vertices[static_cast<std::size_t>(cur_a)].arc == k)
        continue;
      pair_event(ph, w, EvKind::ArcSeg, k, s, 1, best);
    }
  }
  for (int c = 0; c < static_cast<int>(geom.corners.size()); ++c) {
    const Vec2 cp = geom.corners[static_cast<std::size_t>(c)].p;
    if (planar::norm(cp - pw.hub) > reach) continue;
    // Which side of the corner a feature starts on; a zero gap is resolved by a step ahead.
    auto side_of = [&](auto gap) {
      const double g0 = gap(pw);
      if (g0 > 1e-9) return 1;
      if (g0 < -1e-9) return -1;
      return gap(pose_at(ph, w.w0 + 1e-6)) >= 0 ? 1 : -1;
    };
    // Arcs and links interleaved, as in the closed forms.
    const int n_arcs = static_cast<int>(body.arcs.size()), n_links = static_cast<int>(body.links.size());
    for (int k = 0; k < std::max(n_arcs, n_links); ++k) {
      if (k < n_arcs)
        pair_event(ph, w, EvKind::CornerArc, k, c, side_of([&](const auto& pose) { return gap_corner_arc(pose, c, k); }), best);
      if (k < n_links)
        pair_event(ph, w, EvKind::CornerLink, k, c, side_of([&](const auto& pose) { return gap_corner_link(pose, c, k); }), best);
    }
  }
}

// Earliest event of phase `ph` in (0, d_limit]; returns Event with d = inf if none. Three
// steps: the current contact's own events in closed form; pivots' new contacts in closed
// form; otherwise new contacts root-isolated window by window.
Event EventSearch::next_event(const ClimbPhase& ph, double d_limit) const {
  Event best;
  const PhasePose p0 = pose_at(ph, 0.0);
  current_contact_events(ph, p0, best);
  const double limit = std::min(d_limit, best.d);

  if (!(ph.motion == MotionKind::Roll) && closed_form_pivots) {
    closed_form_pivot_events(ph, p0, limit, [&](Event e) { keep_earliest(best, e); });
    return best;
  }

  // Rolling: the per-pair speed bounds of the body's points (see `lipschitz`).
  std::vector<double> v_vertex, v_arc;
  if (ph.motion == MotionKind::Roll) {
    const Vec2 cr = ph.arc_centre_body;
    const double rr = ph.roll_radius_mm;
    for (const auto& vx : body.vertices) v_vertex.push_back((planar::norm(vx.b - cr) + rr) * (1 + 1e-9) + 1e-9);
    for (const auto& arc : body.arcs) v_arc.push_back((planar::norm(arc.centre - cr) + rr) * (1 + 1e-9) + 1e-9);
  }
  const double V = 3.0 * body.reach_mm + 2.0;
  const double c0 = std::cos(ph.theta_start_rad), s0 = std::sin(ph.theta_start_rad);
  for (double w0 = 0; w0 < limit; w0 += kWindowRad) {
    const double w1 = std::min(limit, w0 + kWindowRad);
    window_events(ph, Window{w0, w1, V, pose_at(ph, w0), v_vertex, v_arc, c0, s0}, best);
    if (best.d <= w1) break;
  }
  return best;
}

double first_crossing(const std::function<double(double)>& f, double a, double b, double step, double tol) {
  if (!(b > a)) return kInf;
  double lo = a, flo = f(a);
  if (!(flo > 0)) return a;
  auto refine = [&](double x0, double x1) {
    while (x1 - x0 > tol) {
      const double m = 0.5 * (x0 + x1);
      if (f(m) > 0) x0 = m; else x1 = m;
    }
    return x1;
  };
  double fprev = flo, xprev = lo;
  bool have_prev = false;
  while (lo < b) {
    const double hi = std::min(b, lo + step), fhi = f(hi);
    if (!(fhi > 0)) return refine(lo, hi);
    // A dip between samples: the parabola through (xprev, lo, hi).
    if (have_prev) {
      const double h1 = lo - xprev, h2 = hi - lo;
      const double s1 = (flo - fprev) / h1, s2 = (fhi - flo) / h2;
      const double c2 = (s2 - s1) / (h1 + h2);
      if (c2 > 0) {
        const double xm = 0.5 * (xprev + lo) - s1 / (2 * c2);  // vertex
        if (xm > xprev && xm < hi) {
          const double fm = f(xm);
          if (!(fm > 0)) return refine(xm < lo ? xprev : lo, xm);
        }
      }
    }
    xprev = lo, fprev = flo, have_prev = true;
    lo = hi, flo = fhi;
  }
  return kInf;
}

}  // namespace wheelleg::climb
