#pragma once
/// @file rod_table.hpp
/// Per-stair push-rod extension tables for firmware: a regular (tread, riser) grid, one row
/// per grid point, streamed to any io::TableWriter format, with the maximum error that
/// bilinear interpolation between grid points makes.
///
/// Rows run row-major with the riser varying fastest:
///   row = i_tread * riser.count + i_riser,  tread = tread.origin + i_tread * tread.step, ...
/// Columns: tread_mm, riser_mm, slope_deg, type (A/B/C/none), extension_mm, status.
/// Memory stays flat: rows are generated and written one at a time; the error pass keeps
/// two lines of at most kRodTableErrorBlock values.
#include <cstddef>
#include <string>
#include <vector>

#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/solvers/rod_length.hpp"

namespace wheelleg {

/// Grids of more than this many points (rows) are refused: a 1000 x 1000 grid, a CSV of about
/// 60 MB written in seconds; past it a command would run for minutes or hours (issue 9).
inline constexpr double kRodTableMaxCells = 1e6;
/// Riser points per block of the streamed error evaluation.
inline constexpr std::size_t kRodTableErrorBlock = 4096;

/// A regular axis: origin, step (> 0) and count (>= 1) points. mm.
struct RodTableAxis {
  double origin_mm = 0;
  double step_mm = 0;
  std::size_t count = 0;
  double at(std::size_t i) const { return origin_mm + step_mm * static_cast<double>(i); }
};

struct RodTableSpec {
  RodTableAxis tread;
  RodTableAxis riser;
  std::string tread_flag = "--tread";  ///< names used in InputError messages
  std::string riser_flag = "--riser";
};

/// Checks the spec: finite origin and step, step > 0, count >= 1, every tread and riser
/// of the grid > 0, and at most kRodTableMaxCells points. Throws InputError naming the flag.
void validate_rod_table_spec(const RodTableSpec& spec);

/// The maximum bilinear interpolation error of extension_mm over the grid:
/// max over every cell and every point (u, v) of the whole cell (edges, corners, interior) of
/// |bilinear interpolant of the four corner values - exact solve at the point|. Each cell is
/// sampled on a 5 x 5 lattice (edge midpoints and quarter points included) and the largest
/// value is refined by a compass search down to 1e-4 of the cell size; the test checks the
/// figure against a 41 x 41 evaluation of every cell. An axis with one point degenerates to
/// linear interpolation along the other; a 1 x 1 grid has no cell (cells = 0, error 0).
/// `max_reachable_mm` is the same maximum over the points with status "ok" in the cells whose
/// four corners have status "ok" (the clamp at the edge of reach makes a kink that
/// interpolation smooths over).
struct BilinearError {
  double max_mm = 0;
  double at_tread_mm = 0, at_riser_mm = 0;  ///< point where max_mm occurs
  double max_reachable_mm = 0;
  std::size_t cells = 0;
};
BilinearError rod_table_bilinear_error(const SpanInverse& inv, const RodTableSpec& spec);

/// Index of a stair type among the "type" column's labels (A, B, C, none).
std::size_t rod_table_type_label(StairType t);

/// Columns of the table (tread and riser with 3 decimals); with `climb` also climb_status
/// (ok / no_steady_state / cannot_climb) and least_clearance_mm.
std::vector<io::TableColumn> rod_table_columns(bool climb = false);
/// Columns for a grid: tread and riser get enough decimals (3 to 9) to print the axis exactly.
std::vector<io::TableColumn> rod_table_columns(const RodTableSpec& spec, bool climb = false);

/// Metadata of the table (axes, row count, facts incl. the bilinear error, usage text).
/// `tool_version`, `robot` and `command_line` are provenance.
io::TableMeta rod_table_meta(const RodTableSpec& spec, const SpanInverse& inv, const BilinearError& err,
                             const std::string& tool_version, const Robot& robot,
                             const std::string& command_line);

/// Counts of the rows written, per status.
struct RodTableCounts {
  std::size_t rows = 0, ok = 0, beyond_max = 0, below_min = 0;
};

struct ClimbTable;
/// Streams every row of the grid to `writer` (the caller calls writer.finish()). With
/// `climb` (solvers/climb_table.hpp) the rows carry its verdict columns.
RodTableCounts write_rod_table_rows(const SpanInverse& inv, const RodTableSpec& spec, io::TableWriter& writer,
                                    const ClimbTable* climb = nullptr);

}  // namespace wheelleg
