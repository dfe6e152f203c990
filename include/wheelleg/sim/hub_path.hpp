#pragma once
/// @file hub_path.hpp
/// Kinematics against dynamics (issue 11; docs/paper-notes.md section 14): how far a hub
/// path sampled in MuJoCo lies from the kinematic climb's steady, periodic hub path
/// (models/stair_climb.hpp). Pure geometry in the kinematic model's planar frame (x forward
/// from the first riser, y up from the approach; mm). No MuJoCo, no I/O.
///
/// The steady kinematic path is one cycle C (120 deg of wheel rotation) and its copies
/// C + k (L, H) for every integer k (ClimbResult's steady state: hub(phi + 120 deg) =
/// hub(phi) + (L, H)). Both paths are compared as curves (polylines), not at equal times or
/// wheel angles: a dynamic wheel that slips runs the same path with a different timing, and
/// the question is where the hub goes.
#include <cstddef>
#include <vector>

#include "wheelleg/models/planar.hpp"

namespace wheelleg::sim {

struct PeriodicPath {
  std::vector<planar::Vec2> cycle;  ///< one cycle, in order, at least 2 points
  planar::Vec2 period;              ///< (L, H): the shift from one cycle to the next; period.x > 0
};

struct PathDifference {
  bool available = false;           ///< false: fewer than 2 samples, or no whole cycle copy inside their x span
  int whole_cycles = 0;             ///< copies of the cycle wholly inside the samples' x span
  double to_reference_max_mm = 0;   ///< largest distance from a sample to the periodic path
  double from_reference_max_mm = 0; ///< largest distance from a point of a whole copy of C to the sampled polyline
  double max_mm = 0;                ///< the larger of the two: the Hausdorff distance over the sampled span
  double to_reference_mean_mm = 0;  ///< mean distance of the samples from the periodic path
  std::size_t samples = 0;
};

/// Distance between the sampled polyline `path` and the periodic path `ref`, both ways.
/// from_reference takes every copy of C whose x extent lies wholly inside the samples' x
/// span (a partly covered copy would be compared with a part of the path never sampled);
/// available = false when there is none. Throws std::invalid_argument when ref has fewer than 2 points or
/// period.x <= 0.
PathDifference compare_to_periodic(const std::vector<planar::Vec2>& path, const PeriodicPath& ref);

/// Steps of the coarse shift scan of compare_aligned on each side of 0.
inline constexpr int kAlignCoarseSteps = 15;

/// Where the hub rides against how it moves: the samples shifted by shift_mm along x (the
/// stair's direction; a different footfall on the treads moves the whole path along x),
/// the shift in [-max_shift_mm, max_shift_mm] minimising the mean distance to the periodic
/// path (a scan in steps of max_shift_mm / kAlignCoarseSteps on every other sample, then ten
/// times finer around the best), and the full comparison at that shift. Throws
/// std::invalid_argument like compare_to_periodic, or for max_shift_mm not finite and > 0.
struct AlignedDifference {
  double shift_mm = 0;
  PathDifference difference;
};
AlignedDifference compare_aligned(const std::vector<planar::Vec2>& path, const PeriodicPath& ref, double max_shift_mm);

}  // namespace wheelleg::sim
