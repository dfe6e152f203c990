#pragma once
/// @file climb_table.hpp
/// Climb verdicts over a (tread, riser) grid at the per-stair push-rod extension x*(L, H) of
/// the paper's rule (rod-table's climb_status and least_clearance_mm columns).
///
/// A climb per cell costs milliseconds, too much for a million cells. The verdict is a
/// function of the stair that changes only across boundary curves of the stair plane, so it
/// is located by a quadtree: climbs on a coarse lattice of the grid (every kClimbTableStride
/// points), then every block whose four corners disagree is split, and its new points
/// climbed, down to neighbouring grid points. Inside a block whose corners agree the verdict
/// is theirs and least_clearance_mm is interpolated bilinearly between them; cells climbed
/// are exact. The assumption - no verdict region thinner than a block that does not touch a
/// block corner - is checked by full climbs on a fixed sample of interpolated cells, and the
/// table states the result (`verdict_check_cells`, `verdict_check_mismatches`,
/// `clearance_check_max_error_mm`). Deterministic at any thread count. Memory: one small
/// record per cell, so grids above kClimbTableMaxCells are refused (use --no-climb).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/progress.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/solvers/rod_table.hpp"

namespace wheelleg {

inline constexpr std::size_t kClimbTableStride = 32;
/// Tables up to this many cells climb every cell (exact verdicts, no quadtree).
inline constexpr std::size_t kClimbTableExactCells = 4096;
/// Largest grid with climb verdicts: about 20 ms per climb and, on irregular verdict maps, a
/// climb for most cells (101 x 101 took 7325 climbs, 159 s), so larger grids are refused
/// before any work starts (use --no-climb).
inline constexpr double kClimbTableMaxCells = 2.0e4;
/// Interpolated cells re-checked by full climbs.
inline constexpr std::size_t kClimbTableCheckCells = 64;

/// Verdict codes, in the order of the climb_status column's labels.
enum class ClimbCode : std::uint8_t { Ok = 0, NoSteadyState = 1, CannotClimb = 2 };
std::uint8_t climb_code(const std::string& verdict);

struct ClimbCell {
  std::uint8_t code = 0;
  bool climbed = false;          ///< a full climb was run for this cell
  float clearance_mm = 0;        ///< least spoke-riser clearance (exact or interpolated)
};

struct ClimbTable {
  std::vector<ClimbCell> cells;  ///< row-major like the rod table: i_tread * riser.count + i_riser
  std::size_t climbs = 0;        ///< full climbs run (lattice + refinement)
  std::size_t check_cells = 0, check_mismatches = 0;
  double clearance_check_max_error_mm = 0;
  std::size_t counts[3] = {0, 0, 0};
  bool exact = false;            ///< every cell was climbed
};

/// The quadtree itself over an nt x nr grid: `cell(i, j)` runs the exact evaluation of one
/// grid point (it must be thread-safe and deterministic). `threads` >= 1. Progress counts
/// decided cells (climbed, or filled from a settled block) of nt x nr, then the check climbs;
/// it never changes the result.
ClimbTable build_verdict_map(std::size_t nt, std::size_t nr, const std::function<ClimbCell(std::size_t, std::size_t)>& cell,
                             unsigned threads, std::size_t stride = kClimbTableStride, const ProgressFn& progress = {});

/// Builds the verdict map for `spec` with the robot's wheel at x*(L, H) (clamped to the
/// climbable stroke); tables of at most kClimbTableExactCells cells climb every cell. `threads` >= 1. Throws InputError naming the flags when the grid has
/// more than kClimbTableMaxCells cells.
ClimbTable build_climb_table(const Robot& robot, const SpanInverse& inv, const RodTableSpec& spec,
                             ContactModel model, std::optional<double> mu, unsigned threads,
                             std::size_t stride = kClimbTableStride, const ProgressFn& progress = {});

}  // namespace wheelleg
