#include "wheelleg/models/gait.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelleg {

// Paper, "Phase Diagram" table: the two gaits as wave-gait parameters; "symmetric" is our
// reading of the stair test's "symmetrical gait" (section "Stair Test").
std::optional<WaveGait> named_wave_gait(const std::string& name) {
  if (name == "tripod") return WaveGait{0.5, 0.5};
  if (name == "ripple") return WaveGait{1.0 / 3.0, 1.0 / 6.0};
  if (name == "symmetric") return WaveGait{0.5, 0.0};
  return std::nullopt;
}

std::vector<std::string> wave_gait_names() { return {"tripod", "ripple", "symmetric"}; }

namespace {
double fold(double p) {
  p -= std::floor(p);
  if (p > 1.0 - 1e-12) p = 0.0;  // fold exact multiples of the period onto 0
  return p;
}
}  // namespace

// Paper, "Phase Diagram" table, generated as a wave gait.
std::array<double, 6> wave_gait_phases(const WaveGait& gait) {
  const std::vector<double> v = wave_gait_phases(gait, 6);
  std::array<double, 6> out{};
  for (std::size_t i = 0; i < 6; ++i) out[i] = v[i];
  return out;
}

std::vector<std::string> leg_names(int modules) {
  if (modules == 6) return {kLegNames.begin(), kLegNames.end()};
  if (modules == 4) return {"RF", "RR", "LF", "LR"};
  throw std::invalid_argument("a legged gait needs 4 or 6 modules, got " + std::to_string(modules));
}

std::vector<double> wave_gait_phases(const WaveGait& gait, int modules) {
  const std::size_t n = leg_names(modules).size(), per_side = n / 2;
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double position = static_cast<double>(i % per_side);  // front, (middle,) rear
    const double side = static_cast<double>(i / per_side);      // 0 right, 1 left
    out[i] = fold(position * gait.leg_step_cycles + side * gait.side_offset_cycles);
  }
  return out;
}

std::size_t GaitSchedule::legs_in_stance(double t_s) const {
  std::size_t down = 0;
  for (std::size_t k = 0; k < legs.size(); ++k) down += in_stance(k, t_s) ? 1 : 0;
  return down;
}

GaitSchedule make_gait_schedule(const std::string& gait, const LegClock& clock, int modules) {
  const auto wave = named_wave_gait(gait);
  if (!wave) throw std::invalid_argument("unknown gait \"" + gait + "\"");
  if (const char* why = leg_clock_problem(clock)) throw std::invalid_argument(why);
  GaitSchedule s;
  s.gait = gait;
  s.clock = clock;
  s.legs = leg_names(modules);
  s.phase_cycles = wave_gait_phases(*wave, modules);
  for (double p : s.phase_cycles) s.offset_s.push_back(p * clock.period_s);
  return s;
}

}  // namespace wheelleg
