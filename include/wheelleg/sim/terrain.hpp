#pragma once
/// @file terrain.hpp
/// The ground of a SWhegPro scene (issue 20; docs/paper-notes.md section 18): flat hard
/// ground, grass, pebbles, uneven ground, a staircase or a single step, as MJCF world geoms.
/// Strings only (no I/O, no MuJoCo call); the same spec and robot file give the same bytes.
///
/// `--terrain` spellings (parse_terrain):
///   flat                      the robot file's contact/friction_coefficient, no rolling resistance
///   grass                     flat, with dynamics/terrains/grass: friction, rolling friction
///                             (condim 6) and a softer contact
///   pebbles[:SEED]            a seeded heightfield of fine bumps (dynamics/terrains/pebbles)
///   uneven[:SEED]             a seeded heightfield of coarse bumps (dynamics/terrains/uneven)
///   stair:TREAD:RISER:STEPS   a straight flight (1 to kMaxStairSteps risers) and a landing
///   step:HEIGHT               one riser of HEIGHT mm and a landing
/// SEED is a whole number in [0, 2^32); without one, 1. Rough fields start behind the robot
/// (it is released on them); the first riser of a stair or step lies approach_gap_mm beyond
/// the front modules' reach.
///
/// Heights: a rough field is a MuJoCo heightfield over length_mm x width_mm whose grid points,
/// cell_mm apart, are numbered along y, then along x (k = i ny + j); point k lies
/// u_k height_max_mm above the ground plane, with u_k the k-th draw of std::mt19937_64(SEED)
/// mapped to [0, 1) by its top 53 bits (the standard fixes the engine's sequence, so the field
/// is the same on every platform); MuJoCo triangulates between the points. Terrain geoms have
/// priority 1: a contact takes the terrain's friction, condim and softness.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "wheelleg/robot.hpp"
#include "wheelleg/sim/mjcf_common.hpp"

namespace wheelleg::sim {

enum class TerrainKind { Flat, Grass, Pebbles, Uneven, Stair, Step };

struct TerrainSpec {
  TerrainKind kind = TerrainKind::Flat;
  std::uint64_t seed = 1;  ///< pebbles, uneven
  StairScene stair;        ///< stair; step: steps = 1 and riser_mm the step's height
};

/// "flat", "grass", "pebbles", "uneven", "stair", "step".
std::string terrain_kind_name(TerrainKind k);
/// The canonical spelling of a spec, e.g. "uneven:7", "stair:300:120:3", "step:175".
std::string terrain_text(const TerrainSpec& t);
/// True for a stair or a step (the run's goal is the top landing).
inline bool has_risers(const TerrainSpec& t) { return t.kind == TerrainKind::Stair || t.kind == TerrainKind::Step; }
/// True for pebbles or uneven ground (a heightfield whose elevations are a file beside the MJCF).
inline bool is_rough(const TerrainSpec& t) { return t.kind == TerrainKind::Pebbles || t.kind == TerrainKind::Uneven; }

/// Parses a `--terrain` value (spellings in the file comment). InputError naming `flag` for
/// anything else: an unknown kind, a missing or extra field, a seed outside [0, 2^32), a
/// tread, riser or step height outside check_stair's ranges, steps outside [1, kMaxStairSteps].
TerrainSpec parse_terrain(const std::string& text, const std::string& flag);

/// Where the robot stands at the start, world frame, mm.
struct SceneFrame {
  double rear_x_mm = 0;        ///< rearmost point of the robot (module reach or body)
  double front_x_mm = 0;       ///< foremost point
  double track_mm = 0;         ///< module planes at y = +-track/2
  double lane_half_mm = 0;     ///< half width of the stair strip under each module plane
  std::string field_file = "wheelleg.field.bin";  ///< name of a rough field's elevation file
};

/// What the scene holds, for the caller, the JSON summary and tests (mm).
struct TerrainLayout {
  TerrainSpec spec;
  double friction_coefficient = 0;   ///< of every terrain geom
  double rolling_resistance_mm = 0;  ///< MuJoCo rolling friction (grass), else 0
  double contact_time_constant_s = 0;
  std::vector<double> riser_x_mm;    ///< stair and step: x of riser k
  double slope_rad = 0;              ///< stair: atan(H / L); otherwise 0
  // Rough fields (pebbles, uneven): a heightfield; zero otherwise.
  double field_x0_mm = 0, field_x1_mm = 0, field_half_width_mm = 0;
  double cell_mm = 0, height_max_mm = 0;
  std::size_t cells = 0;             ///< grid points of the heightfield
  double height_mean_mm = 0;         ///< over the grid points
  double height_rms_mm = 0;          ///< about that mean
  double highest_mm = 0, lowest_mm = 0;
  /// The MJCF `<asset>` lines the scene needs ("" for none) and the files they name (name,
  /// bytes): a rough field's elevations.
  std::string asset_xml;
  std::vector<std::pair<std::string, std::string>> files;
};

/// The heights of a field's cells (the file comment's rule), `count` draws for `seed`.
std::vector<double> field_heights_mm(std::uint64_t seed, std::size_t count, double height_max_mm);

/// The world geoms of the terrain (ground plane included) for a robot standing at `frame`;
/// `out.asset_xml` and `out.files` hold what a rough field adds outside the worldbody.
/// Requires dyn.terrains for grass, pebbles and uneven (InputError naming --robot otherwise).
/// `flat_friction` is the robot file's contact/friction_coefficient (flat ground and stairs).
std::string terrain_xml(const TerrainSpec& spec, const DynamicsParams& dyn, double flat_friction, const SceneFrame& frame,
                        TerrainLayout& out);

}  // namespace wheelleg::sim
