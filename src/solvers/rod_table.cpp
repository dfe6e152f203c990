#include "wheelleg/solvers/rod_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "wheelleg/errors.hpp"
#include "wheelleg/interval.hpp"
#include "wheelleg/solvers/rod_length.hpp"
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
                     " x " + std::to_string(spec.riser.count) + " points, more than the limit of 1e8 cells");
}

namespace {
/// Enclosures of T' and T'' over [xa, xb] by pro3_span_by_identity in Taylor2<Interval>,
/// bisected until they are finite, T' > 0 and tight (T' to 1e-3 of itself, T'' to 5 % of its
/// magnitude or 1e-7 mm/mm^2), at most `depth` levels (a finite, looser enclosure is still
/// true). False when no finite enclosure with T' > 0 exists at the deepest level.
bool enclose_span_derivatives(const Pro3Linkage& k, double xa, double xb, int depth, Interval& t1, Interval& t2) {
  const Taylor2<Interval> s = pro3_span_by_identity(k, Taylor2<Interval>::variable(Interval(xa, xb)));
  const bool finite = s.d1.finite() && s.d2.finite() && s.d1.lo > 0;
  if (finite && ((s.d1.width() <= 1e-3 * s.d1.lo && s.d2.width() <= std::max(0.05 * s.d2.mag(), 1e-7)) || depth <= 0)) {
    t1 = s.d1, t2 = s.d2;
    return true;
  }
  if (depth <= 0 || !(xb > xa)) return false;
  const double xm = 0.5 * (xa + xb);
  Interval a1, a2, b1, b2;
  if (!enclose_span_derivatives(k, xa, xm, depth - 1, a1, a2) || !enclose_span_derivatives(k, xm, xb, depth - 1, b1, b2))
    return false;
  t1 = hull(a1, b1), t2 = hull(a2, b2);
  return true;
}
}  // namespace

// Section "Wheel Module Control": x* = T^-1(T_Aim) (docs/paper-notes.md §11, "Tables").
BilinearErrorBound::BilinearErrorBound(const SpanInverse& inv, std::size_t nbins) {
  const Pro3Interval& iv = inv.interval();
  const Pro3Linkage& k = inv.linkage();
  span_lo_ = iv.span_lo_mm, span_hi_ = iv.span_hi_mm, l_arc_ = k.L_arc_mm;
  nbins = std::max<std::size_t>(1, nbins);
  width_ = (span_hi_ - span_lo_) / static_cast<double>(nbins);
  bins_.reserve(nbins);
  RodStatus st;
  double xa = iv.lo_mm;
  for (std::size_t j = 0; j < nbins; ++j) {
    const double tb = j + 1 == nbins ? span_hi_ : span_lo_ + width_ * static_cast<double>(j + 1);
    const double xb = j + 1 == nbins ? iv.hi_mm : inv.extension(tb, st);
    // The bin's extensions, widened past the inverse's 1e-11 mm tolerance.
    const double lo = std::max(iv.lo_mm, std::min(xa, xb) - 1e-9), hi = std::min(iv.hi_mm, std::max(xa, xb) + 1e-9);
    Interval t1, t2;
    Bin bin{0, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
    if (enclose_span_derivatives(k, lo, hi, 8, t1, t2)) {
      const Interval g1 = Interval(1.0) / t1;
      const Interval g2 = -(t2 / (t1 * t1 * t1));
      if (g1.finite() && g2.finite()) bin = {g1.lo, g1.hi, g2.lo, g2.hi};
      else certified_ = false;
    } else {
      certified_ = false;
    }
    bins_.push_back(bin);
    xa = xb;
  }
}

double BilinearErrorBound::cell(double t0, double dt, double r0, double dr) const {
  const double t1 = t0 + dt, r1 = r0 + dr;
  const Interval D(t0 - l_arc_, t1 - l_arc_);
  const double dx_min = std::max({0.0, D.lo, -D.hi}), dx_max = std::max(std::fabs(D.lo), std::fabs(D.hi));
  const double tau_min = std::hypot(dx_min, r0) * (1 - 1e-15), tau_max = std::hypot(dx_max, r1) * (1 + 1e-15);
  if (tau_min >= span_hi_ || tau_max <= span_lo_) return 0.0;  // x* constant (clamped) over the cell
  // g' and g'' over the cell's reachable spans; beyond either end the linear extension of g
  // (g'' = 0 there) carries the smooth part.
  const double a = std::max(tau_min, span_lo_), b = std::min(tau_max, span_hi_);
  const auto last = static_cast<double>(bins_.size() - 1);
  const auto j0 = static_cast<std::size_t>(std::clamp(std::floor((a - span_lo_) / width_) - 1, 0.0, last));
  const auto j1 = static_cast<std::size_t>(std::clamp(std::floor((b - span_lo_) / width_) + 1, 0.0, last));
  Interval G1(bins_[j0].g1_lo, bins_[j0].g1_hi), G2(bins_[j0].g2_lo, bins_[j0].g2_hi);
  for (std::size_t j = j0 + 1; j <= j1; ++j) {
    G1 = hull(G1, Interval(bins_[j].g1_lo, bins_[j].g1_hi));
    G2 = hull(G2, Interval(bins_[j].g2_lo, bins_[j].g2_hi));
  }
  if (!G1.finite() || !G2.finite()) return std::numeric_limits<double>::infinity();
  const bool kink_hi = tau_max > span_hi_, kink_lo = tau_min < span_lo_;
  if (kink_hi || kink_lo) G2 = hull(G2, Interval(0.0));
  // Derivatives of tau = |(L - L_Arc, H)| over the cell.
  const Interval dL2 = sqr(D), H2 = sqr(Interval(r0, r1));
  const Interval tau3 = Interval(tau_min * tau_min * tau_min * (1 - 1e-15), tau_max * tau_max * tau_max * (1 + 1e-15));
  const Interval tauL2 = Interval(dL2.lo / (dL2.lo + H2.hi), std::min(1.0, dL2.hi / (dL2.hi + H2.lo))) * Interval(1 - 1e-15, 1 + 1e-15);
  const Interval tauH2 = Interval(H2.lo / (H2.lo + dL2.hi), std::min(1.0, H2.hi / (H2.hi + dL2.lo))) * Interval(1 - 1e-15, 1 + 1e-15);
  const Interval fLL = G2 * tauL2 + G1 * (H2 / tau3), fHH = G2 * tauH2 + G1 * (dL2 / tau3);
  double e = dt * dt / 8 * fLL.mag() + dr * dr / 8 * fHH.mag();
  if (kink_hi) {
    const double K = bins_.back().g1_hi;  // g'(span_hi)
    const Interval tauL = D / Interval(tau_min, tau_max);
    const double slope_L = std::max(0.0, std::min(1.0, tauL.hi)) - std::min(0.0, std::max(-1.0, tauL.lo));
    const double slope_H = std::min(1.0, r1 / tau_min);
    e += K * (dt * slope_L + dr * slope_H) / 4;
  }
  if (kink_lo) e += bins_.front().g1_hi * (dt + dr) / 2;
  return e * (1 + 1e-12);
}

BilinearError rod_table_bilinear_error(const SpanInverse& inv, const RodTableSpec& spec) {
  BilinearError err;
  const std::size_t nt = spec.tread.count, nr = spec.riser.count;
  if (nt <= 1 && nr <= 1) return err;
  const BilinearErrorBound bound(inv);
  const Pro3Interval& iv = inv.interval();
  const Pro3Linkage& k = inv.linkage();
  const double dt = nt > 1 ? spec.tread.step_mm : 0.0, dr = nr > 1 ? spec.riser.step_mm : 0.0;
  auto reachable = [&](double t, double r) {
    const double tau = pro3_target_span_mm(k, t, r);
    return tau >= iv.span_lo_mm && tau <= iv.span_hi_mm;
  };
  for (std::size_t i = 0; i < std::max<std::size_t>(nt - 1, 1); ++i) {
    const double t0 = spec.tread.at(i);
    for (std::size_t j = 0; j < std::max<std::size_t>(nr - 1, 1); ++j) {
      const double r0 = spec.riser.at(j);
      const double e = bound.cell(t0, dt, r0, dr);
      ++err.cells;
      if (e > err.max_mm) err.max_mm = e, err.at_tread_mm = t0 + 0.5 * dt, err.at_riser_mm = r0 + 0.5 * dr;
      if (e > err.max_reachable_mm && reachable(t0, r0) && reachable(t0 + dt, r0) && reachable(t0, r0 + dr) &&
          reachable(t0 + dt, r0 + dr))
        err.max_reachable_mm = e;
    }
  }
  if (!bound.certified() && !std::isfinite(err.max_mm))
    throw std::runtime_error("rod-table: the push-rod chain's curvature could not be enclosed over the reachable spans");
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
      "The push-rod length is rod_base_length_mm + extension_mm. max_bilinear_error_mm is a true upper bound of\n"
      "that interpolation's error at every point of every cell (from the chain's second derivatives in verified\n"
      "interval arithmetic); max_bilinear_error_reachable_mm the same over cells where all four corners are\n"
      "reachable (status ok). status != ok: extension_mm is clamped at the\n"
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
