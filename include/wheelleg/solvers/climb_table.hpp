#pragma once
/// @file climb_table.hpp
/// Climb verdicts over a (tread, riser) grid at the per-stair push-rod extension x*(L, H) of
/// the paper's rule (rod-table's climb_status and least_clearance_mm columns).
///
/// Every cell is decided by its own climb: the approach simulated and the verdict from the
/// periodic orbit of the step-to-step map (models/stair_climb.hpp, docs/paper-notes.md §19),
/// about a millisecond of CPU per cell, so no verdict is inferred from a neighbour. (The verdict
/// map is irregular at the scale of a cell, §15, which is why inference was given up.)
/// least_clearance_mm is the least spoke-riser clearance over the simulated approach and the
/// orbit's steady cycle. build_verdict_map also offers a quadtree (stride > 1) that infers
/// the verdicts inside blocks whose corners agree, checked by full climbs; rod-table does not
/// use it. Deterministic at any thread count. Memory: one small record per cell, so grids
/// above kClimbTableMaxCells are refused (use --no-climb).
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

/// Lattice stride of build_verdict_map's quadtree (1: every cell exact, as rod-table climbs).
inline constexpr std::size_t kClimbTableStride = 1;
/// Largest grid with climb verdicts: a climb per cell at about 1 ms of CPU, so 1e6 cells take
/// about ten minutes on two cores (bench/bench_climb.cpp); larger grids are refused before any
/// work starts (use --no-climb).
inline constexpr double kClimbTableMaxCells = 1.0e6;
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
/// climbable stroke), a climb per cell (stride 1; a larger stride uses the quadtree).
/// `threads` >= 1. Throws InputError naming the flags when the grid has more than
/// kClimbTableMaxCells cells.
ClimbTable build_climb_table(const Robot& robot, const SpanInverse& inv, const RodTableSpec& spec,
                             ContactModel model, std::optional<double> mu, unsigned threads,
                             std::size_t stride = kClimbTableStride, const ProgressFn& progress = {});

}  // namespace wheelleg
