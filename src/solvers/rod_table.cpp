#include "wheelleg/solvers/rod_table.hpp"

#include <algorithm>
#include <cmath>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/solvers/climb_table.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {

void validate_axis(const std::string& flag, const RodTableAxis& a) {
  if (!std::isfinite(a.origin_mm) || !std::isfinite(a.step_mm)) throw InputError(flag + ": non-finite range");
  if (!(a.step_mm > 0)) throw InputError(flag + ": STEP must be positive");
  if (a.count < 1) throw InputError(flag + ": empty range");
  if (!(a.origin_mm > 0)) throw InputError(flag + ": every value must be > 0 mm, got LO = " + std::to_string(a.origin_mm));
  if (!std::isfinite(a.at(a.count - 1))) throw InputError(flag + ": non-finite range");
  if (a.at(a.count - 1) > kMaxLength_mm)
    throw InputError(flag + ": every value must be <= 100000 mm, got HI = " + io::format_number(a.at(a.count - 1)));
}

// Digits after the point that print every value of the axis exactly (3 to 9).
int axis_decimals(const RodTableAxis& a) {
  for (int d = 3; d < 9; ++d) {
    const double s = std::pow(10.0, d);
    auto integral = [&](double v) { return std::fabs(v * s - std::round(v * s)) <= 1e-6 * std::max(1.0, std::fabs(v * s)) ; };
    if (integral(a.origin_mm) && integral(a.step_mm)) return d;
  }
  return 9;
}

constexpr std::size_t kColTread = 0, kColRiser = 1, kColSlope = 2, kColType = 3, kColExt = 4, kColStatus = 5;

std::size_t status_index(RodStatus s) {
  switch (s) {
    case RodStatus::Ok: return 0;
    case RodStatus::BeyondMaxExtension: return 1;
    case RodStatus::BelowMinExtension: return 2;
  }
  return 0;
}

}  // namespace

std::size_t rod_table_type_label(StairType t) {
  switch (t) {
    case StairType::A: return 0;
    case StairType::B: return 1;
    case StairType::C: return 2;
    case StairType::None: break;
  }
  return 3;
}

void validate_rod_table_spec(const RodTableSpec& spec) {
  validate_axis(spec.tread_flag, spec.tread);
  validate_axis(spec.riser_flag, spec.riser);
  const double cells = static_cast<double>(spec.tread.count) * static_cast<double>(spec.riser.count);
  if (cells > kRodTableMaxCells)
    throw InputError(spec.tread_flag + "/" + spec.riser_flag + ": the grid has " + std::to_string(spec.tread.count) +
                     " x " + std::to_string(spec.riser.count) + " points, more than the limit of 1e6 cells");
}

namespace {
/// One cell of the grid: corner values and the map from (u, v) in [0, 1]^2 to the stair.
struct Cell {
  const SpanInverse* inv;
  double t0, dt, r0, dr;
  double c00, c10, c01, c11;  // values at (t0, r0), (t0 + dt, r0), (t0, r0 + dr), (t0 + dt, r0 + dr)
};
/// |bilinear interpolant - exact solve| at (u, v); `ok` = the exact solve has status ok.
double cell_error(const Cell& c, double u, double v, bool& ok) {
  RodStatus st;
  const double f = c.inv->extension_for_stair(c.t0 + u * c.dt, c.r0 + v * c.dr, st);
  ok = st == RodStatus::Ok;
  const double b = (1 - u) * (1 - v) * c.c00 + u * (1 - v) * c.c10 + (1 - u) * v * c.c01 + u * v * c.c11;
  return std::fabs(b - f);
}
/// The largest error over the whole cell: a (kLattice + 1)^2 lattice (edges, edge midpoints,
/// interior; the corners are exact) and a compass search from the largest lattice value,
/// halving its step down to 1e-4 of the cell. `reach` collects the error at points whose
/// exact solve is ok, when `corners_ok`.
void cell_max(const Cell& c, bool corners_ok, BilinearError& err) {
  constexpr int kLattice = 4;
  const bool along_t = c.dt != 0, along_r = c.dr != 0;
  double best = -1, bu = 0.5, bv = 0.5;
  auto visit = [&](double u, double v) {
    bool ok = false;
    const double e = cell_error(c, u, v, ok);
    if (corners_ok && ok && e > err.max_reachable_mm) err.max_reachable_mm = e;
    if (e > best) best = e, bu = u, bv = v;
    return e;
  };
  for (int a = 0; a <= (along_t ? kLattice : 0); ++a)
    for (int b = 0; b <= (along_r ? kLattice : 0); ++b) {
      const bool corner = (!along_t || a == 0 || a == kLattice) && (!along_r || b == 0 || b == kLattice);
      if (corner) continue;
      visit(along_t ? double(a) / kLattice : 0.0, along_r ? double(b) / kLattice : 0.0);
    }
  for (double h = 0.5 / kLattice; h >= 1e-4; ) {
    bool moved = false;
    const double u0 = bu, v0 = bv;
    for (int du = -1; du <= 1; ++du)
      for (int dv = -1; dv <= 1; ++dv) {
        if ((du == 0 && dv == 0) || (!along_t && du != 0) || (!along_r && dv != 0)) continue;
        const double u = std::clamp(u0 + du * h, 0.0, 1.0), v = std::clamp(v0 + dv * h, 0.0, 1.0);
        const double before = best;
        visit(u, v);
        moved = moved || best > before;
      }
    if (!moved) h *= 0.5;
  }
  ++err.cells;
  if (best > err.max_mm) err.max_mm = best, err.at_tread_mm = c.t0 + bu * c.dt, err.at_riser_mm = c.r0 + bv * c.dr;
}
}  // namespace

BilinearError rod_table_bilinear_error(const SpanInverse& inv, const RodTableSpec& spec) {
  BilinearError err;
  const std::size_t nt = spec.tread.count, nr = spec.riser.count;
  if (nt <= 1 && nr <= 1) return err;
  std::vector<double> prev, cur;
  std::vector<char> prev_ok, cur_ok;
  RodStatus st;
  for (std::size_t j0 = 0; j0 < std::max<std::size_t>(nr - 1, 1); j0 += kRodTableErrorBlock) {
    const std::size_t jend = std::min(j0 + kRodTableErrorBlock, nr - 1);  // last point of the block
    const std::size_t npts = jend - j0 + 1;
    prev.assign(npts, 0.0), cur.assign(npts, 0.0), prev_ok.assign(npts, 0), cur_ok.assign(npts, 0);
    for (std::size_t i = 0; i < nt; ++i) {
      const double t = spec.tread.at(i);
      for (std::size_t q = 0; q < npts; ++q) {
        cur[q] = inv.extension_for_stair(t, spec.riser.at(j0 + q), st);
        cur_ok[q] = st == RodStatus::Ok;
      }
      if (nt > 1 && i == 0) {
        std::swap(prev, cur), std::swap(prev_ok, cur_ok);
        continue;
      }
      const std::vector<double>& lower = nt > 1 ? prev : cur;
      const std::vector<char>& lower_ok = nt > 1 ? prev_ok : cur_ok;
      const std::size_t ncell = nr > 1 ? npts - 1 : 1;
      for (std::size_t q = 0; q < ncell; ++q) {
        const std::size_t q1 = nr > 1 ? q + 1 : q;
        Cell c{&inv,
               nt > 1 ? spec.tread.at(i - 1) : t,
               nt > 1 ? spec.tread.step_mm : 0.0,
               spec.riser.at(j0 + q),
               nr > 1 ? spec.riser.step_mm : 0.0,
               lower[q], cur[q], lower[q1], cur[q1]};
        cell_max(c, lower_ok[q] && lower_ok[q1] && cur_ok[q] && cur_ok[q1], err);
      }
      std::swap(prev, cur), std::swap(prev_ok, cur_ok);
    }
  }
  return err;
}

std::vector<io::TableColumn> rod_table_columns(bool climb) {
  using T = io::TableColumn::Type;
  std::vector<io::TableColumn> cols{
      {"tread_mm", T::Real, 3, {}},
      {"riser_mm", T::Real, 3, {}},
      {"slope_deg", T::Real, 4, {}},
      {"type", T::Label, 0, {"A", "B", "C", "none"}},
      {"extension_mm", T::Real, 6, {}},
      {"status", T::Label, 0, {"ok", "beyond_max_extension", "below_min_extension"}},
  };
  if (climb) {
    cols.push_back({"climb_status", T::Label, 0, {"ok", "no_steady_state", "cannot_climb"}});
    cols.push_back({"least_clearance_mm", T::Real, 3, {}});
  }
  return cols;
}

std::vector<io::TableColumn> rod_table_columns(const RodTableSpec& spec, bool climb) {
  auto cols = rod_table_columns(climb);
  cols[kColTread].decimals = axis_decimals(spec.tread);
  cols[kColRiser].decimals = axis_decimals(spec.riser);
  return cols;
}

io::TableMeta rod_table_meta(const RodTableSpec& spec, const SpanInverse& inv, const BilinearError& err,
                             const std::string& tool_version, const Robot& robot,
                             const std::string& command_line) {
  io::TableMeta m;
  m.name = "wheelleg_rod_table";
  m.title = "SWhegPro3 optimal push-rod extension x* (T(x*) = T_Aim) per stair, " + robot.name;
  m.tool_version = tool_version;
  m.robot_name = robot.name;
  m.robot_sha256 = robot.sha256;
  m.command_line = command_line;
  m.axes = {{"tread_mm", spec.tread.origin_mm, spec.tread.step_mm, spec.tread.count},
            {"riser_mm", spec.riser.origin_mm, spec.riser.step_mm, spec.riser.count}};
  m.row_count = spec.tread.count * spec.riser.count;
  const auto& iv = inv.interval();
  m.facts = {
      {"max_bilinear_error_mm", err.max_mm},
      {"max_bilinear_error_reachable_mm", err.max_reachable_mm},
      {"max_bilinear_error_at_tread_mm", err.at_tread_mm},
      {"max_bilinear_error_at_riser_mm", err.at_riser_mm},
      {"bilinear_error_cells", err.cells},
      {"valid_extension_lo_mm", iv.lo_mm},
      {"valid_extension_hi_mm", iv.hi_mm},
      {"span_at_max_extension_mm", iv.span_hi_mm},
      {"rod_base_length_mm", inv.linkage().rod_base_length_mm},
  };
  m.usage =
      "Rows are row-major, riser fastest: row = i_tread * RISER_COUNT + i_riser, with\n"
      "i_tread = (tread_mm - TREAD_ORIGIN) / TREAD_STEP and i_riser = (riser_mm - RISER_ORIGIN) / RISER_STEP.\n"
      "For a stair between grid points take i0 = floor(i), f = i - i0 on each axis (clamp i0 to COUNT - 2)\n"
      "and interpolate extension_mm bilinearly between rows (i0, j0), (i0, j0+1), (i0+1, j0), (i0+1, j0+1).\n"
      "The push-rod length is rod_base_length_mm + extension_mm. max_bilinear_error_mm is the largest error of\n"
      "that interpolation at the cell midpoints against exact solves; max_bilinear_error_reachable_mm the same\n"
      "over cells where all four corners are reachable (status ok). status != ok: extension_mm is clamped at the\n"
      "end of the valid interval (beyond_max_extension: spokes fully opened are still too short).";
  return m;
}

RodTableCounts write_rod_table_rows(const SpanInverse& inv, const RodTableSpec& spec, io::TableWriter& writer,
                                    const ClimbTable* climb) {
  RodTableCounts counts;
  std::vector<io::TableCell> cells(climb ? 8 : 6);
  RodStatus st;
  for (std::size_t i = 0; i < spec.tread.count; ++i) {
    const double t = spec.tread.at(i);
    cells[kColTread].number = t;
    for (std::size_t j = 0; j < spec.riser.count; ++j) {
      const double h = spec.riser.at(j);
      const Stair s{t, h};
      cells[kColRiser].number = h;
      cells[kColSlope].number = rad_to_deg(stair_slope_rad(s));
      cells[kColType].label = rod_table_type_label(classify_stair(s));
      cells[kColExt].number = inv.extension_for_stair(t, h, st);
      cells[kColStatus].label = status_index(st);
      if (climb) {
        const ClimbCell& c = climb->cells[i * spec.riser.count + j];
        cells[kColStatus + 1].label = c.code;
        cells[kColStatus + 2].number = c.clearance_mm;
      }
      writer.row(cells);
      ++counts.rows;
      (st == RodStatus::Ok ? counts.ok : st == RodStatus::BeyondMaxExtension ? counts.beyond_max : counts.below_min)++;
    }
  }
  return counts;
}

}  // namespace wheelleg
