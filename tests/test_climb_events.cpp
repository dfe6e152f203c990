// Direct tests of the climb's event search (models/climb/events.cpp), outside simulate_climb:
// the wheel resting on the ground before the first riser (as the climb starts), the first
// event of the phase it starts in found twice, by the closed-form pivot events and by the
// Lipschitz branch-and-bound of the general search; the pair the event names closes there.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/models/climb/events.hpp"
#include "wheelleg/models/climb/motion.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/models/stair_geometry.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;
using namespace wheelleg::climb;
using planar::Vec2;

using wheelleg::test_support::pro3_robot;
namespace {

/// The phase the wheel starts in at body angle theta0, resting on its lowest point on the
/// ground before the first riser (the hand-made counterpart of the climb's first phase):
/// a pivot about its lowest vertex, or a roll on its lowest arc. The search's current pair
/// is set to that contact.
ClimbPhase resting_phase(const Scene& scene, double theta0, double hub_x, EventSearch& search) {
  const WheelPose p{{hub_x, 0}, theta0};
  double low = INFINITY;
  int low_v = -1, low_arc = -1;
  for (int v = 0; v < static_cast<int>(scene.wheel.vertices.size()); ++v) {
    const double y = to_world(p, scene.wheel.vertices[static_cast<std::size_t>(v)].b).y;
    if (y < low - 1e-12) low = y, low_v = v, low_arc = -1;
  }
  for (int k = 0; k < static_cast<int>(scene.wheel.arcs.size()); ++k) {
    const auto& arc = scene.wheel.arcs[static_cast<std::size_t>(k)];
    const Vec2 dir = planar::rotate({0, -1}, -theta0);
    if (!arc.contains_angle(std::atan2(dir.y, dir.x))) continue;
    const double y = to_world(p, arc.centre).y - arc.radius_mm;
    if (y < low - 1e-12) low = y, low_arc = k, low_v = -1;
  }
  ClimbPhase ph;
  ph.theta_start_rad = theta0;
  ph.hub_start = {hub_x, -low};
  const WheelPose p1{ph.hub_start, theta0};
  if (low_arc >= 0) {
    const auto& arc = scene.wheel.arcs[static_cast<std::size_t>(low_arc)];
    ph.motion = MotionKind::Roll;
    ph.roll_dir = {1, 0};
    ph.arc_centre_body = arc.centre;
    ph.roll_radius_mm = arc.radius_mm;
    ph.roll_centre_start = to_world(p1, arc.centre);
    search.set_current(EvKind::ArcSeg, low_arc, 0, 1);
  } else {
    ph.motion = MotionKind::Pivot;
    ph.pivot = to_world(p1, scene.wheel.vertices[static_cast<std::size_t>(low_v)].b);
    search.set_current(EvKind::VertexSeg, low_v, 0, 1);
  }
  return ph;
}

bool is_contact(EvKind k) { return k != EvKind::ArcEnd && k != EvKind::SegEnd; }

std::string describe(const Event& e) {
  return "d " + std::to_string(e.d) + " kind " + std::to_string(static_cast<int>(e.kind)) + " a " + std::to_string(e.a) +
         " b " + std::to_string(e.b) + " side " + std::to_string(e.side);
}

/// The wheel closed, half open and fully opened before a 300 x 160 mm flight, with the hub
/// where the climb starts (models/stair_climb.cpp, approach_start).
struct StartScene {
  double extension_mm = 0;
  Pro3Wheel wheel;
  Scene scene;
  double hub_x = 0;
};
std::vector<StartScene> start_scenes() {
  const Pro3Linkage& k = *pro3_robot().pro3;
  std::vector<StartScene> v;
  for (const double x_mm : {k.stroke_min_mm, 0.5 * (k.stroke_min_mm + k.stroke_max_mm), k.stroke_max_mm}) {
    const Pro3Wheel wheel = make_pro3_wheel(k, x_mm);
    StairProfile st;
    st.tread_mm = 300, st.riser_mm = 160, st.steps = 3;
    st.approach_mm = 2 * wheel.max_radius_mm + 50;
    v.push_back({x_mm, wheel, Scene{wheel_features(wheel), build_stair(st)}, -st.approach_mm + wheel.max_radius_mm + 1.0});
  }
  return v;
}

/// Calls f(scene, theta0) for each start scene at 48 body angles over one spoke pitch.
template <typename F>
void for_each_start(F&& f) {
  const std::vector<StartScene> scenes = start_scenes();
  for (const StartScene& sc : scenes)
    for (int i = 0; i < 48; ++i) {
      const double theta0 = sc.wheel.spoke_pitch_rad() * i / 48.0;
      SCOPED_TRACE("extension " + std::to_string(sc.extension_mm) + " mm, theta0 " + std::to_string(theta0));
      f(sc, theta0);
    }
}

}  // namespace

// Pivots: every point turns on a circle about the pivot, so the closed forms (A cos x = B)
// and the branch-and-bound on the gaps must name the same first event at the same angle.
TEST(ClimbEvents, PivotClosedFormsMatchBranchAndBound) {
  int pivots = 0;
  for_each_start([&](const StartScene& sc, double theta0) {
    EventSearch closed(sc.scene, true), bnb(sc.scene, false);
    const ClimbPhase ph = resting_phase(sc.scene, theta0, sc.hub_x, closed);
    resting_phase(sc.scene, theta0, sc.hub_x, bnb);
    if (ph.motion != MotionKind::Pivot) return;
    ++pivots;
    const Event a = closed.next_event(ph, kPi), b = bnb.next_event(ph, kPi);
    SCOPED_TRACE("closed " + describe(a) + ", branch-and-bound " + describe(b));
    // Resting on the ground, a forward pivot about the lowest vertex brings the wheel down
    // onto the ground again within one spoke pitch.
    ASSERT_TRUE(std::isfinite(a.d));
    EXPECT_GT(a.d, 0.0);
    EXPECT_LE(a.d, sc.wheel.spoke_pitch_rad() + 1e-9);
    EXPECT_NEAR(a.d, b.d, 1e-9);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.a, b.a);
    EXPECT_EQ(a.b, b.b);
    if (is_contact(a.kind)) {
      EXPECT_NEAR(closed.pair_gap(pose_at(ph, a.d), a.kind, a.a, a.b, a.side), 0.0, 1e-6);
    }
  });
  RecordProperty("pivots", pivots);
  EXPECT_GT(pivots, 10);  // the sweep must exercise the closed forms
}

// Rolling on an arc: the first event is the arc's end, the face's end or a new contact that
// closes exactly there; a search limited to before it finds no new contact.
TEST(ClimbEvents, RollingEventClosesItsPairAndHonoursTheLimit) {
  int rolls = 0;
  for_each_start([&](const StartScene& sc, double theta0) {
    EventSearch search(sc.scene, true);
    const ClimbPhase ph = resting_phase(sc.scene, theta0, sc.hub_x, search);
    if (ph.motion != MotionKind::Roll) return;
    ++rolls;
    const Event e = search.next_event(ph, kPi);
    SCOPED_TRACE(describe(e));
    ASSERT_TRUE(std::isfinite(e.d));
    EXPECT_GE(e.d, 0.0);
    if (is_contact(e.kind)) {
      EXPECT_NEAR(search.pair_gap(pose_at(ph, e.d), e.kind, e.a, e.b, e.side), 0.0, 1e-6);
      // Free just before: the search found where the pair closes, not a pair already shut.
      if (e.d > 1e-6) {
        EXPECT_GT(search.pair_gap(pose_at(ph, 0.5 * e.d), e.kind, e.a, e.b, e.side), 0.0);
      }
    }
    // A limit before the event: no new contact in (0, limit] (the current contact's own
    // ends are closed forms, reported whatever the limit).
    if (e.d > 1e-3) {
      const Event cut = search.next_event(ph, 0.5 * e.d);
      if (std::isfinite(cut.d)) {
        EXPECT_FALSE(is_contact(cut.kind)) << describe(cut);
      }
    }
  });
  RecordProperty("rolls", rolls);
  EXPECT_GT(rolls, 0);
}
