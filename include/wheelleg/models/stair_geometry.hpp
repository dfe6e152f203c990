#pragma once
/// @file stair_geometry.hpp
/// The stair a SWhegPro3 wheel climbs, as exact planar segments and corners (paper, section
/// "Work Scenario Definition": a straight flight of equal steps, tread L and riser H).
///
/// Frame: x forward, y up, mm. A flat approach (y = 0, x < 0), then `steps` steps: riser s
/// stands at x = (s - 1) L from y = (s - 1) H to s H, tread s runs from its top to the next
/// riser; the last tread is the landing. Corners are the nosings (the convex edge at the top
/// of each riser). No I/O.
#include <string>
#include <vector>

#include "wheelleg/models/planar.hpp"

namespace wheelleg {

/// Stair profile. All lengths mm, finite and > 0; steps >= 1.
struct StairProfile {
  double tread_mm = 300;
  double riser_mm = 160;
  int steps = 12;
  double approach_mm = 0;  ///< flat run before the first riser; 0 = 2 * max radius + 50
  double landing_mm = 0;   ///< top landing length; 0 = 2 * tread + 3 * max radius
};

/// What part of the stair a contact is on.
enum class StairPart { Ground, Tread, Landing, Riser, Nosing };
std::string to_string(StairPart p);

/// One straight face of the stair.
struct StairSeg {
  planar::Segment seg;
  planar::Vec2 n;   ///< unit normal pointing into free space
  planar::Vec2 e;   ///< unit direction a -> b
  double len = 0;
  StairPart part = StairPart::Ground;
  int step = 0;     ///< 0 = approach, s = tread / riser / landing of step s
};

/// A nosing: the convex corner at the top of riser `step`.
struct StairCorner {
  planar::Vec2 p;
  int step = 0;
  int tread = -1;   ///< index of the segment that starts at this corner (the tread above)
  int riser = -1;   ///< index of the segment that ends at this corner (the riser below)
};

struct StairGeom {
  std::vector<StairSeg> segs;
  std::vector<StairCorner> corners;
};

/// The faces and nosings of a stair whose approach and landing lengths are filled in (> 0).
StairGeom build_stair(const StairProfile& stair);

/// Height of the stair surface at x (the approach, a tread or the landing), mm.
double stair_height_mm(const StairProfile& stair, double x_mm);

}  // namespace wheelleg
