#pragma once
/// @file gait.hpp
/// Legged-mode gait phases (paper, "Phase Diagram" table) and the clock schedule of every
/// module: the one home of the tables `wheelleg gait` writes for firmware and of the joint
/// trajectories `wheelleg simulate --robot swhegpro` tracks.
///
/// The paper lists phase offsets t_k per leg. Both of its gaits are wave gaits: along one
/// side each leg lags the one in front by `leg_step_cycles` of the period T_c, and the left
/// side lags the right by `side_offset_cycles`. tripod = (1/2, 1/2), ripple = (1/3, 1/6).
/// The paper's stair gait is "symmetrical" without a table; we read it as the tripod's
/// front-to-rear alternation with the left and right legs of each pair in phase, (1/2, 0)
/// (docs/paper-notes.md section 18).
///
/// Four modules (the paper's four-module comparison, "Wheels Number Selection") are a front
/// and a rear pair; the same two numbers place them (the tripod becomes a trot).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "wheelleg/models/leg_clock.hpp"

namespace wheelleg {

/// Leg order of the paper's table.
inline constexpr std::array<const char*, 6> kLegNames = {"RF", "RM", "RR", "LF", "LM", "LR"};

struct WaveGait {
  double leg_step_cycles = 0;     ///< lag between neighbouring legs on one side, in periods
  double side_offset_cycles = 0;  ///< lag of the left side behind the right, in periods
};

/// The named gaits: "tripod" = (1/2, 1/2), "ripple" = (1/3, 1/6) (the paper's table) and
/// "symmetric" = (1/2, 0) (our reading of its stair gait); nullopt otherwise.
std::optional<WaveGait> named_wave_gait(const std::string& name);
/// Every name named_wave_gait knows, in that order.
std::vector<std::string> wave_gait_names();

/// Phase offset t_k / T_c in [0, 1) of each leg, in kLegNames order.
std::array<double, 6> wave_gait_phases(const WaveGait& gait);

/// Module names of a robot with 4 or 6 modules in the paper's table order (right side front
/// to rear, then left): RF RR LF LR, or RF RM RR LF LM LR. Throws std::invalid_argument for
/// another count.
std::vector<std::string> leg_names(int modules);
/// Phase offsets t_k / T_c in [0, 1) of each module of leg_names(modules).
std::vector<double> wave_gait_phases(const WaveGait& gait, int modules);

/// Every module's clock trajectory: one LegClock (models/leg_clock.hpp) and each module's
/// phase offset t_k = phase_k T_c. Angles radians, times s.
struct GaitSchedule {
  std::string gait;                  ///< the gait's name
  LegClock clock;
  std::vector<std::string> legs;     ///< leg_names(modules)
  std::vector<double> phase_cycles;  ///< t_k / T_c
  std::vector<double> offset_s;      ///< t_k

  double angle_rad(std::size_t leg, double t_s) const { return leg_clock_angle_rad(clock, t_s, offset_s.at(leg)); }
  double rate_rad_s(std::size_t leg, double t_s) const { return leg_clock_rate_rad_s(clock, t_s, offset_s.at(leg)); }
  bool in_stance(std::size_t leg, double t_s) const { return leg_in_stance(clock, t_s, offset_s.at(leg)); }
  /// Legs in stance at time t.
  std::size_t legs_in_stance(double t_s) const;
};

/// The schedule of a named gait for `modules` modules. Throws std::invalid_argument for an
/// unknown gait, a module count other than 4 or 6, or an invalid clock (leg_clock_problem).
GaitSchedule make_gait_schedule(const std::string& gait, const LegClock& clock, int modules);

}  // namespace wheelleg
