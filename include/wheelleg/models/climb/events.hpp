#pragma once
/// @file events.hpp
/// Event search of the climb: the first wheel angle at which the moving wheel meets a new
/// part of the stair, or a contact it rides on ends. Pivot phases are solved in closed form
/// (every point moves on a circle: each contact condition is A cos(x) = B); rolling phases
/// by a Lipschitz branch-and-bound that cannot skip a root, refined by bisection to 1e-13
/// rad; phases without a closed form or a Lipschitz bound (double slides, drops, force
/// limits) by `first_crossing`, a sampled bracket refined by bisection. No I/O.
#include <array>
#include <functional>
#include <limits>
#include <vector>

#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/models/climb/motion.hpp"

namespace wheelleg::climb {

/// Kinds of events: a new contact of a pair (VertexSeg, ArcSeg, CornerArc, CornerLink), an
/// arc becoming tangent to a face through the pivot (Tangent), a rolling contact reaching the
/// end of its arc (ArcEnd) or of its face (SegEnd).
enum class EvKind { VertexSeg, ArcSeg, CornerArc, CornerLink, ArcEnd, SegEnd, Tangent };
struct Event {
  double d = std::numeric_limits<double>::infinity();
  EvKind kind = EvKind::VertexSeg;
  int a = -1;   ///< vertex / arc / link index
  int b = -1;   ///< segment / corner index
  int side = 1; ///< corner contacts: +1 corner outside circle / left of link, -1 otherwise
};

/// The contact pair an event closes (Tangent becomes CircleLine; ArcEnd/SegEnd have none).
ContactPair pair_of(const Event& e);
/// The event kind of a pair.
EvKind kind_of(PairKind k);

/// Event search over one scene. `set_current` names the pair in force, which the search
/// leaves out (it is touching by construction).
///
/// Lipschitz bounds (rolling phases, and pivots when closed_form_pivots is false). Every gap
/// function g of a pair changes with the wheel angle d no faster than the material point of
/// the wheel where the stair feature is (vertex-line: the vertex; circle-line and
/// corner-circle: the arc's centre; corner-line: the point of the link's line at the corner)
/// moves. The wheel turns at 1 rad/rad about its instantaneous centre ic, a contact point
/// within r_max of the hub, so a body point b moves at |b - ic| <= |b| + r_max. With R =
/// reach_mm (every vertex and arc centre within R of the hub): vertices and arc centres move
/// at <= 2 R; a corner within 1.5 r_max + 1 of the hub at the start of a 0.5 rad window, while
/// the hub moves at <= r_max per rad, is within 2 r_max + 1 of it and 3 r_max + 1 of ic. So
/// V = 3 R + 2 bounds every pair, whatever the arcs' radii and wherever the links start.
/// While rolling arc c (centre c_roll, radius r_c) the tighter per-pair bounds
/// |b - c_roll| + r_c (vertices, arc centres) and |K - ic(window start)| + r_c (window width)
/// (corner on a link) hold, because ic = c_roll + r_c n and ic moves at r_c per rad.
struct EventSearch {
  const WheelFeatures& body;
  const StairGeom& geom;
  EvKind cur_kind = EvKind::VertexSeg;
  int cur_a = -1, cur_b = -1, cur_side = 1;
  bool closed_form_pivots = true;
  /// Skip rolling pairs and trig-root windows whose gap provably stays open (false: search
  /// them all; the same events).
  bool proven_skips = true;

  const std::vector<double>& link_len;  ///< |b - a| of each link (WheelFeatures::link_len)

  EventSearch(const Scene& scene, bool closed_form, bool skips = true)
      : body(scene.wheel), geom(scene.stair), closed_form_pivots(closed_form), proven_skips(skips),
        link_len(scene.wheel.link_len) {}
  void set_current(EvKind kind, int a, int b, int side) { cur_kind = kind, cur_a = a, cur_b = b, cur_side = side; }

  /// Earliest event of a Pivot or Roll phase in (0, d_limit]; d = inf if none.
  Event next_event(const ClimbPhase& ph, double d_limit) const;
  /// Signed gap of a contact pair of kind `kind` at a pose (positive = free).
  double pair_gap(const PhasePose& p, EvKind kind, int a, int b, int side) const;

 private:
  double gap_vertex_seg(const PhasePose& p, int v, int s) const;
  bool in_seg(const StairSeg& q, planar::Vec2 w) const;
  double gap_arc_seg(const PhasePose& p, int k, int s) const;
  bool arc_seg_valid(const PhasePose& p, int k, int s) const;
  double gap_corner_arc(const PhasePose& p, int c, int k) const;
  bool corner_arc_valid(const PhasePose& p, int c, int k) const;
  double gap_corner_link(const PhasePose& p, int c, int k) const;
  bool corner_link_valid(const PhasePose& p, int c, int k) const;
  bool is_current(EvKind kind, int a, int b) const;
  template <typename Consider>
  void closed_form_pivot_events(const ClimbPhase& ph, const PhasePose& p0, double limit, Consider&& consider) const;

  // The steps of next_event (events.cpp).
  struct Window;  ///< one window of the root-isolated search
  static void keep_earliest(Event& best, const Event& e);
  void current_contact_events(const ClimbPhase& ph, const PhasePose& p0, Event& best) const;
  double lipschitz(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b) const;
  double rolling_trig_root(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b) const;
  double rolling_poly_root(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b, int side) const;
  double bounded_root(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b, int side) const;
  void pair_event(const ClimbPhase& ph, const Window& w, EvKind kind, int a, int b, int side, Event& best) const;
  void window_events(const ClimbPhase& ph, const Window& w, Event& best) const;
};

/// First d in [a, b] at which f, positive at a, reaches <= 0: f is sampled every `step`, each
/// sign change (or a dip below zero of the parabola through three samples) is refined by
/// bisection to `tol`. Returns +inf when none is found. For smooth functions whose roots are
/// further apart than `step`.
double first_crossing(const std::function<double(double)>& f, double a, double b, double step, double tol);

}  // namespace wheelleg::climb
