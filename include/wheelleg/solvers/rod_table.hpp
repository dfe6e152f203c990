#pragma once
/// @file rod_table.hpp
/// Per-stair push-rod extension tables for firmware: a regular (tread, riser) grid, one row
/// per grid point, streamed to any io::TableWriter format, with the maximum error that
/// bilinear interpolation between grid points makes.
///
/// Rows run row-major with the riser varying fastest:
///   row = i_tread * riser.count + i_riser,  tread = tread.origin + i_tread * tread.step, ...
/// Columns: tread_mm, riser_mm, slope_deg, type (A/B/C/none), extension_mm, status.
/// Memory stays flat: rows are generated and written one at a time, and the error bound is a
/// pass over the cells that keeps nothing per cell.
#include <cstddef>
#include <string>
#include <vector>

#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/solvers/rod_length.hpp"

namespace wheelleg {

/// Grids of more than this many points (rows) are refused. A streamed table has flat memory,
/// so the limit is time: 1e6 cells take under a second (bench/bench_rod_table.cpp), so 1e8
/// cells (a CSV of about 6 GB) take a few minutes; past it a command would run for hours
/// (issue 9, issue 21).
inline constexpr double kRodTableMaxCells = 1e8;
/// Bins of the verified curvature table of x*(T_Aim) (BilinearErrorBound), uniform in T_Aim
/// over the reachable spans.
inline constexpr std::size_t kRodTableCurvatureBins = 4096;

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

/// A true upper bound of the bilinear interpolation error of extension_mm over any cell of
/// the stair plane, from the chain's second derivatives (docs/paper-notes.md §11, "Tables").
///
/// x*(L, H) = g(clamp(tau)) with tau = T_Aim(L, H) = |(L - L_Arc, H)| and g the inverse of the
/// chain's span T(x) (Eqs. alpha1 ... T). Over [span_lo, span_hi] the reachable spans are cut
/// into kRodTableCurvatureBins bins; on each bin's extension interval the chain is evaluated
/// in verified second-order interval arithmetic (interval.hpp: Taylor2<Interval> through
/// pro3_span_by_identity, the chain's Eqs. (alpha1), (alpha2), (L5) with T = sqrt(3) L5),
/// giving enclosures of T' and T'' and so of g' = 1 / T' and g'' = -T'' / T'^3.
/// For a cell of sides h_L, h_H:
///   - the smooth part: |f - I f| <= h_L^2 / 8 max|f_LL| + h_H^2 / 8 max|f_HH| with
///     f_LL = g'' tau_L^2 + g' tau_LL (and likewise in H), all factors enclosed over the cell;
///   - the clamp at full extension: x* = h(tau) - g'(span_hi) (tau - span_hi)^+ with h the
///     linear extension of g; tau is convex, so the ramp's interpolation error lies in
///     [0, g'(span_hi) (h_L dtau_L + h_H dtau_H) / 4] (dtau: the range of its slopes);
///   - the clamp at the lowest extension (T_Aim < T(lo), stairs within a hundredth of a mm
///     of (L_Arc, 0)): a Lipschitz bound g'(span_lo) (h_L + h_H) / 2.
/// A cell whose spans are all clamped has no error (x* is constant on it). `certified()` is
/// false when a bin's enclosure could not be made finite (then `cell` returns +inf); for the
/// paper's chain every bin is certified. The test checks the bound against a 41 x 41
/// evaluation of every cell and against random points (tests/test_rod_table.cpp).
class BilinearErrorBound {
 public:
  explicit BilinearErrorBound(const SpanInverse& inv, std::size_t bins = kRodTableCurvatureBins);
  /// Bound over [t0, t0 + dt] x [r0, r0 + dr], mm; dt or dr may be 0 (linear interpolation
  /// along the other axis). t0 > 0, r0 > 0.
  double cell(double t0_mm, double dt_mm, double r0_mm, double dr_mm) const;
  bool certified() const { return certified_; }

 private:
  struct Bin {
    double g1_lo, g1_hi, g2_lo, g2_hi;  ///< enclosures of g' and g'' over the bin
  };
  double span_lo_ = 0, span_hi_ = 0, width_ = 0, l_arc_ = 0;
  std::vector<Bin> bins_;
  bool certified_ = true;
};

/// The bilinear interpolation error of extension_mm over the grid, as a true upper bound:
/// max over every cell of BilinearErrorBound::cell, i.e. an upper bound of |bilinear
/// interpolant of the four corner values - exact x*| over every point of every cell (edges,
/// corners, interior). An axis with one point degenerates to linear interpolation along the
/// other; a 1 x 1 grid has no cell (cells = 0, error 0). `at_*` is the centre of the cell with
/// the largest bound. `max_reachable_mm` is the same bound over the cells whose four corners
/// have status "ok" (the clamp at the edge of reach makes a kink that interpolation smooths
/// over). Cost: a few hundred nanoseconds per cell and no solve (the bins: about 20 ms once).
struct BilinearError {
  double max_mm = 0;
  double at_tread_mm = 0, at_riser_mm = 0;  ///< centre of the cell where max_mm occurs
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
