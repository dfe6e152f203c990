#pragma once
/// @file stair.hpp
/// Stair geometry and the paper's stair taxonomy (section "Work Scenario Definition").
#include <string>

namespace wheelleg {

/// A straight flight of equal steps. tread = the paper's L (length), riser = H (height), mm.
struct Stair {
  double tread_mm = 0;
  double riser_mm = 0;
};

/// The stairs every command and file takes, mm: tread in [kMinStairTread_mm, kMaxStairTread_mm],
/// riser in [kMinStairRiser_mm, kMaxStairRiser_mm] (`simulate` allows longer treads, up to
/// 10 m, for its landings).
///
/// The lower bound is physical. A step under 10 mm is finer than the wheels themselves: a
/// SWhegPro3 spoke's centre line and outer edge lie 12.9 mm apart (robot file, spoke_readings)
/// and its PVC pad is several mm thick, so the planar rigid outline the climb models use does
/// not resolve such a step; the wheel meets it as surface roughness. Below it the exact climb
/// also tracks hundreds of nosings under the wheel at once (1 x 1 mm for 1000 steps took 10.5 s;
/// the slowest climb with both sizes at least 10 mm, about 3 s). It also keeps the slope
/// atan(H / L) and every ratio of the sizes away from denormal inputs.
inline constexpr double kMinStairTread_mm = 10;
inline constexpr double kMinStairRiser_mm = 10;
/// Longer "stairs" are flat ground, and the wheelbase sweep over one stair period would grow
/// without bound.
inline constexpr double kMaxStairTread_mm = 2000;
/// A riser above a metre is no stair.
inline constexpr double kMaxStairRiser_mm = 1000;
/// Why the lower bounds hold, one line for --help and error messages.
inline constexpr const char* kStairLimitsReason =
    "at least 10 mm: a finer step is thinner than a spoke (12.9 mm from its centre line to its outer edge), "
    "which the rigid planar outline does not resolve";

enum class StairType { A, B, C, None };

/// Slope of the flight, radians: S = atan(H / L).
/// The paper prints S = arctan(L/H); its own table (e.g. C1 300x120 -> 21.80 deg) and its
/// remark "bigger S is steeper" need atan(H/L). See docs/paper-notes.md.
double stair_slope_rad(const Stair& s);

/// The paper's A/B/C types with the boundary rules of docs/paper-notes.md:
///   tread: A and C take [240, 300]; B takes (300, 450].
///   riser: A and B take [135, 165]; C takes [80, 135).
/// Anything else is StairType::None. Requires finite positive sizes.
StairType classify_stair(const Stair& s);

/// "A", "B", "C" or "none".
std::string to_string(StairType t);

}  // namespace wheelleg
