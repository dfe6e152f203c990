#pragma once
/// @file leg_clock.hpp
/// Clock-driven leg trajectories of SWhegPro's legged modes (paper, "Legged Mode Motion":
/// RHex mode with parameters theta_s, theta_f, t_s, T_c; SWheg mode repeats the
/// 0..pi trajectory on pi..2 pi).
///
/// Angle convention: theta = 0 when the leg (or one S-leg half) points straight down,
/// increasing in the direction of rotation. In one period T_c a leg turns through 2 pi / k,
/// k = 1 (RHex mode) or 2 (SWheg mode: the module is point-symmetric). It sweeps the stance
/// arc [theta_s, theta_f] slowly in t_s, and the rest of the turn quickly in T_c - t_s.
/// The trajectory is continuous and strictly increasing; all angles in radians, times in s.
#include <array>
#include <stdexcept>

namespace wheelleg {

enum class LegMode { RHex, SWheg };

struct LegClock {
  LegMode mode = LegMode::RHex;
  double period_s = 0;      ///< T_c
  double stance_s = 0;      ///< t_s, 0 < t_s < T_c
  double theta_s_rad = 0;   ///< touchdown angle
  double theta_f_rad = 0;   ///< lift-off angle, theta_s < theta_f < theta_s + 2 pi / k
};

/// Shortest stance and shortest flight a clock may have, s: one period of the 1 kHz control
/// loop of the M3508 motors' controller (DJI C620, an assumption: the paper names the motor,
/// not its controller's rate); a shorter phase cannot be commanded, and the leg speed, sweep / phase time, would grow
/// without bound as the phase shrinks.
inline constexpr double kMinLegPhase_s = 1e-3;

/// Why a LegClock is invalid, or nullptr when it is valid. Stance and flight (T_c - t_s) must
/// each last at least kMinLegPhase_s; the messages start with "stance time" or "flight time"
/// for those, with "stance arc" for the angles.
const char* leg_clock_problem(const LegClock& c);

/// Unwrapped leg angle at time t (s) for a leg with phase offset `offset_s` (the paper's t_k):
/// theta(t_k) = theta_s. Throws std::invalid_argument for an invalid clock.
double leg_clock_angle_rad(const LegClock& c, double t_s, double offset_s = 0.0);

/// Angular speed at time t, rad/s (stance or flight speed).
double leg_clock_rate_rad_s(const LegClock& c, double t_s, double offset_s = 0.0);

/// True while the leg is in stance (between touchdown and lift-off).
bool leg_in_stance(const LegClock& c, double t_s, double offset_s = 0.0);

}  // namespace wheelleg
