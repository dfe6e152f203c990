// One SWhegPro3 wheel climbing a stair (paper, "Wheelbase Identification"; docs/paper-notes.md
// §10 and §15). The driver: phases, transitions between contacts, output samples, steady
// state and the spoke-riser clearance. Contact geometry and forces live in climb/contact,
// the event search in climb/events, the steady-state analysis in climb/steady.
#include "wheelleg/models/stair_climb.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <cstdio>
#include <cstdlib>

#include "wheelleg/models/climb/events.hpp"
#include "wheelleg/models/climb/steady.hpp"
#include "wheelleg/models/periodic_orbit.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

using planar::Vec2;
using namespace climb;

std::string to_string(ContactModel m) { return m == ContactModel::Rigid ? "rigid" : "friction"; }

std::string ClimbResult::verdict() const {
  if (status != "ok") return "cannot_climb";
  if (orbit.analysed && orbit.decides) return orbit.found ? "ok" : "no_steady_state";
  return steady ? "ok" : "no_steady_state";
}

namespace {


// Sampling steps of the bracketed searches (events.hpp, first_crossing): force limits along a
// pivot or roll, a double slide, a drop. Roots are then bisected to the tolerances below.
constexpr double kForceStepRad = 0.02;
constexpr double kSlideStepRad = 0.002;
constexpr int kSlideBlock = 5;  // samples of a double slide taken at once where clear (slide_ending)
constexpr double kDropStepMm = 0.25;
constexpr double kAngleTolRad = 1e-11;
constexpr double kDropTolMm = 1e-10;
constexpr double kSpinInPlaceTurnRad = 6 * kPi;  // three revolutions: see run_from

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
// pose `sided` (nullptr: every side +1, for the caller to side the pairs it keeps).
std::vector<ContactPair> pairs_near(const Scene& sc, Vec2 hub, double reach, const WheelPose* sided) {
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
        if (sided) p.side = side_at(sc, *sided, p);
        out.push_back(p);
      }
  }
  return out;
}

// Lowest point of a world arc (or link) over the face xa < X <= xb, +inf when none of it lies
// there. The face's left end is the top of a riser: a point on that riser's face (X = xa within
// the 1e-6 mm the contacts allow) touches the stair without entering it, so that edge counts
// only where the feature goes on into the strip; the right end is the foot of the next riser,
// where anything below the face is inside the stair. (`face_y`: points on the left edge at or
// above it count too; the rest pose passes +inf, so a vertex balanced on a nosing corner is
// let down the riser face: docs/paper-notes.md §19.)
constexpr double kFaceTolMm = 1e-6;
bool over_face(Vec2 q, double xa, double xb, double face_y) {
  if (q.x > xb + 1e-12) return false;
  return q.x > xa + kFaceTolMm || (q.x >= xa - kFaceTolMm && q.y >= face_y - kFaceTolMm);
}
double low_in_strip(const planar::Arc& a, double xa, double xb, double face_y) {
  double low = kInf;
  auto inside = [&](Vec2 q) { return over_face(q, xa, xb, face_y); };
  auto consider = [&](double t) {
    if (!a.contains_angle(t, 1e-12)) return;
    const Vec2 q = a.point_at(t);
    if (inside(q)) low = std::min(low, q.y);
  };
  consider(a.start_rad);
  consider(a.start_rad + a.sweep_rad);
  consider(-0.5 * kPi);
  for (int edge = 0; edge < 2; ++edge) {
    const double X = edge == 0 ? xa : xb;
    const double c = (X - a.centre.x) / a.radius_mm;
    if (std::fabs(c) > 1) continue;
    for (const double t : {std::acos(c), -std::acos(c)}) {
      if (!a.contains_angle(t, 1e-12)) continue;
      const double y = a.centre.y + a.radius_mm * std::sin(t);
      if (edge == 1) {
        low = std::min(low, y);
        continue;
      }
      // Into the strip from the left edge: X grows along the arc as -sin(t) per unit of angle.
      const double d = 1e-7;
      if ((a.contains_angle(t + d, 1e-12) && -std::sin(t) > 0) || (a.contains_angle(t - d, 1e-12) && std::sin(t) > 0))
        low = std::min(low, y);
    }
  }
  return low;
}
double low_in_strip(const planar::Segment& l, double xa, double xb, double face_y) {
  double low = kInf;
  for (const Vec2 q : {l.a, l.b})
    if (over_face(q, xa, xb, face_y)) low = std::min(low, q.y);
  const double dx = l.b.x - l.a.x;
  if (dx != 0)
    for (double X : {xa, xb}) {
      const double t = (X - l.a.x) / dx;
      if (t > 0 && t < 1) low = std::min(low, l.a.y + t * (l.b.y - l.a.y));
    }
  return low;
}

// The return map's rest pose: the lowest hub height at hub_x, angle theta, at which no part of
// the wheel enters the stair. The stair's solid lies below its profile (downward closed), so
// that height is the largest lift any horizontal face (approach, tread, landing) needs under
// the wheel parts above it: max over faces of (face height - lowest wheel point over the face).
double rest_height(const Scene& sc, double hub_x, double theta) {
  const WheelFeatures& f = sc.wheel;
  std::vector<planar::Arc> arcs;
  std::vector<planar::Segment> links;
  const WheelPose p{{hub_x, 0}, theta};
  for (const auto& a : f.arcs) {
    planar::Arc w = a;
    w.centre = climb::to_world(p, a.centre);
    w.start_rad = a.start_rad + theta;
    arcs.push_back(w);
  }
  for (const auto& l : f.links) links.push_back({climb::to_world(p, l.a), climb::to_world(p, l.b)});
  double y = -kInf;
  for (const auto& q : sc.stair.segs) {
    if (q.n.y < 0.5) continue;  // risers: lowering never enters them
    const double xa = std::min(q.seg.a.x, q.seg.b.x), xb = std::max(q.seg.a.x, q.seg.b.x);
    if (xb < hub_x - f.reach_mm - 1 || xa > hub_x + f.reach_mm + 1) continue;
    const double face_y = q.seg.a.y;
    double low = kInf;
    for (const auto& a : arcs) low = std::min(low, low_in_strip(a, xa, xb, kInf));
    for (const auto& l : links) low = std::min(low, low_in_strip(l, xa, xb, kInf));
    for (const auto& v : f.vertices) {
      const Vec2 w = climb::to_world(p, v.b);
      if (over_face(w, xa, xb, kInf)) low = std::min(low, w.y);
    }
    if (low < kInf) y = std::max(y, face_y - low);
  }
  return y;
}

// The climb in progress.
struct Climber {
  const Pro3Wheel& wheel;
  const ClimbOptions& opt;
  StairProfile st;
  const Scene& scene;
  EventSearch search;
  double pitch;  // wheel rotation per spoke: one step of a steady climb
  bool friction;
  ClimbResult& res;
  std::vector<ContactPair> current;  // pairs in force: 1 (pivot, roll, drop) or 2 (double slide)

  Climber(const Pro3Wheel& w, const ClimbOptions& o, const StairProfile& s, const Scene& sc, ClimbResult& r)
      : wheel(w), opt(o), st(s), scene(sc), search(scene, o.closed_form_pivots, o.proven_skips),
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
    return slide_velocities(p.hub, scene.frame(wp(p), a), scene.frame(wp(p), b), v, sa, sb);
  }
  // The same from the two contacts' frames.
  static bool slide_velocities(Vec2 hub, const Scene::Frame& fa, const Scene::Frame& fb, Vec2& v, double& sa, double& sb) {
    if (!double_slide_velocity(hub, fa, fb, v)) return false;
    sa = planar::dot(fa.tangent, point_velocity(hub, v, fa.point));
    sb = planar::dot(fb.tangent, point_velocity(hub, v, fb.point));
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
  // The pose of a double slide at d, and whether the two contact equations have a solution
  // there (the same arithmetic as pose_at).
  static bool slide_pose(const ClimbPhase& ph, double d, PhasePose& p) {
    p.theta_rad = ph.theta_start_rad - d;
    p.cos_theta = std::cos(p.theta_rad);
    p.sin_theta = std::sin(p.theta_rad);
    const bool solved = solve_slide_hub(ph.constraints, p.cos_theta, p.sin_theta, ph.branch, p.hub);
    if (!solved) p.hub = ph.hub_start;
    p.ic = p.hub;
    return solved;
  }

  // A candidate new contact of a double slide, with the shift that keeps it from firing on a
  // pair touching at the start.
  struct SlideWatch {
    ContactPair p;
    double shift;
    int corner = -1;     // >= 0: an arc sliding on this corner turning tangent to p's face there
    int side = 1;
    double gap = 0;      // last evaluated gap (or tangent margin) + shift
    double next_d = 0;   // next sample at which it must be evaluated
  };

  // The watched quantity at pose q: a distance watch's gap (it closes no faster than its
  // material points move), or a corner's tangent margin (a cosine, evaluated at every sample).
  double watched(const SlideWatch& w, const PhasePose& q) const {
    return (w.corner < 0 ? scene.watch_gap(wp(q), w.p) : corner_tangent_margin(wp(q), w.p, w.corner, w.side)) + w.shift;
  }

  // Everything that can end the double slide on a, b by a new contact, from its start pose p0:
  // every pair near the wheel, and for an arc sliding on a nosing the two faces it can turn
  // tangent to. An arc on a nosing stays out of the step while the direction m from the nosing
  // to the arc's centre keeps side * (m . n) >= 0 for the tread's and the riser's normal n; where
  // m . n_tread = 0 the arc is tangent to the riser at the nosing and enters it, where
  // m . n_riser = 0 to the tread (the pivot phases' closed-form Tangent event; here watched).
  // The pair each leads to is the arc on that face.
  std::vector<SlideWatch> slide_watches(const PhasePose& p0, const ContactPair& a, const ContactPair& b) const {
    auto start_shift = [](double g) { return (g <= 1e-9 && g >= -1e-6) ? 2e-9 - g : 1e-9; };
    std::vector<SlideWatch> watch;
    const WheelPose p0w = wp(p0);
    for (const ContactPair& p : pairs_near(scene, p0.hub, 2.0 * scene.wheel.r_max + 1.0, &p0w)) {
      if (p == a || p == b) continue;
      watch.push_back({p, start_shift(scene.watch_gap(wp(p0), p))});
    }
    for (const ContactPair* cur : {&a, &b}) {
      if (cur->kind != PairKind::CornerCircle) continue;
      const auto& corner = scene.stair.corners[ix(cur->stair)];
      for (int seg : {corner.tread, corner.riser}) {
        SlideWatch w{{PairKind::CircleLine, cur->wheel, seg, 1}, 0, cur->stair, cur->side};
        w.shift = start_shift(corner_tangent_margin(wp(p0), w.p, w.corner, w.side));
        watch.push_back(w);
      }
    }
    return watch;
  }

  // The slide's own quantities at one sample: solved false where the hub has no solution.
  struct SlideState {
    bool solved = false;
    double sa = 0, sb = 0, force = 0, torque = 0, speed = 0;
    bool va = true, vb = true;
    bool admissible = false;  // the force check's, with its needs:
    double torque_nmm = 0, push_n = 0;
  };

  // One double slide sampled every kSlideStepRad (see slide_ending): the state between
  // samples and the steps of the scan.
  struct SlideScan {
    const Climber& c;
    ClimbPhase& ph;
    const ContactPair a, b;
    // How fast a watched gap can close per radian beyond the hub's speed: a body point b moves
    // at most |b| <= reach_mm faster than the hub, which bounds the gaps of vertices, arcs and
    // arc centres; a corner's distance to a link's line also turns with the line, about the
    // corner's distance from the hub (the corners are gathered within 2 r_max + 1 mm): the
    // bound the scan had for every pair, 2 reach_mm + 1, is kept for those.
    const double limit, sa0, sb0, reach, corner_reach;
    double rate(const SlideWatch& w) const { return v_bound + (w.p.kind == PairKind::CornerLine ? corner_reach : reach); }
    std::vector<SlideWatch> watch;
    std::vector<SlideWatch> watch_scratch;  // block(): the watches as they would be after it
    double v_bound = 0;  // hub speed assumed by the schedule, mm/rad
    SlideState prev;
    double dprev = 0;
    Ending e;

    SlideScan(const Climber& cl, ClimbPhase& p, double stop_d)
        : c(cl), ph(p), a(cl.current[0]), b(cl.current[1]), limit(std::min(kPi, stop_d)), sa0(p.slip_sign[0]),
          sb0(p.slip_sign[1]), reach(cl.scene.wheel.reach_mm + 1.0), corner_reach(2.0 * cl.scene.wheel.reach_mm + 1.0) {}

    // The slide's quantities at d (`validity`: also whether each contact is on its features).
    SlideState eval(double d, PhasePose& p, bool validity = true) const {
      SlideState s;
      s.solved = slide_pose(ph, d, p);
      if (!s.solved) return s;
      const WheelPose w = wp(p);
      const auto fa = c.scene.frame(w, a), fb = c.scene.frame(w, b);
      Vec2 v;
      if (!slide_velocities(p.hub, fa, fb, v, s.sa, s.sb)) {
        s.solved = false;
        return s;
      }
      s.speed = planar::norm(v);
      const ModeCheck m = check_slide(p.hub, fa, sa0, fb, sb0, c.opt.loads);
      s.force = m.force_margin_n;
      s.torque = m.torque_margin_nmm;
      s.admissible = m.admissible;
      s.torque_nmm = m.torque_nmm;
      s.push_n = m.push_n;
      if (validity) {
        s.va = c.scene.valid(w, a);
        s.vb = c.scene.valid(w, b);
      }
      return s;
    }
    // The phase's force statistics over the samples taken.
    void record(const SlideState& s) const {
      if (!s.solved || !s.admissible) return;
      ph.max_friction_ratio = std::max(ph.max_friction_ratio, 1.0);
      ph.max_torque_nmm = std::max(ph.max_torque_nmm, s.torque_nmm);
      ph.max_push_n = std::max(ph.max_push_n, s.push_n);
    }
    void schedule(SlideWatch& w, double d) const {
      w.next_d = w.corner < 0 && w.gap > 0 ? d + std::floor(w.gap / rate(w) / kSlideStepRad) * kSlideStepRad : d;
    }
    void start() {
      watch = c.slide_watches(pose_at(ph, 0.0), a, b);
      PhasePose pp;
      prev = eval(0.0, pp);
      record(prev);
      v_bound = 2 * prev.speed + 50;
      for (auto& w : watch) {
        w.gap = c.watched(w, pp);
        schedule(w, 0.0);
      }
    }
    double bisect(double hi, const std::function<double(double)>& f) const {
      double lo = dprev;
      while (hi - lo > kAngleTolRad) {
        const double m = 0.5 * (lo + hi);
        (f(m) > 0 ? lo : hi) = m;
      }
      return hi;
    }
    // Slip distance (trapezoid) from the previous sample to `cur` at d, which becomes the previous.
    void advance(const SlideState& cur, double d) {
      ph.slip_mm += 0.5 * (std::fabs(prev.sa) + std::fabs(cur.sa) + std::fabs(prev.sb) + std::fabs(cur.sb)) * (d - dprev);
      prev = cur;
      dprev = d;
    }
    // Which watched quantity ends the phase first in (dprev, d], from the state `cur` at d
    // (pose pc): true when one does (into e).
    bool sample_ends(double d, const SlideState& cur, const PhasePose& pc) {
      auto at = [&](double m) {
        PhasePose q;
        return eval(m, q);
      };
      double best = kInf;
      auto take = [&](Ending::Kind k, double where, int which, Event ev = {}) {
        if (where < best) best = where, e.kind = k, e.d = where, e.which = which, e.ev = ev;
      };
      if (!cur.solved) {
        take(Ending::Singular, bisect(d, [&](double m) { return at(m).solved ? 1.0 : -1.0; }), -1);
        return true;
      }
      if (cur.sa * sa0 <= 0) take(Ending::SlipReverse, bisect(d, [&](double m) { return at(m).sa * sa0; }), 0);
      if (cur.sb * sb0 <= 0) take(Ending::SlipReverse, bisect(d, [&](double m) { return at(m).sb * sb0; }), 1);
      if (!(cur.force >= 0)) take(Ending::Lift, bisect(d, [&](double m) { return at(m).force; }), -1);
      if (!(cur.torque >= 0)) take(Ending::Torque, bisect(d, [&](double m) { return at(m).torque; }), -1);
      if (!cur.va) take(Ending::FeatureEnd, bisect(d, [&](double m) { return at(m).va ? 1.0 : -1.0; }), 0);
      if (!cur.vb) take(Ending::FeatureEnd, bisect(d, [&](double m) { return at(m).vb ? 1.0 : -1.0; }), 1);
      for (SlideWatch& w : watch) {
        if (w.next_d > d + 1e-12 && d < limit) continue;  // cannot have closed by d
        const double g = c.watched(w, pc);
        if (prev.solved && w.gap > 0 && g <= 0) {
          const double where = bisect(d, [&](double m) {
            PhasePose q;
            slide_pose(ph, m, q);
            return c.watched(w, q);
          });
          const PhasePose pr = pose_at(ph, where);
          if (c.scene.valid(wp(pr), w.p)) take(Ending::Contact, where, -1, contact_event(w.p, where));
        }
        w.gap = g;
        schedule(w, d);
      }
      return best < kInf;
    }
    static Event contact_event(const ContactPair& p, double where) {
      Event ev;
      ev.d = where;
      ev.kind = kind_of(p.kind);
      ev.a = p.wheel;
      ev.b = p.stair;
      ev.side = p.side;
      return ev;
    }
    // One sample with everything evaluated: true when the slide ends by d.
    bool fine_step(double d) {
      PhasePose pc;
      const SlideState cur = eval(d, pc);
      record(cur);
      if (cur.solved && cur.speed > v_bound) {  // faster than scheduled: every pair now
        v_bound = 2 * cur.speed + 50;
        for (auto& w : watch) w.next_d = 0;
      }
      if (sample_ends(d, cur, pc)) return true;
      if (d < limit) advance(cur, d);
      return false;
    }
    // The samples `ds` (after dprev) at once, where none of them ends the slide: the slide's
    // own quantities and the contacts' features at every sample, as one by one; a distance
    // watch due in the block only at its last sample when |g| there exceeds its speed bound
    // times the block (it cannot have changed sign and back in between), else at each sample
    // it is due, as one by one. False (nothing changed) where a sample would end the slide.
    bool block(const std::vector<double>& ds) {
      std::vector<SlideState> states(ds.size());
      std::vector<PhasePose> pose(ds.size());
      for (std::size_t i = 0; i < ds.size(); ++i) {
        states[i] = eval(ds[i], pose[i]);
        const SlideState& s = states[i];
        if (!s.solved || s.speed > v_bound || s.sa * sa0 <= 0 || s.sb * sb0 <= 0 || !(s.force >= 0) || !(s.torque >= 0) ||
            !s.va || !s.vb)
          return false;
      }
      const double d = ds.back(), span = d - dprev;
      if (d >= limit) return false;
      watch_scratch = watch;
      for (SlideWatch& w : watch_scratch) {
        if (w.next_d > d + 1e-12) continue;
        if (w.corner < 0) {
          const double g = c.watched(w, pose.back());
          if (std::fabs(g) > rate(w) * span && (g > 0 || w.gap <= 0)) {
            w.gap = g;
            schedule(w, d);
            continue;
          }
        }
        for (std::size_t i = 0; i < ds.size(); ++i) {
          if (w.next_d > ds[i] + 1e-12) continue;
          const double g = c.watched(w, pose[i]);
          if (w.gap > 0 && g <= 0) return false;
          w.gap = g;
          schedule(w, ds[i]);
        }
      }
      std::swap(watch, watch_scratch);
      for (std::size_t i = 0; i < ds.size(); ++i) record(states[i]), advance(states[i], ds[i]);
      return true;
    }
  };

  // A double slide: sampled every kSlideStepRad, every function that can end it is watched.
  // The candidate new contacts are many and mostly far: a pair whose gap G > 0 cannot close
  // before its material points have moved G, and they move at most |hub velocity| + reach per
  // radian, so it is evaluated again only at the last sample before that can happen (with the
  // largest hub speed seen so far, doubled, as the bound; a faster hub re-checks every pair).
  // Every sample where a pair could have closed is evaluated, so the events are those of
  // evaluating every pair at every sample. The samples are taken kSlideBlock at a time where
  // the contacts' features and the watches are clear over the block by a margin (SlideScan::
  // block), else one by one: the same samples, the same sums.
  Ending slide_ending(ClimbPhase& ph, double stop_d = kInf) const {
    SlideScan S(*this, ph, stop_d);
    S.start();
    std::vector<double> ds;
    double d = 0;
    for (;;) {
      // The next kSlideBlock samples, as the one-by-one scan steps them.
      ds.clear();
      double dn = d;
      for (int i = 0; i < kSlideBlock; ++i) {
        dn = std::min(dn + kSlideStepRad, S.limit);
        ds.push_back(dn);
        if (dn >= S.limit) break;
      }
      if (opt.proven_skips && ds.size() == static_cast<std::size_t>(kSlideBlock) && S.block(ds)) {
        d = ds.back();
        continue;
      }
      for (double di : ds) {
        if (S.fine_step(di)) return S.e;
        d = di;
        if (di >= S.limit) {
          S.e.d = S.limit;
          return S.e;
        }
      }
    }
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
    const WheelPose p0w = wp(p0);
    for (const ContactPair& p : pairs_near(scene, p0.hub, 2.0 * scene.wheel.r_max + st.riser_mm + 1.0, &p0w)) {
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
  // (Neither |gap| nor validity depends on the side: only the pairs kept are sided. A pair
  // touching on both features touches at a wheel point, within r_max of the hub: stair parts
  // farther than r_max + 1 mm are left out.)
  std::vector<ContactPair> touching(const PhasePose& pe, const PhasePose& before) const {
    std::vector<ContactPair> out;
    const WheelPose we = wp(pe), wb = wp(before);
    const double reach = opt.proven_skips ? scene.wheel.r_max + 1.0 : 2.0 * scene.wheel.r_max + 1.0;
    for (ContactPair p : pairs_near(scene, pe.hub, reach, nullptr))
      if (std::fabs(scene.gap(we, p)) <= 1e-6 && scene.valid(we, p)) {
        if (p.kind == PairKind::CornerCircle || p.kind == PairKind::CornerLine) p.side = side_at(scene, wb, p);
        out.push_back(p);
      }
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

  // The first phase: hub above the approach, the wheel resting on its lowest point.
  ClimbPhase approach_start() {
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
    return ph;
  }

  // Where a run stops besides the landing and a jam: at wheel rotation phi_stop (the phase in
  // force is cut there), once the hub has passed x_stop (after the phase that passes it), or
  // when the climb repeats over two whole cycles (until_steady, simulate_transient).
  struct RunStop {
    double phi_stop = kInf;
    double x_stop = kInf;
    bool steady = false;
    double x_steady_min = 0;      ///< steady stops only once the hub is past this
    /// Contact changes allowed, in steps of the per-step allowance: the stair's steps + 2 when
    /// < 0; a restart of the return map runs a few pitches and gets that many + 2.
    int guard_steps = -1;
    bool stopped_at_phi = false;  ///< out: the run reached phi_stop
  };
  /// Contact changes in a row at one pose (the wheel neither turns nor drops) after which a
  /// restart of the return map (guard_steps >= 0) is a loop: the few contacts touching there hand over to each other for ever (the
  /// transitions from one pose are a function of the contact in force). The same
  /// "too many contact changes" stop as the run's guard, reached without its 400 per step.
  static constexpr int kStillChangesLoop = 64;

  void run(RunStop& stop_at) { run_from(approach_start(), stop_at); }

  // A run stopped at x_stop can go on from where it stopped: the transition after the last
  // phase is still to be made.
  struct Pending {
    bool ok = false;
    ClimbPhase ph;
    PhasePose pe;
    Ending end;
  } pending;
  void resume(RunStop& stop_at) {
    if (!pending.ok) return;
    pending.ok = false;
    ClimbPhase ph = pending.ph;
    if (!(friction ? next_friction(ph, pending.pe, pending.end) : next_rigid(ph, pending.pe, pending.end))) return;
    run_from(ph, stop_at);
  }

  void run_from(ClimbPhase ph, RunStop& stop_at) {
    const double L = st.tread_mm;
    const double rmax = wheel.max_radius_mm;
    const double x_finish = (st.steps - 1) * L + 2 * rmax;
    // "No progress" cap on the rotation. A revolution carries the hub roughly three tip chords
    // (about 5 rmax) forward, so one revolution per rmax of path is a wide margin that still
    // scales with long treads; plus the per-step allowance.
    const double path_mm = st.approach_mm + st.steps * std::hypot(L, st.riser_mm) + 2 * rmax;
    const double phi_cap = 2 * kPi * (st.steps + 3) + 2 * kPi * path_mm / rmax;
    double next_steady_check = 2 * pitch;
    auto hub_now = [&](double phi) { return res.hub_at(phi); };
    const int guard_max = (friction ? 400 : 200) * (stop_at.guard_steps >= 0 ? stop_at.guard_steps : st.steps + 2);
    int still = 0;  // contact changes in a row without any motion
    // Local "no progress": a climbing wheel carries its hub about a tread forward per spoke
    // pitch, so three revolutions (nine pitches) in which the hub advances less than a quarter
    // tread are a wheel spinning in place (its tips slipping on a nosing, turn after turn). Its
    // contact sequence repeats, so it would spin on to the global cap above (about 2e5 deg on
    // a 150-step stair, 1.1 s of CPU per such climb).
    double mark_x = ph.hub_start.x, mark_phi = ph.phi_start_rad;
    for (int guard = 0;; ++guard) {
      if (guard > guard_max || (stop_at.guard_steps >= 0 && still > kStillChangesLoop)) {
        stop("no_progress", "no progress: too many contact changes", ph.hub_start, ph.contact.step);
        break;
      }
      // ---- how this phase ends
      Ending end;
      if (ph.motion == MotionKind::Pivot || ph.motion == MotionKind::Roll) {
        const double d_turn = ph.motion == MotionKind::Roll ? 2 * kPi : kPi;
        const double d_limit = std::min(d_turn, stop_at.phi_stop - ph.phi_start_rad);
        const Event ev = search.next_event(ph, d_limit);
        if (ev.d <= d_limit) {  // (the closed forms may report an event past the limit)
          end.kind = Ending::Contact;
          end.d = ev.d;
          end.ev = ev;
        }
        if (friction) {
          const Ending fe = single_force_ending(ph, std::min(end.d, d_limit));
          if (fe.kind != Ending::None && fe.d < end.d) end = fe;
        }
        if (end.kind == Ending::None && d_limit < d_turn) {  // the run's stop angle comes first
          ph.phi_end_rad = stop_at.phi_stop;
          ph.ended_by = "limit";
          res.phases.push_back(ph);
          stop_at.stopped_at_phi = true;
          break;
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
        end = slide_ending(ph, stop_at.phi_stop - ph.phi_start_rad);
        if (end.kind == Ending::None && ph.phi_start_rad + end.d >= stop_at.phi_stop) {
          ph.phi_end_rad = stop_at.phi_stop;
          ph.ended_by = "limit";
          res.phases.push_back(ph);
          stop_at.stopped_at_phi = true;
          break;
        }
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
      still = end.d == 0 ? still + 1 : 0;
      const PhasePose pe = pose_at(ph, end.d);
      if (pe.hub.x >= x_finish) break;
      if (pe.hub.x >= stop_at.x_stop) {
        pending = {true, ph, pe, end};
        break;
      }
      if (ph.phi_end_rad > phi_cap) {
        stop("no_progress", "no progress: the wheel turned " + fmt(rad_to_deg(ph.phi_end_rad)) +
                                " deg without reaching the landing", pe.hub, ph.contact.step);
        break;
      }
      if (pe.hub.x > mark_x + L / 4) {
        mark_x = pe.hub.x;
        mark_phi = ph.phi_end_rad;
      } else if (ph.phi_end_rad - mark_phi > kSpinInPlaceTurnRad) {
        stop("no_progress", "no progress: the wheel turned " + fmt(rad_to_deg(ph.phi_end_rad - mark_phi)) +
                                " deg while its hub advanced less than a quarter tread (" + fmt(L / 4) +
                                " mm): it spins in place", pe.hub, ph.contact.step);
        break;
      }
      res.steps_simulated = std::max(res.steps_simulated, clamped_int(std::floor(pe.hub.x / L)) + 1);
      if (stop_at.steady && ph.phi_end_rad >= next_steady_check) {
        next_steady_check = ph.phi_end_rad + pitch / 2;
        if (repeats_over_two_cycles(hub_now, ph.phi_end_rad, opt.output_step_rad, L, st.riser_mm,
                                    opt.steady_tol_mm, pitch) &&
            pe.hub.x > std::max(2 * L, stop_at.x_steady_min))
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

  // ---------------------------------------------------------------- restarts (the return map)

  // The wheel at rest at angle theta above hub_x (rest_height) and the motion the contact
  // model starts there from the contacts touching: friction, the transitions' own choice
  // (choose); rigid, the one touching pair the others come free of, a riser face jamming.
  // False when no motion is admissible: the step from this state jams (res says why).
  bool start_at_rest(double hub_x, double theta, ClimbPhase& ph) {
    PhasePose pe;
    pe.hub = {hub_x, rest_height(scene, hub_x, theta)};
    pe.theta_rad = theta, pe.cos_theta = std::cos(theta), pe.sin_theta = std::sin(theta), pe.ic = pe.hub;
    if (friction) {
      std::string why;
      const auto nx = choose(pe, pe, 0.0, {}, std::nullopt, [](const ClimbPhase&) { return false; }, why);
      if (!nx) {
        stop("wedged", "no admissible motion from rest: " + why, pe.hub, clamped_int(std::floor(hub_x / st.tread_mm)) + 1);
        return false;
      }
      enter(ph, *nx);
      return true;
    }
    const std::vector<ContactPair> T = touching(pe, pe);
    for (const auto& q : T)
      if (on_riser(scene, q)) {
        res.riser_hit = true;
        stop("riser_face", "the " + scene.kind(q) + " contact at rest jams (step " + std::to_string(scene.stair_step(q)) + ")",
             pe.hub, scene.stair_step(q));
        return false;
      }
    for (const auto& q : T) {
      const ClimbPhase nx = single_phase(pe, 0.0, q);
      bool free = true;
      for (const auto& o : T) free = free && (o == q || separates(nx, o));
      if (free) {
        enter(ph, nx);
        return true;
      }
    }
    stop("wedged", "the wheel at rest is wedged between its contacts", pe.hub, T.empty() ? 0 : scene.stair_step(T.front()));
    return false;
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

namespace {
// The features' geometry at a pose into `w` (its arcs and links resized; owners untouched).
void place_features(const WheelFeatures& f, Vec2 hub, double theta, WorldWheel& w) {
  const double c = std::cos(theta), sn = std::sin(theta);
  w.arcs.resize(f.arcs.size());
  w.links.resize(f.links.size());
  for (std::size_t i = 0; i < f.arcs.size(); ++i) {
    planar::Arc& a = w.arcs[i];
    a = f.arcs[i];
    a.centre = hub + planar::rotate_cs(f.arcs[i].centre, c, sn);
    a.start_rad = f.arcs[i].start_rad + theta;
  }
  for (std::size_t i = 0; i < f.links.size(); ++i)
    w.links[i] = {hub + planar::rotate_cs(f.links[i].a, c, sn), hub + planar::rotate_cs(f.links[i].b, c, sn)};
}
}  // namespace

WorldWheel wheel_in_world(const WheelFeatures& f, Vec2 hub, double theta) {
  WorldWheel w;
  place_features(f, hub, theta, w);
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

namespace {

// Uniform output samples of a piecewise motion.
std::vector<ClimbSample> sample_phases(const std::vector<ClimbPhase>& phases, const Scene& scene, double out_step) {
  std::vector<ClimbSample> samples;
  if (phases.empty()) return samples;
  const double phi0 = phases.front().phi_start_rad, phi_end = phases.back().phi_end_rad;
  const auto n_samples = static_cast<std::size_t>(std::floor((phi_end - phi0) / out_step + 1e-9)) + 1;
  samples.reserve(n_samples);
  std::size_t pi = 0;
  for (std::size_t i = 0; i < n_samples; ++i) {
    const double phi = phi0 + out_step * static_cast<double>(i);
    while (pi + 1 < phases.size() && phases[pi + 1].phi_start_rad <= phi) ++pi;
    const ClimbPhase& p = phases[pi];
    const PhasePose ps = pose_at(p, p.motion == MotionKind::Drop ? p.drop_mm : phi - p.phi_start_rad);
    ClimbSample s;
    s.phi_rad = phi;
    s.hub = ps.hub;
    s.theta_rad = ps.theta_rad;
    s.info = p.contact;
    s.motion = p.motion;
    if (p.motion == MotionKind::Pivot) s.contact = p.pivot;
    else if (p.motion == MotionKind::Roll) s.contact = ps.ic;
    else s.contact = scene.frame(wp(ps), p.pair).point;
    samples.push_back(s);
  }
  return samples;
}

// Spoke-riser check (paper, section "Parameters of the Wheels": the geometric demands
// "ensure that the spokes will not collide with the vertical surface of the stairs"): the
// least horizontal gap between each riser face (its open height band, below the nosing) and
// the wheel parts within that band, leaving out the part resting on that riser's nosing.
struct RiserClearance {
  double best_mm = kInf;
  int step = 0;
};
RiserClearance riser_clearance(const std::vector<ClimbSample>& samples, const std::vector<ClimbPhase>& phases,
                               const Scene& scene, const StairProfile& st, double rmax, bool skips) {
  RiserClearance c;
  const double L = st.tread_mm;
  std::size_t pi_c = 0;
  WorldWheel ww;
  ww.arc_owner = scene.wheel.arc_owner;
  ww.link_owner = scene.wheel.link_owner;
  for (const auto& s : samples) {
    while (pi_c + 1 < phases.size() && phases[pi_c + 1].phi_start_rad <= s.phi_rad) ++pi_c;
    bool placed = false;  // the features in the world at this sample, placed when first needed
    // Risers within reach: riser k (segment 2k - 1) stands at x = (k - 1) L.
    const int k_lo = std::max(1, clamped_int(std::floor((s.hub.x - rmax - 1) / L)) + 1);
    const int k_hi = std::min(st.steps, clamped_int(std::ceil((s.hub.x + rmax + 1) / L)) + 1);
    for (int kr = k_lo; kr <= k_hi; ++kr) {
      const StairSeg& q = scene.stair.segs[ix(2 * kr - 1)];
      const double xr = q.seg.a.x;
      if (std::fabs(xr - s.hub.x) > rmax + 1) continue;
      const double y0 = q.seg.a.y, y1 = q.seg.b.y - 1e-9;
      // No point of the wheel (all within rmax of the hub) reaches the band closer than the
      // best gap so far: nothing on this riser can be taken.
      if (skips && (xr - (s.hub.x + rmax) >= c.best_mm + 1e-6 || s.hub.y + rmax < y0 - 1e-6 || s.hub.y - rmax > y1 + 1e-6))
        continue;
      if (!placed) place_features(scene.wheel, s.hub, s.theta_rad, ww), placed = true;
      // Is a part (of `owner`) resting on this riser's nosing now or from the next contact event on?
      auto resting = [&](const FeatureOwner& owner) {
        for (std::size_t pj = pi_c; pj <= pi_c + 1 && pj < phases.size(); ++pj)
          for (const ContactInfo* ci : {&phases[pj].contact, &phases[pj].contact2}) {
            if (ci == &phases[pj].contact2 && phases[pj].motion != MotionKind::DoubleSlide) continue;
            if (ci->stair_part == StairPart::Nosing && ci->step == q.step && ci->spoke == owner.spoke &&
                ci->wheel_part == owner.part)
              return true;
          }
        return false;
      };
      // A feature whose bounding box misses the band, or lies farther from the riser than the
      // best gap so far (1e-9 mm of round-off margin), cannot change the result: skipped.
      auto can_matter = [&](double x_max, double y_lo, double y_hi) {
        return y_hi >= y0 - 1e-9 && y_lo <= y1 + 1e-9 && !(xr - x_max >= c.best_mm + 1e-9);
      };
      auto bounds_match = [&](const auto& feature) {
        if constexpr (std::is_same_v<std::decay_t<decltype(feature)>, planar::Arc>)
          return can_matter(feature.centre.x + feature.radius_mm, feature.centre.y - feature.radius_mm,
                            feature.centre.y + feature.radius_mm);
        else
          return can_matter(std::max(feature.a.x, feature.b.x), std::min(feature.a.y, feature.b.y),
                            std::max(feature.a.y, feature.b.y));
      };
      auto take = [&](const auto& feature, const FeatureOwner& owner) {
        double mx = 0;
        if (bounds_match(feature) && !resting(owner) && planar::max_x_in_band(feature, y0, y1, mx) && mx <= xr + 1e-6 &&
            xr - mx < c.best_mm) {
          c.best_mm = xr - mx;
          c.step = q.step;
        }
      };
      // Arc k, then link k.
      for (std::size_t k = 0; k < std::max(ww.arcs.size(), ww.links.size()); ++k) {
        if (k < ww.arcs.size()) take(ww.arcs[k], ww.arc_owner[k]);
        if (k < ww.links.size()) take(ww.links[k], ww.link_owner[k]);
      }
    }
  }
  return c;
}

// ------------------------------------------------------------------ the return map (§19)

// Where the return map takes over from the simulated approach: the first phase end with the
// hub past x_handover; the section angle in the middle of the longest sticking single-contact
// phase (pivot or roll) of the spoke pitch before it.
struct Section {
  bool ok = false;
  double phi = 0, theta = 0;
  int step = 0;         // the state is measured from the nosing of this step, at (step - 1) L
  double state = 0;
  std::vector<double> history;  // the approach's earlier crossing and this one, when both stick
};

bool sticking_single(const ClimbPhase& p) { return p.motion == MotionKind::Pivot || p.motion == MotionKind::Roll; }

Section choose_section(const ClimbResult& res, double pitch, double x_handover) {
  Section sec;
  const auto& ph = res.phases;
  std::size_t h = ph.size();
  for (std::size_t i = 0; i < ph.size(); ++i)
    if (pose_at(ph[i], ph[i].motion == MotionKind::Drop ? ph[i].drop_mm : ph[i].phi_end_rad - ph[i].phi_start_rad).hub.x >=
        x_handover) {
      h = i;
      break;
    }
  if (h == ph.size()) return sec;
  const double w1 = ph[h].phi_end_rad, w0 = w1 - pitch;
  double best = -1, mid = 0;
  for (std::size_t i = 0; i <= h; ++i) {
    if (!sticking_single(ph[i])) continue;
    const double a = std::max(ph[i].phi_start_rad, w0), b = std::min(ph[i].phi_end_rad, w1);
    if (b - a > best) best = b - a, mid = 0.5 * (a + b);
  }
  if (best <= 0) return sec;
  const double L = res.stair.tread_mm;
  sec.ok = true;
  sec.phi = mid;
  sec.theta = res.theta_at(mid);
  const Vec2 hub = res.hub_at(mid);
  sec.step = clamped_int(std::floor(hub.x / L)) + 1;
  sec.state = hub.x - (sec.step - 1) * L;
  // The crossing one pitch earlier is an iterate of the map when that step, too, crossed the
  // section in a sticking single contact (a restart from rest continues it exactly).
  if (mid - pitch >= 0) {
    auto it = std::upper_bound(ph.begin(), ph.end(), mid - pitch,
                               [](double v, const ClimbPhase& p) { return v < p.phi_start_rad; });
    const ClimbPhase& prev = it == ph.begin() ? ph.front() : *(it - 1);
    const double x_prev = res.hub_at(mid - pitch).x;
    if (sticking_single(prev) && x_prev > 2 * res.wheel.max_radius_mm) sec.history = {x_prev - (sec.step - 2) * L, sec.state};
  }
  return sec;
}

// P: the state one spoke pitch after rest at state s on the section's step, one step higher.
struct ReturnMap {
  const Pro3Wheel& wheel;
  const ClimbOptions& opt;
  const StairProfile& st;
  const Scene& scene;
  const Section& sec;
  double pitch;

  // Every one-pitch run, by state: a run from rest is a function of s, so the orbit search,
  // the validity check and the reports share them (the same runs, computed once).
  struct Run {
    ClimbResult result;
    std::optional<Vec2> hub;
  };
  mutable std::map<double, Run> runs;

  // Runs `periods` spoke pitches from rest at s into `run`; the hub at the end, or nullopt.
  std::optional<Vec2> run(double s, ClimbResult& run, double periods = 1) const {
    if (periods == 1) {
      if (const auto it = runs.find(s); it != runs.end()) {
        run = it->second.result;
        return it->second.hub;
      }
    }
    Climber c(wheel, opt, st, scene, run);
    ClimbPhase ph;
    std::optional<Vec2> hub;
    if (c.start_at_rest(s + (sec.step - 1) * st.tread_mm, sec.theta, ph)) {
      Climber::RunStop stop;
      stop.phi_stop = periods * pitch;
      stop.guard_steps = static_cast<int>(std::ceil(periods)) + 2;
      c.run_from(ph, stop);
      if (run.status == "ok" && stop.stopped_at_phi) hub = run.hub_at(stop.phi_stop);
    }
    if (periods == 1) runs.emplace(s, Run{run, hub});
    return hub;
  }
  orbit::MapValue operator()(double s) const {
    ClimbResult r;
    const auto hub = run(s, r);
    if (!hub) return {false, 0};
    return {true, hub->x - sec.step * st.tread_mm};
  }
};

// Where along its spoke the contact of a phase's first instant lies: the arc length from the
// spoke's root to the contact on the spoke's arc, mm (the tip is L_Arc from the root); NaN for
// a contact that is not on a spoke's arc or its ends (a link, the hub).
double contact_along_spoke(const Scene& sc, const ClimbPhase& ph) {
  const WheelFeatures& f = sc.wheel;
  const ContactPair& q = ph.pair;
  const PhasePose p = pose_at(ph, 0.0);
  auto along = [&](int arc, double angle) {
    const auto& a = f.arcs[ix(arc)];
    if (f.arc_owner[ix(arc)].part != WheelPart::Arc) return std::numeric_limits<double>::quiet_NaN();
    double root_offset = 0;
    for (const auto& v : f.vertices)
      if (v.arc == arc && v.part == WheelPart::Root) {
        const Vec2 d = v.b - a.centre;
        root_offset = a.offset_of(std::atan2(d.y, d.x));
        if (root_offset > a.sweep_rad) root_offset = 0;
      }
    double off = a.offset_of(angle);
    if (off > a.sweep_rad) off = off > a.sweep_rad + 0.5 * (2 * kPi - a.sweep_rad) ? 0 : a.sweep_rad;
    return a.radius_mm * std::fabs(off - root_offset);
  };
  switch (q.kind) {
    case PairKind::VertexLine: {
      const WheelVertex& v = f.vertices[ix(q.wheel)];
      if (v.arc < 0) return std::numeric_limits<double>::quiet_NaN();
      const Vec2 d = v.b - f.arcs[ix(v.arc)].centre;
      return along(v.arc, std::atan2(d.y, d.x));
    }
    case PairKind::CircleLine: {
      const Vec2 d = planar::rotate_cs(-1.0 * sc.stair.segs[ix(q.stair)].n, p.cos_theta, -p.sin_theta);
      return along(q.wheel, std::atan2(d.y, d.x));
    }
    case PairKind::CornerCircle: {
      const Vec2 d = climb::to_body(wp(p), sc.stair.corners[ix(q.stair)].p) - f.arcs[ix(q.wheel)].centre;
      return along(q.wheel, std::atan2(d.y, d.x));
    }
    case PairKind::CornerLine: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Where the next spoke touches down in a step: along that spoke, at the first phase of the step
// whose contact is on another spoke than the one carrying the wheel at the section.
double touchdown_along_spoke(const Scene& sc, const std::vector<ClimbPhase>& phases) {
  for (std::size_t i = 1; i < phases.size(); ++i)
    if (phases[i].contact.spoke >= 0 && phases[i].contact.spoke != phases.front().contact.spoke)
      return contact_along_spoke(sc, phases[i]);
  return std::numeric_limits<double>::quiet_NaN();
}

OrbitFixedPoint fixed_point_of(const orbit::FixedPoint& f) {
  return {f.state, f.multiplier, f.slope_left, f.slope_right, f.stable, f.marginal};
}

// The orbit decides (ClimbOptions::until_steady): the section, the map's fixed points and the
// fate of the approach's state; the orbit's cycle; a jam the drift leads to (res.status).
void analyse_orbit(ClimbResult& res, const ReturnMap& P, bool scan) {
  const ClimbOptions& opt = P.opt;
  const Section& sec = P.sec;
  const double pitch = P.pitch, L = P.st.tread_mm;
  if (!sec.ok) return;
  ClimbOrbit& o = res.orbit;
  o.analysed = true;
  o.theta_section_rad = std::remainder(sec.theta, pitch);
  o.phi_section_rad = sec.phi;
  o.section_step = sec.step;
  o.start_state_mm = sec.state;
  orbit::OrbitOptions oo;
  oo.period = L;
  oo.settle_tol = opt.steady_tol_mm;
  oo.marginal_band = kMarginalMultiplierBand;
  oo.scan = scan;
  oo.reuse_evaluations = opt.verdict_only;
  const orbit::OrbitSearch r = orbit::find_periodic_orbit(P, sec.state, oo, sec.history);
  o.found = r.found;
  o.fate = orbit::to_string(r.fate);
  o.method = "section: wheel angle " + fmt(rad_to_deg(o.theta_section_rad)) + " deg (mod " + fmt(rad_to_deg(pitch)) +
             " deg), state: hub position along the tread from the nosing, wheel at rest; " + r.method;
  o.drift_mm = r.drift;
  o.fast_drift = r.fast_drift;
  o.evaluations = r.evaluations;
  o.scanned = r.scanned;
  for (const auto& f : r.fixed_points) o.fixed_points.push_back(fixed_point_of(f));
  if (r.has_orbit) {
    o.has_fixed_point = true;
    o.fixed_point_mm = r.orbit.state;
    o.multiplier = r.orbit.multiplier;
    o.stable = r.orbit.stable;
    o.marginal = r.orbit.marginal;
  }
  if (r.found) {
    o.steps_to_settle = sec.step + r.steps;
    ClimbResult one;
    o.fixed_point_sticks = P.run(r.orbit.state, one) && !one.phases.empty() && sticking_single(one.phases.back());
    if (o.fixed_point_sticks) {
      // Where the orbit's contact lies on its stair part at the section: strictly inside it, or
      // the orbit rests on a corner (a tip at a tread's end), decided at round-off by the rest pose.
      const ClimbPhase& c0 = one.phases.front();
      const Vec2 cp = c0.motion == MotionKind::Roll ? pose_at(c0, 0).ic : c0.pivot;
      const double nosing_x = (c0.contact.step - 1) * L, nosing_y = c0.contact.step * P.st.riser_mm;
      const double along = c0.contact.stair_part == StairPart::Riser ? nosing_y - cp.y : cp.x - nosing_x;
      const double extent = c0.contact.stair_part == StairPart::Riser ? P.st.riser_mm : L;
      if (c0.contact.stair_part == StairPart::Tread || c0.contact.stair_part == StairPart::Riser)
        o.fixed_point_on_corner = !(along > 1e-6 && along < extent - 1e-6);
    }
  }
  // Where the next spoke touches down along itself, in the step from the approach's state and in
  // the step after: the drift the map gives, read on the wheel (the paper's B1: "closer and
  // closer to the spoke's end").
  if (!opt.verdict_only && !r.found) {
    ClimbResult r0, r1;
    if (P.run(sec.state, r0) && !r0.phases.empty()) {
      o.contact_along_spoke_mm = touchdown_along_spoke(P.scene, r0.phases);
      if (P.run(sec.state + r.drift, r1) && !r1.phases.empty())
        o.contact_along_spoke_next_mm = touchdown_along_spoke(P.scene, r1.phases);
    }
  }
  if (r.fate == orbit::Fate::Jams && res.status == "ok") {
    ClimbResult jam;
    P.run(r.jam_state, jam);
    const int ahead = r.steps;
    res.status = "cannot_climb";
    res.jam = jam.jam.empty() ? "no_progress" : jam.jam;
    res.where_step = jam.where_step + ahead;
    res.where_x_mm = jam.where_x_mm + ahead * L;
    res.reason = ahead == 0 ? jam.reason
                            : "the step-to-step map drifts " + fmt(std::fabs(r.drift)) + " mm per step " +
                                  (r.drift > 0 ? "forward" : "back") + " along the treads into a jam " +
                                  (r.steps_exact ? "" : "about ") + std::to_string(ahead) + " steps later: " + jam.reason;
  }
}

// The orbit's cycle (two spoke pitches from the fixed point, on the section's step) and its
// contact at the section, once the orbit decides.
void orbit_cycle(ClimbResult& res, const ReturnMap& P) {
  ClimbOrbit& o = res.orbit;
  ClimbResult cyc;
  if (!P.run(o.fixed_point_mm, cyc, 2)) return;
  o.cycle = cyc.phases;
  o.contact = cyc.phases.front().contact;
  const ClimbPhase& c0 = cyc.phases.front();
  const Vec2 cp = c0.motion == MotionKind::Roll ? pose_at(c0, 0).ic : c0.pivot;
  const StairPart part = c0.contact.stair_part;
  const double nosing_x = (c0.contact.step - 1) * P.st.tread_mm, nosing_y = c0.contact.step * P.st.riser_mm;
  o.contact_from_nosing_mm = part == StairPart::Riser ? nosing_y - cp.y : cp.x - nosing_x;
}

// The map restarts the wheel at rest on the section: it describes the climb only where that
// restart continues the simulated climb. Checked where the climb crosses the section after the
// approach: the climb simulated one pitch further must land where P(s0) = s0 + g(s0) says
// (1e-6 mm), and the orbit's own crossing must again be a sticking single contact (else the next
// restart from rest is not the climb's next step). Otherwise the simulation decides.
constexpr int kMapCheckPitches = 3;
void check_map_continues_climb(ClimbResult& res, Climber& climber, const ClimbOptions& opt, double pitch, bool sim_ok,
                               const std::function<std::optional<double>(double)>& map) {
  ClimbOrbit& o = res.orbit;
  if (!o.decides || res.phases.empty()) return;
  const double L = res.stair.tread_mm;
  double map_k = o.start_state_mm + o.drift_mm;
  for (int k = 1; k <= kMapCheckPitches; ++k) {
    const double phi_k = o.phi_section_rad + k * pitch;
    for (int i = 0; i < 8 && !opt.simulate_transient && res.status == "ok" && climber.pending.ok &&
                    res.phases.back().phi_end_rad < phi_k;
         ++i) {
      Climber::RunStop more;
      more.x_stop = res.phases.back().hub_start.x + L;
      climber.resume(more);
    }
    if (res.phases.back().phi_end_rad < phi_k) {
      if (sim_ok && res.status != "ok" && res.orbit.fate != "jams") {
        o.decides = false;
        o.not_deciding = "the simulated climb jams " + std::to_string(k) + " pitches after the section, where the map goes on";
        return;
      }
      break;
    }
    const double sim_k = res.hub_at(phi_k).x - (o.section_step - 1 + k) * L;
    if (!(std::fabs(sim_k - map_k) <= 1e-6)) {
      o.decides = false;
      o.not_deciding = "the restart from rest does not continue the simulated climb (" + std::to_string(k) +
                       " pitches after the section: " + fmt(sim_k) + " mm simulated, " + fmt(map_k) + " mm from the map)";
      return;
    }
    if (k == kMapCheckPitches) break;
    const auto next = map(map_k);
    if (!next) break;
    map_k += *next - map_k;  // s + g(s), as the orbit search iterates: the same (cached) restarts
  }
  if (o.found && !o.fixed_point_sticks) {
    o.decides = false;
    o.not_deciding = "the orbit does not cross the section in a sticking single contact";
  } else if (o.found && o.fixed_point_on_corner) {
    o.decides = false;
    o.not_deciding = "the orbit's contact at the section lies on a corner of the stair (a tip at a tread's end), "
                     "where the rest pose and the continued motion part at round-off";
  }
}

}  // namespace

// Paper, section "Wheelbase Identification": "We assume there is no slippage between the
// spokes and the stairs" (ContactModel::Rigid); ContactModel::Friction keeps that rule while
// Coulomb friction can carry it (docs/paper-notes.md §15). The stair is the paper's parallel
// stair of tread L_s and riser H_s (section "Work Scenario Definition"). With until_steady the
// steady state is the periodic orbit of the step-to-step map (docs/paper-notes.md §19).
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
  const double pitch = wheel.spoke_pitch_rad();

  const Scene scene{wheel_features(wheel), build_stair(st)};
  // The return map takes over once the hub is one tread beyond the wheel's reach from the
  // approach, and at least two treads up: every restart then sees the repeating stair.
  const double x_handover = std::max(2 * rmax + L, 2 * L);
  Climber climber(wheel, opt, st, scene, res);
  const bool by_orbit = opt.until_steady && opt.decide_by_orbit;
  {
    Climber::RunStop stop;
    if (opt.until_steady && (opt.simulate_transient || !opt.decide_by_orbit)) stop.steady = true;
    if (by_orbit && opt.simulate_transient) stop.x_steady_min = x_handover;
    if (by_orbit && !opt.simulate_transient) stop.x_stop = x_handover;
    climber.run(stop);
  }

  // The periodic orbit decides the verdict (until_steady, docs/paper-notes.md §19).
  if (by_orbit) {
    const bool sim_ok = res.status == "ok";
    const Section sec = choose_section(res, pitch, x_handover);
    const ReturnMap P{wheel, opt, st, scene, sec, pitch, {}};
    analyse_orbit(res, P, !opt.verdict_only && opt.simulate_transient);
    ClimbOrbit& o = res.orbit;
    if (o.analysed) {
      check_map_continues_climb(res, climber, opt, pitch, sim_ok, [&](double s) -> std::optional<double> {
        const orbit::MapValue v = P(s);
        return v.defined ? std::optional<double>(v.next) : std::nullopt;
      });
    }
    // The steady cycle is the orbit's only where the orbit decides.
    if (o.analysed && o.decides && o.found && !opt.verdict_only) orbit_cycle(res, P);
    if (o.analysed && !o.decides && !opt.simulate_transient && res.status == "ok") {
      // The map does not describe this climb: the simulation decides, run on until it repeats.
      Climber::RunStop more;
      more.steady = true;
      more.x_steady_min = x_handover;
      climber.resume(more);
    }
    if (o.analysed && o.decides) {
      // No orbit the approach reaches: whether the drifting climb jams on the way up
      // (cannot_climb) or reaches the landing drifting (no_steady_state) the climb itself says,
      // simulated on to the landing (fast drifts; a slow one was followed over the map's scan).
      if (o.fast_drift && !opt.simulate_transient && !opt.stop_when_not_ok && res.status == "ok") {
        Climber::RunStop more;
        climber.resume(more);
      }
      // A settling orbit decides; a jam the output simulation meets later (after the checked
      // pitches) is the transient's and is reported as such.
      if (o.found && res.status != "ok" && res.where_x_mm > res.hub_at(o.phi_section_rad).x + kMapCheckPitches * L) {
        res.transient_jam = res.jam, res.transient_reason = res.reason, res.transient_where_step = res.where_step;
        res.status = "ok", res.jam.clear(), res.reason.clear(), res.where_step = 0, res.where_x_mm = 0;
      }
      if (o.fast_drift && res.status != "ok") o.fate = "jams";
    }
  }

  // Contact statistics.
  for (const auto& p : res.phases) {
    res.slip_mm += p.slip_mm;
    res.max_friction_ratio = std::max(res.max_friction_ratio, p.max_friction_ratio);
    res.max_torque_nm = std::max(res.max_torque_nm, p.max_torque_nmm / 1000.0);
    res.max_push_n = std::max(res.max_push_n, p.max_push_n);
  }

  // Uniform output samples.
  const double out_step = opt.verdict_only ? kPi / 180.0 : opt.output_step_rad;
  res.samples = sample_phases(res.phases, scene, out_step);

  // Steady state of the simulation: hub(phi + p) - hub(phi) = (L, H), on the stair (not the landing).
  {
    std::vector<SteadySample> ss;
    ss.reserve(res.samples.size());
    for (const auto& s : res.samples) ss.push_back({s.phi_rad, s.hub, s.contact, s.info.stair_part});
    const double x_last = (st.steps - 1) * L;  // top nosing
    const SteadyState sst = analyse_steady_state(ss, out_step, L, H, x_last, opt.steady_tol_mm,
                                                 [&res](double phi) { return res.hub_at(phi); }, pitch);
    res.drift_mm = sst.drift_mm;
    res.steady = sst.steady;
    res.steady_phi_start_rad = sst.phi_start_rad;
    res.steady_phi_end_rad = sst.phi_end_rad;
    res.steady_residual_mm = sst.residual_mm;
    res.steady_from_step = sst.from_step;
  }
  if (res.orbit.analysed && res.orbit.decides) {
    res.steady = res.status == "ok" && res.orbit.found;
    res.drift_mm = std::fabs(res.orbit.drift_mm);
    if (res.steady) res.steady_from_step = res.orbit.steps_to_settle;
    for (const auto& p : res.orbit.cycle) {  // the steady state's own force needs
      res.max_friction_ratio = std::max(res.max_friction_ratio, p.max_friction_ratio);
      res.max_torque_nm = std::max(res.max_torque_nm, p.max_torque_nmm / 1000.0);
      res.max_push_n = std::max(res.max_push_n, p.max_push_n);
    }
  }

  if (!opt.verdict_only) {
    RiserClearance c = riser_clearance(res.samples, res.phases, scene, st, rmax, opt.proven_skips);
    if (!res.orbit.cycle.empty()) {  // the steady state's own clearance: the orbit's cycle
      const RiserClearance oc = riser_clearance(sample_phases(res.orbit.cycle, scene, out_step), res.orbit.cycle, scene, st, rmax, opt.proven_skips);
      if (oc.best_mm < c.best_mm) c = oc;
      for (const auto& p : res.orbit.cycle)
        if ((p.contact.stair_part == StairPart::Riser) ||
            (p.motion == MotionKind::DoubleSlide && p.contact2.stair_part == StairPart::Riser))
          res.riser_hit = true;
    }
    const bool touched = res.riser_hit || res.riser_contacts > 0;
    res.riser_hit = touched || c.best_mm <= 1e-9;
    res.riser_clearance_mm = res.riser_hit ? 0.0 : (c.best_mm < kInf ? c.best_mm : 0.0);
    if (res.riser_clearance_step == 0) res.riser_clearance_step = c.step;
  }
  return res;
}

std::string no_steady_state_reason(const ClimbResult& c) {
  if (c.status != "ok" || c.steady) return "";
  const ClimbOrbit& o = c.orbit;
  if (!o.analysed || !o.decides)
    return "no periodic cycle within " + std::to_string(c.stair.steps) + " steps; drift " + fmt(c.drift_mm) +
           " mm per step at the end";
  const std::string drift = "the step-to-step map drifts " + fmt(std::fabs(o.drift_mm)) + " mm per step " +
                            (o.drift_mm >= 0 ? "forward" : "back") + " along the treads";
  if (!o.has_fixed_point) return "no periodic orbit: " + drift + " and never settles";
  const std::string at = "the periodic orbit at " + fmt(o.fixed_point_mm) + " mm from the nosing (multiplier " +
                         fmt(o.multiplier) + ")";
  if (o.marginal) return at + " is marginal (within " + fmt(kMarginalMultiplierBand) + " of 1); " + drift;
  if (!o.stable) return at + " repels; " + drift;
  return at + " is stable but the approach does not reach it; " + drift;
}

double climb_rest_height(const Pro3Wheel& wheel, const StairProfile& stair, double hub_x, double theta) {
  StairProfile st = stair;
  if (st.approach_mm == 0) st.approach_mm = 2 * wheel.max_radius_mm + 50;
  if (st.landing_mm == 0) st.landing_mm = 2 * st.tread_mm + 3 * wheel.max_radius_mm;
  const Scene scene{wheel_features(wheel), build_stair(st)};
  return rest_height(scene, hub_x, theta);
}

Vec2 ClimbResult::steady_hub(double phi) const {
  const double p = wheel.spoke_pitch_rad();
  const double base = steady_cycle_start_rad();
  const double q = std::floor((phi - base) / p);
  const double m = phi - base - q * p;
  const Vec2 step{stair.tread_mm, stair.riser_mm};
  if (orbit.analysed && !orbit.cycle.empty()) {
    auto it = std::upper_bound(orbit.cycle.begin(), orbit.cycle.end(), base + m,
                               [](double v, const ClimbPhase& ph) { return v < ph.phi_start_rad; });
    const ClimbPhase& ph = it == orbit.cycle.begin() ? orbit.cycle.front() : *(it - 1);
    const Vec2 h = ph.motion == MotionKind::Drop ? pose_at(ph, ph.drop_mm).hub : pose_at(ph, base + m - ph.phi_start_rad).hub;
    return h + q * step;
  }
  return hub_at(base + m) + q * step;
}

double ClimbResult::steady_cycle_start_rad() const {
  if (orbit.analysed && !orbit.cycle.empty()) return 0;
  // The latest whole cycle that is verified periodic together with the next one.
  return std::max(steady_phi_start_rad, steady_phi_end_rad - 2.0 * wheel.spoke_pitch_rad());
}

}  // namespace wheelleg
