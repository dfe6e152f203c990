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
struct EventSearch {
  const WheelFeatures& body;
  const StairGeom& geom;
  double r2;
  EvKind cur_kind = EvKind::VertexSeg;
  int cur_a = -1, cur_b = -1, cur_side = 1;
  bool closed_form_pivots = true;

  std::array<double, 3> link_len{};  ///< |link_end[k]|, the links' lengths

  EventSearch(const Scene& scene, bool closed_form)
      : body(scene.wheel), geom(scene.stair), r2(scene.wheel.r2), closed_form_pivots(closed_form) {
    for (std::size_t k = 0; k < link_len.size() && k < body.link_end.size(); ++k) link_len[k] = planar::norm(body.link_end[k]);
  }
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
};

/// First d in [a, b] at which f, positive at a, reaches <= 0: f is sampled every `step`, each
/// sign change (or a dip below zero of the parabola through three samples) is refined by
/// bisection to `tol`. Returns +inf when none is found. For smooth functions whose roots are
/// further apart than `step`.
double first_crossing(const std::function<double(double)>& f, double a, double b, double step, double tol);

}  // namespace wheelleg::climb
