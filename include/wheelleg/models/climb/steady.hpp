#pragma once
/// @file steady.hpp
/// Steady state of a climb: the part of the trajectory that repeats exactly, step after
/// step, hub(phi + p) = hub(phi) + (L, H), p the spoke pitch 2 pi / spoke count (the paper's
/// three spokes: one step per third of a turn, 120 deg). No I/O; lengths mm, angles rad.
#include <functional>
#include <vector>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/models/stair_geometry.hpp"

namespace wheelleg::climb {

/// What the analysis needs of each output sample: wheel angle, hub, the contact point and
/// the stair part it is on.
struct SteadySample {
  double phi_rad = 0;
  planar::Vec2 hub;
  planar::Vec2 contact;
  StairPart part = StairPart::Ground;
};

struct SteadyState {
  bool steady = false;
  double phi_start_rad = 0, phi_end_rad = 0;
  double residual_mm = 0;   ///< worst periodicity residual over the steady run
  int from_step = 0;        ///< first step whose tread the hub is over in steady state
  double drift_mm = 0;      ///< residual at the last sample pair on the stair proper
};

/// The longest run of samples i with |hub_{i + shift} - hub_i - (L, H)| <= tol (shift: one
/// spoke pitch `pitch_rad`), both ends on the stair proper (not the approach or landing;
/// `x_last_nosing_mm` is the top nosing), is steady when it is longer than one cycle (so two
/// whole cycles of trajectory repeat). `hub_at` gives the exact hub where the output step does
/// not divide the pitch.
SteadyState analyse_steady_state(const std::vector<SteadySample>& samples, double output_step_rad,
                                 double tread_mm, double riser_mm, double x_last_nosing_mm, double tol_mm,
                                 const std::function<planar::Vec2(double)>& hub_at, double pitch_rad);

/// Incremental form for stopping a climb once it is steady: true when hub(phi + p) -
/// hub(phi) = (L, H) within `tol_mm` for every phi in [phi_now - 2 p - 4 steps, phi_now - p]
/// sampled at `step_rad` (two whole cycles of trajectory repeat; p = `pitch_rad`).
bool repeats_over_two_cycles(const std::function<planar::Vec2(double)>& hub_at, double phi_now_rad,
                             double step_rad, double tread_mm, double riser_mm, double tol_mm, double pitch_rad);

}  // namespace wheelleg::climb
