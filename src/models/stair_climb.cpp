// One SWhegPro3 wheel climbing a stair (paper, "Wheelbase Identification"; docs/paper-notes.md
// §10 and §15). The driver: phases, transitions between contacts, output samples, steady
// state and the spoke-riser clearance. Contact geometry and forces live in climb/contact,
// the event search in climb/events, the steady-state analysis in climb/steady.
#include "wheelleg/models/stair_climb.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "wheelleg/models/climb/events.hpp"
#include "wheelleg/models/climb/steady.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

using planar::Vec2;
using namespace climb;

std::string to_string(ContactModel m) { return m == ContactModel::Rigid ? "rigid" : "friction"; }

std::string ClimbResult::verdict() const {
  if (status != "ok") return "cannot_climb";
  return steady ? "ok" : "no_steady_state";
}

namespace {


// Sampling steps of the bracketed searches (events.hpp, first_crossing): force limits along a
// pivot or roll, a double slide, a drop. Roots are then bisected to the tolerances below.
constexpr double kForceStepRad = 0.02;
constexpr double kSlideStepRad = 0.002;
constexpr double kDropStepMm = 0.25;
constexpr double kAngleTolRad = 1e-11;
constexpr double kDropTolMm = 1e-10;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << std::fixed << v;
  std::string s = os.str();
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

ContactInfo info_of(const Scene& sc, const ContactPair& p, bool rolling) {
  return {sc.wheel_part(p), sc.spoke(p), sc.stair_part(p), sc.stair_step(p), rolling};
}

bool on_riser(const Scene& sc, const ContactPair& p) {
  return (p.kind == PairKind::VertexLine || p.kind == PairKind::CircleLine) &&
         sc.stair.segs[ix(p.stair)].part == StairPart::Riser;
}

WheelPose wp(const PhasePose& p) { return {p.hub, p.theta_rad, p.cos_theta, p.sin_theta}; }

// Side of a corner pair from the stair's own geometry: the solid at a nosing lies forward and
// down, along s = (1, -1) / sqrt 2. The pair's side is +1 when the solid lies outside the arc's
// circle (left of the link), i.e. where the corner was before it touched. Robust where the
// gap itself is zero.
int corner_side(const Scene& sc, const WheelPose& p, const ContactPair& q) {
  const Vec2 K = sc.stair.corners[ix(q.stair)].p;
  const Vec2 s{1.0, -1.0};
  if (q.kind == PairKind::CornerCircle)
    return planar::dot(K - climb::to_world(p, sc.wheel.arcs[ix(q.wheel)].centre), s) >= 0 ? 1 : -1;
  const planar::Segment& link = sc.wheel.links[ix(q.wheel)];
  return planar::cross(planar::rotate(link.b - link.a, p.theta_rad), s) >= 0 ? 1 : -1;
}
int side_at(const Scene& sc, const WheelPose& p, ContactPair q) {
  const double g = sc.gap(p, q);  // with side +1
  if (std::fabs(g) > 1e-6) return g >= 0 ? 1 : -1;
  return corner_side(sc, p, q);
}

// Every contact pair whose stair part lies within `reach` of the hub, corner pairs sided at
// pose `sided`.
std::vector<ContactPair> pairs_near(const Scene& sc, Vec2 hub, double reach, const WheelPose& sided) {
  std::vector<ContactPair> out;
  for (int s = 0; s < static_cast<int>(sc.stair.segs.size()); ++s) {
    if (planar::distance(hub, sc.stair.segs[ix(s)].seg) > reach) continue;
    for (int v = 0; v < static_cast<int>(sc.wheel.vertices.size()); ++v) out.push_back({PairKind::VertexLine, v, s, 1});
    for (int k = 0; k < static_cast<int>(sc.wheel.arcs.size()); ++k) out.push_back({PairKind::CircleLine, k, s, 1});
  }
  const int n_arcs = static_cast<int>(sc.wheel.arcs.size()), n_links = static_cast<int>(sc.wheel.links.size());
  for (int c = 0; c < static_cast<int>(sc.stair.corners.size()); ++c) {
    if (planar::norm(sc.stair.corners[ix(c)].p - hub) > reach) continue;
    // Arc k, then link k (the order in which the transitions try them).
    for (int k = 0; k < std::max(n_arcs, n_links); ++k)
      for (PairKind kind : {PairKind::CornerCircle, PairKind::CornerLine}) {
        if (k >= (kind == PairKind::CornerCircle ? n_arcs : n_links)) continue;
        ContactPair p{kind, k, c, 1};
        p.side = side_at(sc, sided, p);
        out.push_back(p);
      }
  }
  return out;
}

// The climb in progress.
struct Climber {
  const Pro3Wheel& wheel;
  const ClimbOptions& opt;
  StairProfile st;
  Scene scene;
  EventSearch search;
  double pitch;  // wheel rotation per spoke: one step of a steady climb
  bool friction;
  ClimbResult& res;
  std::vector<ContactPair> current;  // pairs in force: 1 (pivot, roll, drop) or 2 (double slide)

  Climber(const Pro3Wheel& w, const ClimbOptions& o, const StairProfile& s, ClimbResult& r)
      : wheel(w), opt(o), st(s), scene{wheel_features(w), build_stair(s)}, search(scene, o.closed_form_pivots),
        pitch(w.spoke_pitch_rad()), friction(o.contact == ContactModel::Friction), res(r) {}

  void stop(const std::string& jam, const std::string& why, Vec2 hub, int step) {
    res.status = "cannot_climb";
    res.jam = jam;
    res.reason = why;
    res.where_x_mm = hub.x;
    res.where_step = step;
  }

  // ---------------------------------------------------------------- phase construction

  // A single-contact phase on pair `q` at pose `pe` (pivot about it, or roll when an arc is
  // tangent to a face). Returns false when `q` cannot be a single contact here.
  ClimbPhase single_phase(const PhasePose& pe, double phi, const ContactPair& q) const {
    ClimbPhase nx;
    nx.phi_start_rad = phi;
    nx.hub_start = pe.hub;
    nx.theta_start_rad = pe.theta_rad;
    nx.pair = q;
    if (q.kind == PairKind::CircleLine) {
      const auto& seg = scene.stair.segs[ix(q.stair)];
      const auto& arc = scene.wheel.arcs[ix(q.wheel)];
      const Vec2 c = climb::to_world(wp(pe), arc.centre);
      nx.motion = MotionKind::Roll;
      nx.contact = info_of(scene, q, true);
      nx.roll_dir = {seg.n.y, -seg.n.x};
      // Snap the centre onto the line's offset (removes the root tolerance).
      nx.roll_centre_start = c - (planar::dot(seg.n, c - seg.seg.a) - arc.radius_mm) * seg.n;
      nx.arc_centre_body = arc.centre;
      nx.roll_radius_mm = arc.radius_mm;
    } else {
      nx.motion = MotionKind::Pivot;
      nx.contact = info_of(scene, q, false);
      nx.pivot = q.kind == PairKind::VertexLine ? climb::to_world(wp(pe), scene.wheel.vertices[ix(q.wheel)].b)
                                                : scene.stair.corners[ix(q.stair)].p;
    }
    return nx;
  }

  // The vertex at the counter-clockwise end of arc k.
  int arc_end_vertex(int k) const {
    const Vec2 endb = scene.wheel.arcs[ix(k)].end_point();
    int vi = -1;
    for (int v = 0; v < static_cast<int>(scene.wheel.vertices.size()); ++v)
      if (planar::norm(scene.wheel.vertices[ix(v)].b - endb) < 1e-9) vi = v;
    return vi;
  }

  // Friction check of a single sticking contact at a pose.
  ModeCheck stick_check(const PhasePose& p, const ContactPair& q) const {
    return check_stick(p.hub, scene.frame(wp(p), q), opt.loads);
  }

  // Hub velocity and slip speeds of a double slide at a pose; false when degenerate.
  bool slide_kinematics(const PhasePose& p, const ContactPair& a, const ContactPair& b, Vec2& v, double& sa,
                        double& sb) const {
    const auto fa = scene.frame(wp(p), a), fb = scene.frame(wp(p), b);
    if (!double_slide_velocity(p.hub, fa, fb, v)) return false;
    sa = planar::dot(fa.tangent, point_velocity(p.hub, v, fa.point));
    sb = planar::dot(fb.tangent, point_velocity(p.hub, v, fb.point));
    return true;
  }

  ModeCheck slide_check(const PhasePose& p, const ContactPair& a, double sa, const ContactPair& b, double sb) const {
    return check_slide(p.hub, scene.frame(wp(p), a), sa, scene.frame(wp(p), b), sb, opt.loads);
  }

  // side * (m . n): m the unit direction from nosing `corner` to the centre of the arc of
  // circle-line pair `q`, n the normal of the nosing's other face (0: the arc is tangent to
  // q's face at the nosing).
  double corner_tangent_margin(const WheelPose& p, const ContactPair& q, int corner, int side) const {
    const auto& c = scene.stair.corners[ix(corner)];
    const Vec2 m = climb::to_world(p, scene.wheel.arcs[ix(q.wheel)].centre) - c.p;
    const int other = q.stair == c.tread ? c.riser : c.tread;
    return side * planar::dot(m, scene.stair.segs[ix(other)].n) / planar::norm(m);
  }

  // A pair not part of the new motion must come free: its gap a little later must not close.
  // Checked at 1e-6 rad of turn (or mm of drop), and again at 1e-4 where the pair's closest
  // points lie on both features: a pair that only grazes at first order (an arc tangent to a
  // face at the point the wheel now pivots about, as the nearly closed pivoted wheel meets a
  // nosing) penetrates at second order, by ~1e-6 mm at 1e-4 but only ~1e-10 mm at 1e-6. (An
  // arc's circle beyond the arc's end, e.g. while the wheel pivots on the tip, is no feature.)
  bool separates(const ClimbPhase& nx, const ContactPair& o) const {
    const PhasePose p = pose_at(nx, 1e-6);
    if (!(search.pair_gap(p, kind_of(o.kind), o.wheel, o.stair, o.side) >= -1e-9)) return false;
    const PhasePose q = pose_at(nx, 1e-4);
    return search.pair_gap(q, kind_of(o.kind), o.wheel, o.stair, o.side) >= -1e-9 || !scene.valid(wp(q), o);
  }

  std::optional<ClimbPhase> double_phase(const PhasePose& pe, double phi, const ContactPair& a,
                                         const ContactPair& b, std::string& why) const {
    ClimbPhase nx;
    nx.phi_start_rad = phi;
    nx.hub_start = pe.hub;
    nx.theta_start_rad = pe.theta_rad;
    nx.motion = MotionKind::DoubleSlide;
    nx.pair = a;
    nx.pair2 = b;
    nx.contact = info_of(scene, a, false);
    nx.contact2 = info_of(scene, b, false);
    nx.constraints = {slide_constraint(scene, a), slide_constraint(scene, b)};
    nx.branch = branch_of(nx.constraints, pe.theta_rad, pe.hub);
    // The closed-form hub must be the pose we are at.
    Vec2 h;
    if (!solve_slide_hub(nx.constraints, pe.theta_rad, nx.branch, h) || planar::norm(h - pe.hub) > 1e-6) {
      why = "the two contact equations have no common solution here";
      return std::nullopt;
    }
    Vec2 v;
    double sa = 0, sb = 0;
    if (!slide_kinematics(pe, a, b, v, sa, sb)) {
      why = "the two contacts cannot both be kept (parallel normals)";
      return std::nullopt;
    }
    // At a slip reversal one slip speed is zero: its direction is the one just ahead.
    if (std::fabs(sa) < 1e-9 || std::fabs(sb) < 1e-9) {
      const PhasePose ahead = pose_at(nx, 1e-6);
      double sa1 = 0, sb1 = 0;
      if (!slide_kinematics(ahead, a, b, v, sa1, sb1)) sa1 = sb1 = 0;
      if (std::fabs(sa) < 1e-9) sa = sa1;
      if (std::fabs(sb) < 1e-9) sb = sb1;
    }
    if (std::fabs(sa) < 1e-12 || std::fabs(sb) < 1e-12) {
      why = "one contact would have to stick while the other slides";
      return std::nullopt;
    }
    const ModeCheck m = slide_check(pe, a, sa, b, sb);
    if (!m.admissible) {
      why = m.torque_ok ? "sliding on both needs a negative normal force" : "sliding on both needs more torque than the motor has";
      return std::nullopt;
    }
    nx.slip_sign = {sa > 0 ? 1.0 : -1.0, sb > 0 ? 1.0 : -1.0};
    return nx;
  }

  ClimbPhase drop_phase(const PhasePose& pe, double phi, const ContactPair& q) const {
    ClimbPhase nx;
    nx.phi_start_rad = nx.phi_end_rad = phi;
    nx.hub_start = pe.hub;
    nx.theta_start_rad = pe.theta_rad;
    nx.motion = MotionKind::Drop;
    nx.pair = q;
    nx.contact = info_of(scene, q, false);
    nx.drop_dir = {0, -1};
    return nx;
  }

  // ---------------------------------------------------------------- events of a phase

  struct Ending {
    enum Kind { None, Contact, Slip, Torque, Lift, SlipReverse, FeatureEnd, Singular } kind = None;
    double d = kInf;
    Event ev;          // Contact: the event (pair or ArcEnd / SegEnd / Tangent)
    int which = -1;    // Lift / SlipReverse / FeatureEnd: index into `current`
  };

  // Force limits along a pivot or roll (friction model): the stick margin and the torque
  // margin, bracketed; the phase statistics from the same samples.
  Ending single_force_ending(ClimbPhase& ph, double limit) const {
    Ending e;
    const ContactPair q = current.front();
    auto margins = [&](double d, bool record) {
      const PhasePose p = pose_at(ph, d);
      const ModeCheck m = stick_check(p, q);
      if (record && m.admissible) {
        ph.max_friction_ratio = std::max(ph.max_friction_ratio, m.friction_ratio);
        ph.max_torque_nmm = std::max(ph.max_torque_nmm, m.torque_nmm);
        ph.max_push_n = std::max(ph.max_push_n, m.push_n);
      }
      return std::pair<double, double>{m.force_margin_n, m.torque_margin_nmm};
    };
    const int n = std::max(1, static_cast<int>(std::ceil(limit / kForceStepRad)));
    double prev = 0;
    auto [f0, t0] = margins(0.0, true);
    (void)f0;
    (void)t0;
    for (int i = 1; i <= n; ++i) {
      const double d = std::min(limit, limit * static_cast<double>(i) / n);
      const auto [f, t] = margins(d, true);
      const bool slip = !(f >= 0), torque = !(t >= 0);
      if (slip || torque) {
        auto root = [&](bool force) {
          double lo = prev, hi = d;
          while (hi - lo > kAngleTolRad) {
            const double m = 0.5 * (lo + hi);
            const auto mm = margins(m, false);
            ((force ? mm.first : mm.second) >= 0 ? lo : hi) = m;
          }
          return hi;
        };
        const double ds = slip ? root(true) : kInf, dt = torque ? root(false) : kInf;
        e.kind = ds <= dt ? Ending::Slip : Ending::Torque;
        e.d = std::min(ds, dt);
        return e;
      }
      prev = d;
    }
    return e;
  }

  // A double slide: sampled over d, every function that can end it is watched.
  Ending slide_ending(ClimbPhase& ph) const {
    Ending e;
    const ContactPair a = current[0], b = current[1];
    const double limit = kPi;
    const double sa0 = ph.slip_sign[0], sb0 = ph.slip_sign[1];
    // Candidate new contacts: every pair near the wheel, with its starting gap.
    struct Watch {
      ContactPair p;
      double shift;
      int corner = -1;  // >= 0: an arc sliding on this corner turning tangent to p's face there
      int side = 1;
    };
    std::vector<Watch> watch;
    const PhasePose p0 = pose_at(ph, 0.0);
    for (const ContactPair& p : pairs_near(scene, p0.hub, 2.0 * scene.wheel.r_max + 1.0, wp(p0))) {
      if (p == a || p == b) continue;
      const double g = scene.watch_gap(wp(p0), p);
      watch.push_back({p, (g <= 1e-9 && g >= -1e-6) ? 2e-9 - g : 1e-9});
    }
    // An arc sliding on a nosing stays out of the step while the direction m from the nosing
    // to the arc's centre keeps side * (m . n) >= 0 for the tread's and the riser's normal n;
    // where m . n_tread = 0 the arc is tangent to the riser at the nosing and enters it, where
    // m . n_riser = 0 to the tread (the pivot phases' closed-form Tangent event; here watched).
    // The pair each leads to is the arc on that face.
    for (const ContactPair* cur : {&a, &b}) {
      if (cur->kind != PairKind::CornerCircle) continue;
      const auto& corner = scene.stair.corners[ix(cur->stair)];
      for (int seg : {corner.tread, corner.riser}) {
        Watch w{{PairKind::CircleLine, cur->wheel, seg, 1}, 0, cur->stair, cur->side};
        const double g = corner_tangent_margin(wp(p0), w.p, w.corner, w.side);
        w.shift = (g <= 1e-9 && g >= -1e-6) ? 2e-9 - g : 1e-9;
        watch.push_back(w);
      }
    }
    // One evaluation of everything at d: returns false where the hub has no solution.
    struct State {
      bool solved = false;
      double sa = 0, sb = 0, force = 0, torque = 0;
      bool va = true, vb = true;
      std::vector<double> gaps;
    };
    auto eval = [&](double d, bool record) {
      State s;
      const PhasePose p = pose_at(ph, d);
      Vec2 h;
      s.solved = solve_slide_hub(ph.constraints, p.theta_rad, ph.branch, h);
      if (!s.solved) return s;
      Vec2 v;
      if (!slide_kinematics(p, a, b, v, s.sa, s.sb)) {
        s.solved = false;
        return s;
      }
      const ModeCheck m = slide_check(p, a, sa0, b, sb0);
      s.force = m.force_margin_n;
      s.torque = m.torque_margin_nmm;
      if (record && m.admissible) {
        ph.max_friction_ratio = std::max(ph.max_friction_ratio, 1.0);
        ph.max_torque_nmm = std::max(ph.max_torque_nmm, m.torque_nmm);
        ph.max_push_n = std::max(ph.max_push_n, m.push_n);
      }
      s.va = scene.valid(wp(p), a);
      s.vb = scene.valid(wp(p), b);
      s.gaps.reserve(watch.size());
      for (const auto& w : watch)
        s.gaps.push_back((w.corner < 0 ? scene.watch_gap(wp(p), w.p) : corner_tangent_margin(wp(p), w.p, w.corner, w.side)) +
                         w.shift);
      return s;
    };
    State prev = eval(0.0, true);
    double dprev = 0;
    for (double d = kSlideStepRad;; d += kSlideStepRad) {
      d = std::min(d, limit);
      const State cur = eval(d, true);
      // Which watched quantity ends the phase first in (dprev, d]?
      auto bisect = [&](const std::function<double(double)>& f) {
        double lo = dprev, hi = d;
        while (hi - lo > kAngleTolRad) {
          const double m = 0.5 * (lo + hi);
          (f(m) > 0 ? lo : hi) = m;
        }
        return hi;
      };
      double best = kInf;
      auto take = [&](Ending::Kind k, double at, int which, Event ev = {}) {
        if (at < best) {
          best = at;
          e.kind = k;
          e.d = at;
          e.which = which;
          e.ev = ev;
        }
      };
      if (!cur.solved) {
        take(Ending::Singular, bisect([&](double m) { return eval(m, false).solved ? 1.0 : -1.0; }), -1);
      } else {
        if (cur.sa * sa0 <= 0)
          take(Ending::SlipReverse, bisect([&](double m) { return eval(m, false).sa * sa0; }), 0);
        if (cur.sb * sb0 <= 0)
          take(Ending::SlipReverse, bisect([&](double m) { return eval(m, false).sb * sb0; }), 1);
        if (!(cur.force >= 0)) take(Ending::Lift, bisect([&](double m) { return eval(m, false).force; }), -1);
        if (!(cur.torque >= 0)) take(Ending::Torque, bisect([&](double m) { return eval(m, false).torque; }), -1);
        if (!cur.va) take(Ending::FeatureEnd, bisect([&](double m) { return eval(m, false).va ? 1.0 : -1.0; }), 0);
        if (!cur.vb) take(Ending::FeatureEnd, bisect([&](double m) { return eval(m, false).vb ? 1.0 : -1.0; }), 1);
        for (std::size_t j = 0; j < watch.size(); ++j) {
          if (prev.solved && j < prev.gaps.size() && prev.gaps[j] > 0 && cur.gaps[j] <= 0) {
            const double at = bisect([&](double m) { return eval(m, false).gaps[j]; });
            const PhasePose pr = pose_at(ph, at);
            if (!scene.valid(wp(pr), watch[j].p)) continue;
            Event ev;
            ev.d = at;
            ev.kind = kind_of(watch[j].p.kind);
            ev.a = watch[j].p.wheel;
            ev.b = watch[j].p.stair;
            ev.side = watch[j].p.side;
            take(Ending::Contact, at, -1, ev);
          }
        }
      }
      if (best < kInf) return e;
      if (d >= limit) break;
      // Slip distance (trapezoid) over the step.
      ph.slip_mm += 0.5 * (std::fabs(prev.sa) + std::fabs(cur.sa) + std::fabs(prev.sb) + std::fabs(cur.sb)) *
                    (d - dprev);
      prev = cur;
      dprev = d;
    }
    e.d = limit;
    return e;
  }

  // A drop straight down along a riser face: the first other pair to touch.
  Ending drop_ending(ClimbPhase& ph) const {
    Ending e;
    const ContactPair q = current.front();
    const double limit = 2.0 * scene.wheel.r_max + st.riser_mm + 1.0;
    const PhasePose p0 = pose_at(ph, 0.0);
    struct Watch {
      ContactPair p;
      double shift;
    };
    std::vector<Watch> watch;
    for (const ContactPair& p : pairs_near(scene, p0.hub, 2.0 * scene.wheel.r_max + st.riser_mm + 1.0, wp(p0))) {
      if (p == q) continue;
      const double g = scene.watch_gap(wp(p0), p);
      watch.push_back({p, (g <= 1e-9 && g >= -1e-6) ? 2e-9 - g : 1e-9});
    }
    double best = kInf;
    for (const auto& w : watch) {
      auto f = [&](double s) { return scene.watch_gap(wp(pose_at(ph, s)), w.p) + w.shift; };
      const double at = first_crossing(f, 0.0, std::min(best, limit), kDropStepMm, kDropTolMm);
      if (at < best && scene.valid(wp(pose_at(ph, at)), w.p)) {
        best = at;
        e.kind = Ending::Contact;
        e.d = at;
        e.ev = Event{at, kind_of(w.p.kind), w.p.wheel, w.p.stair, w.p.side};
      }
    }
    return e;
  }

  // ---------------------------------------------------------------- transitions (friction)

  // Every pair touching the wheel at pose `pe` (|gap| <= 1e-6 mm, on both features). Corner
  // pairs take their side from `before`, a pose just before the event.
  std::vector<ContactPair> touching(const PhasePose& pe, const PhasePose& before) const {
    std::vector<ContactPair> out;
    for (const ContactPair& p : pairs_near(scene, pe.hub, 2.0 * scene.wheel.r_max + 1.0, wp(before)))
      if (std::fabs(scene.gap(wp(pe), p)) <= 1e-6 && scene.valid(wp(pe), p)) out.push_back(p);
    return out;
  }

  // The next motion when the contact set changes at pose `pe` (friction model). Candidates,
  // in order: one touching pair alone (sticking; the others come free), two touching pairs
  // sliding together (the others come free), a drop down a riser face. `preferred` (the
  // contact just made) is tried first in each group; `exclude` is the motion just left.
  std::optional<ClimbPhase> choose(const PhasePose& pe, const PhasePose& before, double phi,
                                   std::vector<ContactPair> extra, const std::optional<ContactPair>& preferred,
                                   const std::function<bool(const ClimbPhase&)>& exclude, std::string& why) {
    std::vector<ContactPair> T = touching(pe, before);
    auto add = [&](const ContactPair& p) {
      if (std::find(T.begin(), T.end(), p) == T.end()) T.push_back(p);
    };
    for (const auto& p : extra) add(p);
    if (preferred) {
      add(*preferred);
      std::stable_partition(T.begin(), T.end(), [&](const ContactPair& p) { return p == *preferred; });
    }
    std::string why_single, why_double;
    auto all_free = [&](const ClimbPhase& nx, std::initializer_list<const ContactPair*> keep) {
      for (const auto& o : T) {
        bool kept = false;
        for (const ContactPair* k : keep) kept = kept || o == *k;
        if (!kept && !separates(nx, o)) return false;
      }
      return true;
    };
    for (const auto& q : T) {
      const ClimbPhase nx = single_phase(pe, phi, q);
      if (exclude(nx)) continue;
      if (!all_free(nx, {&q})) {
        if (why_single.empty()) why_single = scene.kind(q) + " cannot take over alone without another contact penetrating";
        continue;
      }
      const ModeCheck m = stick_check(pe, q);
      if (m.admissible) return nx;
      if (why_single.empty() || (preferred && q == *preferred))
        why_single = !m.torque_ok ? scene.kind(q) + " alone needs " + fmt(m.torque_nmm / 1000.0) +
                                        " N m of drive torque, above the motor's " +
                                        fmt(opt.loads.torque_limit_nmm / 1000.0) + " N m"
                                  : scene.kind(q) + " alone needs friction ratio " + fmt(m.needed_ratio) + " (mu " +
                                        fmt(opt.loads.mu) + ")";
    }
    for (std::size_t i = 0; i < T.size(); ++i)
      for (std::size_t j = i + 1; j < T.size(); ++j) {
        std::string w;
        auto nx = double_phase(pe, phi, T[i], T[j], w);
        if (!nx) {
          if (why_double.empty()) why_double = "sliding on " + scene.kind(T[i]) + " and " + scene.kind(T[j]) + ": " + w;
          continue;
        }
        if (exclude(*nx)) continue;
        if (all_free(*nx, {&T[i], &T[j]})) return nx;
        if (why_double.empty()) why_double = "sliding on " + scene.kind(T[i]) + " and " + scene.kind(T[j]) + " makes a third contact penetrate";
      }
    for (const auto& q : T) {
      if (!on_riser(scene, q)) continue;
      const ClimbPhase nx = drop_phase(pe, phi, q);
      if (exclude(nx)) continue;
      if (all_free(nx, {&q})) return nx;
    }
    why = why_single + (why_double.empty() ? "" : "; " + why_double);
    return std::nullopt;
  }

  // ---------------------------------------------------------------- the run

  void run() {
    const double L = st.tread_mm;
    const double rmax = wheel.max_radius_mm;
    ClimbPhase ph;
    ph.phi_start_rad = 0;
    ph.theta_start_rad = opt.initial_angle_rad;
    // Start: hub above the approach, the wheel resting on its lowest point.
    {
      const double hx = -st.approach_mm + rmax + 1.0;
      const WheelPose p{{hx, 0}, opt.initial_angle_rad};
      double low = kInf;
      int low_v = -1, low_arc = -1;
      for (int v = 0; v < static_cast<int>(scene.wheel.vertices.size()); ++v) {
        const double y = climb::to_world(p, scene.wheel.vertices[ix(v)].b).y;
        if (y < low - 1e-12) { low = y; low_v = v; low_arc = -1; }
      }
      for (int k = 0; k < static_cast<int>(scene.wheel.arcs.size()); ++k) {
        const auto& arc = scene.wheel.arcs[ix(k)];
        const Vec2 dir = planar::rotate({0, -1}, -p.theta_rad);
        if (arc.contains_angle(std::atan2(dir.y, dir.x))) {
          const double y = climb::to_world(p, arc.centre).y - arc.radius_mm;
          if (y < low - 1e-12) { low = y; low_arc = k; low_v = -1; }
        }
      }
      ph.hub_start = {hx, -low};
      const WheelPose p1{ph.hub_start, opt.initial_angle_rad};
      if (low_arc >= 0) {
        ph.motion = MotionKind::Roll;
        ph.pair = {PairKind::CircleLine, low_arc, 0, 1};
        ph.contact = {WheelPart::Arc, low_arc, StairPart::Ground, 0, true};
        ph.roll_dir = {1, 0};
        ph.arc_centre_body = scene.wheel.arcs[ix(low_arc)].centre;
        ph.roll_radius_mm = scene.wheel.arcs[ix(low_arc)].radius_mm;
        ph.roll_centre_start = climb::to_world(p1, ph.arc_centre_body);
        search.set_current(EvKind::ArcSeg, low_arc, 0, 1);
      } else {
        const auto& v = scene.wheel.vertices[ix(low_v)];
        ph.motion = MotionKind::Pivot;
        ph.pair = {PairKind::VertexLine, low_v, 0, 1};
        ph.contact = {v.part, v.spoke, StairPart::Ground, 0, false};
        ph.pivot = climb::to_world(p1, v.b);
        search.set_current(EvKind::VertexSeg, low_v, 0, 1);
      }
      current = {ph.pair};
    }

    const double x_finish = (st.steps - 1) * L + 2 * rmax;
    // "No progress" cap on the rotation. A revolution carries the hub roughly three tip chords
    // (about 5 rmax) forward, so one revolution per rmax of path is a wide margin that still
    // scales with long treads; plus the per-step allowance.
    const double path_mm = st.approach_mm + st.steps * std::hypot(L, st.riser_mm) + 2 * rmax;
    const double phi_cap = 2 * kPi * (st.steps + 3) + 2 * kPi * path_mm / rmax;
    double next_steady_check = 2 * pitch;
    auto hub_now = [&](double phi) { return res.hub_at(phi); };
    for (int guard = 0;; ++guard) {
      if (guard > (friction ? 400 : 200) * (st.steps + 2)) {
        stop("no_progress", "no progress: too many contact changes", ph.hub_start, ph.contact.step);
        break;
      }
      // ---- how this phase ends
      Ending end;
      if (ph.motion == MotionKind::Pivot || ph.motion == MotionKind::Roll) {
        const double d_limit = ph.motion == MotionKind::Roll ? 2 * kPi : kPi;
        const Event ev = search.next_event(ph, d_limit);
        if (ev.d < kInf) {
          end.kind = Ending::Contact;
          end.d = ev.d;
          end.ev = ev;
        }
        if (friction) {
          const Ending fe = single_force_ending(ph, std::min(end.d, d_limit));
          if (fe.kind != Ending::None && fe.d < end.d) end = fe;
        }
        if (end.kind == Ending::None) {
          ph.phi_end_rad = ph.phi_start_rad + d_limit;
          res.phases.push_back(ph);
          stop("no_support",
               "the wheel turns half a revolution about its " + ph.contact.kind() +
                   " contact without finding another support",
               ph.hub_start, ph.contact.step);
          break;
        }
      } else if (ph.motion == MotionKind::DoubleSlide) {
        end = slide_ending(ph);
      } else {
        end = drop_ending(ph);
        if (end.kind == Ending::None) {
          res.phases.push_back(ph);
          stop("no_support", "the wheel drops down the riser face of step " + std::to_string(ph.contact.step) +
                                 " and finds no support", ph.hub_start, ph.contact.step);
          break;
        }
      }
      static const char* const kEnded[] = {"limit", "contact", "slip", "torque", "lift", "slip_reversal",
                                           "feature_end", "singular"};
      ph.ended_by = kEnded[end.kind];
      if (ph.motion == MotionKind::Drop) {
        ph.drop_mm = end.d;
        ph.phi_end_rad = ph.phi_start_rad;
        ph.slip_mm = end.d;
      } else {
        ph.phi_end_rad = ph.phi_start_rad + end.d;
      }
      res.phases.push_back(ph);
      const PhasePose pe = pose_at(ph, end.d);
      if (pe.hub.x >= x_finish) break;
      if (ph.phi_end_rad > phi_cap) {
        stop("no_progress", "no progress: the wheel turned " + fmt(rad_to_deg(ph.phi_end_rad)) +
                                " deg without reaching the landing", pe.hub, ph.contact.step);
        break;
      }
      res.steps_simulated = std::max(res.steps_simulated, clamped_int(std::floor(pe.hub.x / L)) + 1);
      if (opt.until_steady && ph.phi_end_rad >= next_steady_check) {
        next_steady_check = ph.phi_end_rad + pitch / 2;
        if (repeats_over_two_cycles(hub_now, ph.phi_end_rad, opt.output_step_rad, L, st.riser_mm,
                                    opt.steady_tol_mm, pitch) &&
            pe.hub.x > 2 * L)
          break;
      }
      // ---- what comes next
      if (!(friction ? next_friction(ph, pe, end) : next_rigid(ph, pe, end))) break;
    }
  }

  // The paper's rule (rigid contacts): the next contact takes over; a riser face jams.
  bool next_rigid(ClimbPhase& ph, const PhasePose& pe, const Ending& end) {
    const Event& ev = end.ev;
    const double H = st.riser_mm;
    ClimbPhase nx;
    nx.phi_start_rad = ph.phi_end_rad;
    nx.hub_start = pe.hub;
    nx.theta_start_rad = pe.theta_rad;
    auto seg_of = [&](int s) -> const StairSeg& { return scene.stair.segs[ix(s)]; };
    auto riser_stop = [&](const std::string& what, int s, Vec2 at) {
      const auto& q = seg_of(s);
      res.riser_hit = true;
      res.riser_clearance_step = q.step;
      stop("riser_face",
           what + " hits the riser face of step " + std::to_string(q.step) + " at " + fmt(at.y - q.seg.a.y) +
               " mm above its foot (riser " + fmt(H) + " mm): the wheel jams",
           pe.hub, q.step);
    };
    EvKind nkind = ev.kind;
    int na = ev.a, nb = ev.b, nside = ev.side;
    if (ev.kind == EvKind::VertexSeg) {
      const auto& v = scene.wheel.vertices[ix(ev.a)];
      const Vec2 w = climb::to_world(wp(pe), v.b);
      if (seg_of(ev.b).part == StairPart::Riser) {
        riser_stop("spoke " + std::to_string(v.spoke) + "'s " + to_string(v.part), ev.b, w);
        return false;
      }
      nx.motion = MotionKind::Pivot;
      nx.contact = {v.part, v.spoke, seg_of(ev.b).part, seg_of(ev.b).step, false};
      nx.pivot = w;
    } else if (ev.kind == EvKind::ArcSeg || ev.kind == EvKind::Tangent) {
      const auto& q = seg_of(ev.b);
      const auto& arc = scene.wheel.arcs[ix(ev.a)];
      const FeatureOwner& owner = scene.wheel.arc_owner[ix(ev.a)];
      const Vec2 c = climb::to_world(wp(pe), arc.centre);
      if (q.part == StairPart::Riser) {
        riser_stop(owner.part == WheelPart::Hub ? std::string("the hub plate") : "the arc of spoke " + std::to_string(owner.spoke),
                   ev.b, c - arc.radius_mm * q.n);
        return false;
      }
      nx.motion = MotionKind::Roll;
      nx.contact = {owner.part, owner.spoke, q.part, q.step, true};
      nx.roll_dir = {q.n.y, -q.n.x};
      // Snap the centre onto the line's offset (removes the root tolerance).
      nx.roll_centre_start = c - (planar::dot(q.n, c - q.seg.a) - arc.radius_mm) * q.n;
      nx.arc_centre_body = arc.centre;
      nx.roll_radius_mm = arc.radius_mm;
      nkind = EvKind::ArcSeg;
    } else if (ev.kind == EvKind::CornerArc || ev.kind == EvKind::CornerLink) {
      const auto& c = scene.stair.corners[ix(ev.b)];
      const FeatureOwner& owner =
          ev.kind == EvKind::CornerArc ? scene.wheel.arc_owner[ix(ev.a)] : scene.wheel.link_owner[ix(ev.a)];
      nx.motion = MotionKind::Pivot;
      nx.contact = {owner.part, owner.spoke, StairPart::Nosing, c.step, false};
      nx.pivot = c.p;
    } else if (ev.kind == EvKind::ArcEnd) {
      // The rolling contact reached the arc's counter-clockwise end: pivot on that vertex.
      const int vi = arc_end_vertex(ev.a);
      const auto& v = scene.wheel.vertices[ix(vi)];
      nx.motion = MotionKind::Pivot;
      nx.contact = {v.part, v.spoke, seg_of(ev.b).part, seg_of(ev.b).step, false};
      nx.pivot = climb::to_world(wp(pe), v.b);
      nkind = EvKind::VertexSeg;
      na = vi;
    } else {  // SegEnd: rolled off the end of a segment
      stop("rolled_off", "the wheel rolled off the end of the " + to_string(seg_of(ev.b).part), pe.hub,
           seg_of(ev.b).step);
      return false;
    }
    // The old contact must come free under the new motion, else the wheel is wedged.
    const double old_gap = search.pair_gap(pose_at(nx, 1e-6), search.cur_kind, search.cur_a, search.cur_b, search.cur_side);
    const bool old_is_roll = ph.contact.rolling;
    if (!old_is_roll && old_gap < -1e-9) {
      stop("wedged", "the wheel is wedged between its " + ph.contact.kind() + " and " + nx.contact.kind() +
                         " contacts (step " + std::to_string(nx.contact.step) + ")",
           pe.hub, nx.contact.step);
      return false;
    }
    if (old_is_roll && old_gap < -1e-9 && ev.kind != EvKind::ArcEnd) {
      stop("wedged", "the wheel is wedged between its rolling " + ph.contact.kind() + " and " + nx.contact.kind() +
                         " contacts (step " + std::to_string(nx.contact.step) + ")",
           pe.hub, nx.contact.step);
      return false;
    }
    search.set_current(nkind, na, nb, nside);
    nx.pair = pair_of(Event{0, nkind, na, nb, nside});
    current = {nx.pair};
    ph = nx;
    return true;
  }

  void enter(ClimbPhase& ph, const ClimbPhase& nx) {
    if (nx.motion == MotionKind::DoubleSlide) {
      current = {nx.pair, nx.pair2};
      ++res.slide_phases;
    } else {
      current = {nx.pair};
      if (nx.motion == MotionKind::Drop) ++res.drop_phases;
      search.set_current(kind_of(nx.pair.kind), nx.pair.wheel, nx.pair.stair, nx.pair.side);
    }
    ph = nx;
  }

  // The friction model's transitions.
  bool next_friction(ClimbPhase& ph, const PhasePose& pe, const Ending& end) {
    const double phi = ph.phi_end_rad;
    const bool drop = ph.motion == MotionKind::Drop;
    const PhasePose before = pose_at(ph, std::max(0.0, end.d - (drop ? 1e-4 : 1e-6)));
    std::string why;
    auto step_of = [&](const ContactPair& p) { return scene.stair_step(p); };
    auto same_motion = [&](const ClimbPhase& nx) {
      if (nx.motion != ph.motion) return false;
      if (nx.motion == MotionKind::DoubleSlide)
        return ((nx.pair == ph.pair && nx.pair2 == ph.pair2) || (nx.pair == ph.pair2 && nx.pair2 == ph.pair)) &&
               end.kind != Ending::SlipReverse && end.kind != Ending::Contact;
      return nx.pair == ph.pair && end.kind != Ending::Contact;
    };
    std::optional<ContactPair> preferred;
    std::vector<ContactPair> extra = current;
    switch (end.kind) {
      case Ending::Contact: {
        const Event& ev = end.ev;
        if (ev.kind == EvKind::SegEnd) {
          const auto& q = scene.stair.segs[ix(ev.b)];
          stop("rolled_off", "the wheel rolled off the end of the " + to_string(q.part), pe.hub, q.step);
          return false;
        }
        if (ev.kind == EvKind::ArcEnd) {
          // The rolling contact reached the arc's end: the end vertex on the same face.
          preferred = ContactPair{PairKind::VertexLine, arc_end_vertex(ev.a), ev.b, 1};
          extra = {*preferred};
        } else {
          preferred = pair_of(ev);
          if (on_riser(scene, *preferred)) ++res.riser_contacts;
        }
        break;
      }
      case Ending::Torque: {
        stop("torque",
             "the drive torque needed on the " + scene.kind(current.front()) + " contact (step " +
                 std::to_string(step_of(current.front())) + ") reaches the motor limit of " +
                 fmt(opt.loads.torque_limit_nmm / 1000.0) + " N m",
             pe.hub, step_of(current.front()));
        return false;
      }
      case Ending::None:
        stop("no_progress", "the wheel spins on its " + scene.kind(current[0]) + " and " + scene.kind(current[1]) +
                                " contacts without progress", pe.hub, step_of(current[1]));
        return false;
      case Ending::FeatureEnd:
        // A sliding arc contact reached an end of the arc: that vertex slides on in its place.
        if (current[ix(end.which)].kind == PairKind::CircleLine) {
          const ContactPair s = current[ix(end.which)];
          for (int v = 0; v < static_cast<int>(scene.wheel.vertices.size()); ++v)
            if (scene.wheel.vertices[ix(v)].arc == s.wheel) extra.push_back({PairKind::VertexLine, v, s.stair, 1});
        }
        break;
      default:
        break;
    }
    const std::optional<ClimbPhase> nx = choose(pe, before, phi, extra, preferred, same_motion, why);
    if (!nx) {
      const ContactPair at = preferred ? *preferred : current.back();
      static const char* const kWhat[] = {"", "a new contact", "friction running out", "the torque limit",
                                          "a contact lifting off", "a contact reversing its slip",
                                          "a sliding contact running off its end", "the contacts locking"};
      stop(end.kind == Ending::Slip ? "slip" : (on_riser(scene, at) ? "riser_face" : "wedged"),
           std::string("no admissible motion after ") + kWhat[end.kind] + " (" + scene.kind(at) + ", step " +
               std::to_string(step_of(at)) + "): " + why,
           pe.hub, step_of(at));
      return false;
    }
    enter(ph, *nx);
    return true;
  }
};

}  // namespace

WorldWheel wheel_in_world(const WheelFeatures& f, Vec2 hub, double theta) {
  WorldWheel w;
  w.arcs.reserve(f.arcs.size());
  w.links.reserve(f.links.size());
  for (const auto& arc : f.arcs) {
    planar::Arc a = arc;
    a.centre = hub + planar::rotate(arc.centre, theta);
    a.start_rad = arc.start_rad + theta;
    w.arcs.push_back(a);
  }
  for (const auto& l : f.links) w.links.push_back({hub + planar::rotate(l.a, theta), hub + planar::rotate(l.b, theta)});
  w.arc_owner = f.arc_owner;
  w.link_owner = f.link_owner;
  return w;
}

WorldWheel wheel_in_world(const Pro3Wheel& wheel, Vec2 hub, double theta) {
  return wheel_in_world(wheel_features(wheel), hub, theta);
}

Vec2 ClimbResult::hub_at(double phi) const {
  if (phases.empty()) return {};
  auto it = std::upper_bound(phases.begin(), phases.end(), phi,
                             [](double v, const ClimbPhase& p) { return v < p.phi_start_rad; });
  const ClimbPhase& ph = it == phases.begin() ? phases.front() : *(it - 1);
  if (ph.motion == MotionKind::Drop) return pose_at(ph, ph.drop_mm).hub;
  return pose_at(ph, phi - ph.phi_start_rad).hub;
}

double ClimbResult::theta_at(double phi) const {
  if (phases.empty()) return 0;
  return phases.front().theta_start_rad - phi;
}

// Paper, section "Wheelbase Identification": "We assume there is no slippage between the
// spokes and the stairs" (ContactModel::Rigid); ContactModel::Friction keeps that rule while
// Coulomb friction can carry it (docs/paper-notes.md §15). The stair is the paper's parallel
// stair of tread L_s and riser H_s (section "Work Scenario Definition").
ClimbResult simulate_climb(const Pro3Wheel& wheel, const StairProfile& stair_in, const ClimbOptions& opt) {
  auto bad = [](double v) { return !std::isfinite(v) || v <= 0; };
  if (bad(stair_in.tread_mm) || bad(stair_in.riser_mm) || stair_in.steps < 1 ||
      !std::isfinite(stair_in.approach_mm) || !std::isfinite(stair_in.landing_mm) ||
      stair_in.approach_mm < 0 || stair_in.landing_mm < 0 || bad(opt.output_step_rad))
    throw std::invalid_argument("simulate_climb: stair sizes must be finite and positive");
  if (opt.contact == ContactModel::Friction && (opt.loads.cases.empty() || !(opt.loads.mu > 0)))
    throw std::invalid_argument("simulate_climb: the friction model needs mu > 0 and load cases");
  ClimbResult res;
  res.wheel = wheel;
  res.contact_model = opt.contact;
  res.loads = opt.loads;
  StairProfile st = stair_in;
  const double rmax = wheel.max_radius_mm;
  if (st.approach_mm == 0) st.approach_mm = 2 * rmax + 50;
  if (st.landing_mm == 0) st.landing_mm = 2 * st.tread_mm + 3 * rmax;
  res.stair = st;
  const double L = st.tread_mm, H = st.riser_mm;

  Climber climber(wheel, opt, st, res);
  climber.run();

  // Contact statistics.
  for (const auto& p : res.phases) {
    res.slip_mm += p.slip_mm;
    res.max_friction_ratio = std::max(res.max_friction_ratio, p.max_friction_ratio);
    res.max_torque_nm = std::max(res.max_torque_nm, p.max_torque_nmm / 1000.0);
    res.max_push_n = std::max(res.max_push_n, p.max_push_n);
  }

  // Uniform output samples.
  const double out_step = opt.verdict_only ? kPi / 180.0 : opt.output_step_rad;
  const double phi_end = res.phases.back().phi_end_rad;
  const auto n_samples = static_cast<std::size_t>(std::floor(phi_end / out_step)) + 1;
  res.samples.reserve(n_samples);
  std::size_t pi = 0;
  for (std::size_t i = 0; i < n_samples; ++i) {
    const double phi = out_step * static_cast<double>(i);
    while (pi + 1 < res.phases.size() && res.phases[pi + 1].phi_start_rad <= phi) ++pi;
    const ClimbPhase& p = res.phases[pi];
    const PhasePose ps = pose_at(p, p.motion == MotionKind::Drop ? p.drop_mm : phi - p.phi_start_rad);
    ClimbSample s;
    s.phi_rad = phi;
    s.hub = ps.hub;
    s.theta_rad = ps.theta_rad;
    s.info = p.contact;
    s.motion = p.motion;
    if (p.motion == MotionKind::Pivot) s.contact = p.pivot;
    else if (p.motion == MotionKind::Roll) s.contact = ps.ic;
    else s.contact = climber.scene.frame(wp(ps), p.pair).point;
    res.samples.push_back(s);
  }

  // Steady state: hub(phi + 120 deg) - hub(phi) = (L, H), on the stair (not the landing).
  {
    std::vector<SteadySample> ss;
    ss.reserve(res.samples.size());
    for (const auto& s : res.samples) ss.push_back({s.phi_rad, s.hub, s.contact, s.info.stair_part});
    const double x_last = (st.steps - 1) * L;  // top nosing
    const SteadyState sst = analyse_steady_state(ss, out_step, L, H, x_last, opt.steady_tol_mm,
                                                 [&res](double phi) { return res.hub_at(phi); }, wheel.spoke_pitch_rad());
    res.drift_mm = sst.drift_mm;
    res.steady = sst.steady;
    res.steady_phi_start_rad = sst.phi_start_rad;
    res.steady_phi_end_rad = sst.phi_end_rad;
    res.steady_residual_mm = sst.residual_mm;
    res.steady_from_step = sst.from_step;
  }

  // Spoke-riser check (paper, section "Parameters of the Wheels": the geometric demands
  // "ensure that the spokes will not collide with the vertical surface of the stairs"): the
  // least horizontal gap between each riser face (its open height band, below the nosing) and
  // the wheel parts within that band, leaving out the part resting on that riser's nosing.
  if (!opt.verdict_only) {
    double best = kInf;
    int best_step = 0;
    std::size_t pi_c = 0;
    for (const auto& s : res.samples) {
      while (pi_c + 1 < res.phases.size() && res.phases[pi_c + 1].phi_start_rad <= s.phi_rad) ++pi_c;
      const WorldWheel ww = wheel_in_world(climber.scene.wheel, s.hub, s.theta_rad);
      // Risers within reach: riser k (segment 2k - 1) stands at x = (k - 1) L.
      const int k_lo = std::max(1, clamped_int(std::floor((s.hub.x - rmax - 1) / L)) + 1);
      const int k_hi = std::min(st.steps, clamped_int(std::ceil((s.hub.x + rmax + 1) / L)) + 1);
      for (int kr = k_lo; kr <= k_hi; ++kr) {
        const StairSeg& q = climber.scene.stair.segs[ix(2 * kr - 1)];
        const double xr = q.seg.a.x;
        if (std::fabs(xr - s.hub.x) > rmax + 1) continue;
        const double y0 = q.seg.a.y, y1 = q.seg.b.y - 1e-9;
        // Is a part (of `owner`) resting on this riser's nosing now or from the next contact event on?
        auto resting = [&](const FeatureOwner& owner) {
          for (std::size_t pj = pi_c; pj <= pi_c + 1 && pj < res.phases.size(); ++pj)
            for (const ContactInfo* ci : {&res.phases[pj].contact, &res.phases[pj].contact2}) {
              if (ci == &res.phases[pj].contact2 && res.phases[pj].motion != MotionKind::DoubleSlide) continue;
              if (ci->stair_part == StairPart::Nosing && ci->step == q.step && ci->spoke == owner.spoke &&
                  ci->wheel_part == owner.part)
                return true;
            }
          return false;
        };
        auto take = [&](const auto& feature, const FeatureOwner& owner) {
          double mx = 0;
          if (!resting(owner) && planar::max_x_in_band(feature, y0, y1, mx) && mx <= xr + 1e-6 && xr - mx < best) {
            best = xr - mx;
            best_step = q.step;
          }
        };
        // Arc k, then link k.
        for (std::size_t k = 0; k < std::max(ww.arcs.size(), ww.links.size()); ++k) {
          if (k < ww.arcs.size()) take(ww.arcs[k], ww.arc_owner[k]);
          if (k < ww.links.size()) take(ww.links[k], ww.link_owner[k]);
        }
      }
    }
    const bool touched = res.riser_hit || res.riser_contacts > 0;
    res.riser_hit = touched || best <= 1e-9;
    res.riser_clearance_mm = res.riser_hit ? 0.0 : (best < kInf ? best : 0.0);
    if (res.riser_clearance_step == 0) res.riser_clearance_step = best_step;
  }
  return res;
}

}  // namespace wheelleg
