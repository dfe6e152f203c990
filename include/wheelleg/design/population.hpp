#pragma once
/// @file population.hpp
/// Stair populations for design optimisation (issue 13): the stairs a design is judged on,
/// each with a weight (how often the robot meets it).
///
/// A population specification (a problem file's "population", or one entry of a stair file's
/// "populations", data/stairs/*.json, schema "wheelleg.stairs/1") is one of
///   {"kind": "list", "stairs": [{"id": "A1", "tread_mm": 260, "riser_mm": 165, "weight": 1}, ...]}
///   {"kind": "grid", "tread_mm": {"from", "to", "step"}, "riser_mm": {"from", "to", "step"},
///    "rule_2r_plus_g_mm": [lo, hi], "max_pitch_deg": p}  (optional rules; weight 1 each)
///   {"kind": "sampled", "seed": S, "count": N, "regions": [{"name", "weight",
///    "tread_mm": [lo, hi], "riser_mm": [lo, hi], "rule_2r_plus_g_mm": [lo, hi], "max_pitch_deg": p,
///    "source": "..."}, ...]}
///       N stairs; each picks a region with probability weight / sum of weights, then a point
///       uniform in the region's box, redrawn (at most kMaxRejections times) until the optional
///       2R + G rule and the pitch limit atan(R / G) <= p hold. The generator is std::mt19937_64 with the stated seed and the
///       53-bit mapping (u >> 11) * 2^-53, so the stairs are the same bytes on every platform.
///   {"file": "data/stairs/NAME.json", "population": "KEY"}  (a named population of a stair file:
///       a readable path relative to the problem file, else the built-in file of that name)
///   {"kind": "union", "parts": [{...spec..., "weight": w}, ...]}  (each part's weights scaled by w)
/// Bounds (checked before any stair is generated): at most kMaxPopulation stairs; tread in
/// [10, 2000] mm and riser in [10, 1000] mm (models/stair.hpp); weights in (0, 1e6]; a sampled region's rule must leave
/// room (an exhausted rejection budget is an InputError naming the region).
/// Errors: InputError "<file>: <json-pointer>: ...". Lengths mm.
#include <cstdint>
#include <string>
#include <vector>

#include "wheelleg/io/json_reader.hpp"

namespace wheelleg::design {

inline constexpr std::size_t kMaxPopulation = 1000000;
/// Largest tread of a population, mm (every stair size follows models/stair.hpp: tread 10 to
/// 2000 mm, riser 10 to 1000 mm).
inline constexpr double kMaxStairSize_mm = 2000;
inline constexpr int kMaxRejections = 10000;

struct PopulationStair {
  std::string id;          ///< list: as given; grid: "g<i>"; sampled: "<region>#<i>"
  double tread_mm = 0;     ///< the paper's L (going)
  double riser_mm = 0;     ///< the paper's H (rise)
  double weight = 1;
};

struct Population {
  std::string label;       ///< where it came from ("inline list", "data/stairs/x.json#key")
  std::vector<PopulationStair> stairs;
  double total_weight() const;
};

/// Parses and generates a population. `base_dir` resolves "file" paths (may be "").
Population parse_population(const io::JsonNode& spec, const std::string& base_dir);

/// Uniform double in [0, 1) from one 64-bit draw (the 53-bit mapping above).
double unit_draw(std::uint64_t u);

}  // namespace wheelleg::design
