// Climb verdicts over a stair grid by quadtree refinement (see climb_table.hpp).
#include "wheelleg/solvers/climb_table.hpp"

#include <algorithm>
#include <cmath>

#include "wheelleg/errors.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/solvers/climb_plan.hpp"

namespace wheelleg {

std::uint8_t climb_code(const std::string& v) {
  if (v == "ok") return static_cast<std::uint8_t>(ClimbCode::Ok);
  if (v == "no_steady_state") return static_cast<std::uint8_t>(ClimbCode::NoSteadyState);
  return static_cast<std::uint8_t>(ClimbCode::CannotClimb);
}

namespace {
struct Block {
  std::size_t i0, i1, j0, j1;  // grid indices of the corners (inclusive)
};
}  // namespace

ClimbTable build_climb_table(const Robot& robot, const SpanInverse& inv, const RodTableSpec& spec,
                             ContactModel model, std::optional<double> mu, unsigned threads, std::size_t stride,
                             const ProgressFn& progress) {
  const std::size_t nt = spec.tread.count, nr = spec.riser.count;
  if (static_cast<double>(nt) * static_cast<double>(nr) > kClimbTableMaxCells)
    throw InputError(spec.tread_flag + "/" + spec.riser_flag + ": climb verdicts are limited to " +
                     std::to_string(static_cast<long>(kClimbTableMaxCells)) +
                     " cells (a climb and its return map per cell, about 1 ms each); this grid has " +
                     std::to_string(nt * nr) + "; use --no-climb for larger tables");
  const ClimbableStroke stroke = climbable_stroke(robot);
  return build_verdict_map(
      nt, nr,
      [&](std::size_t i, std::size_t j) {
        // SpanInverse counts its fallbacks: one per call here keeps it thread-safe.
        const SpanInverse local(inv.linkage(), inv.interval());
        RodStatus st;
        const double L = spec.tread.at(i), H = spec.riser.at(j);
        const double x = std::clamp(local.extension_for_stair(L, H, st), stroke.lo_mm, stroke.hi_mm);
        const ClimbResult c = climb_at(robot, L, H, x, model, mu, ClimbDetail::Steady);
        ClimbCell cell;
        cell.code = climb_code(c.verdict());
        cell.climbed = true;
        cell.clearance_mm = static_cast<float>(c.riser_clearance_mm);
        return cell;
      },
      threads, stride, progress);
}

ClimbTable build_verdict_map(std::size_t nt, std::size_t nr, const std::function<ClimbCell(std::size_t, std::size_t)>& climb_cell,
                             unsigned threads, std::size_t stride, const ProgressFn& progress) {
  if (stride < 1) stride = 1;
  // Units: the grid's cells as they are decided, then the check climbs (at most this many).
  const std::size_t planned_checks = stride > 1 ? std::min(kClimbTableCheckCells, nt * nr) : 0;
  ProgressCounter bar(progress, nt * nr + planned_checks);
  bar.reach(0, "climbing the lattice");
  ClimbTable t;
  t.cells.assign(nt * nr, ClimbCell{});
  auto idx = [nr](std::size_t i, std::size_t j) { return i * nr + j; };
  // Climbs a batch of grid points on `threads` workers; results go to fixed slots.
  auto climb_points = [&](const std::vector<std::size_t>& pts) {
    return parallel_map<ClimbCell>(
        pts.size(),
        [&](std::size_t k) {
          ClimbCell c = climb_cell(pts[k] / nr, pts[k] % nr);
          bar.add();
          return c;
        },
        std::max(1u, threads));
  };
  auto run_batch = [&](const std::vector<std::size_t>& pts) {
    const std::vector<ClimbCell> cells = climb_points(pts);
    for (std::size_t k = 0; k < pts.size(); ++k) t.cells[pts[k]] = cells[k];
    t.climbs += pts.size();
  };
  // Level 0: the lattice.
  auto lattice = [stride](std::size_t n) {
    std::vector<std::size_t> v;
    for (std::size_t a = 0; a < n; a += stride) v.push_back(a);
    if (v.back() != n - 1) v.push_back(n - 1);
    return v;
  };
  const auto li = lattice(nt), lj = lattice(nr);
  {
    std::vector<std::size_t> pts;
    for (std::size_t i : li)
      for (std::size_t j : lj) pts.push_back(idx(i, j));
    run_batch(pts);
  }
  std::vector<Block> blocks;
  for (std::size_t a = 0; a + 1 < li.size() || (li.size() == 1 && a == 0); ++a)
    for (std::size_t b = 0; b + 1 < lj.size() || (lj.size() == 1 && b == 0); ++b)
      blocks.push_back({li[a], li.size() > 1 ? li[a + 1] : li[a], lj[b], lj.size() > 1 ? lj[b + 1] : lj[b]});
  std::vector<Block> uniform;
  while (!blocks.empty()) {
    std::vector<Block> next;
    std::vector<std::size_t> pts;
    auto need = [&](std::size_t i, std::size_t j) {
      if (!t.cells[idx(i, j)].climbed) {
        t.cells[idx(i, j)].climbed = true;  // reserved; filled by the batch
        pts.push_back(idx(i, j));
      }
    };
    // A block is settled when its corners agree and, the block's probes (edge midpoints and
    // centre, climbed one level earlier) agree too; otherwise it is split.
    for (const Block& b : blocks) {
      const std::size_t im = (b.i0 + b.i1) / 2, jm = (b.j0 + b.j1) / 2;
      const auto c0 = t.cells[idx(b.i0, b.j0)].code;
      bool same = true;
      for (std::size_t i : {b.i0, im, b.i1})
        for (std::size_t j : {b.j0, jm, b.j1})
          if (t.cells[idx(i, j)].climbed && t.cells[idx(i, j)].code != c0) same = false;
      const bool probed = t.cells[idx(im, jm)].climbed && t.cells[idx(im, b.j0)].climbed &&
                          t.cells[idx(im, b.j1)].climbed && t.cells[idx(b.i0, jm)].climbed &&
                          t.cells[idx(b.i1, jm)].climbed;
      const bool leaf = b.i1 - b.i0 <= 1 && b.j1 - b.j0 <= 1;
      if (leaf || (same && probed)) {
        uniform.push_back(b);
        // Its strict interior is now decided (disjoint from every other block's).
        if (b.i1 - b.i0 > 1 && b.j1 - b.j0 > 1) bar.add((b.i1 - b.i0 - 1) * (b.j1 - b.j0 - 1), "refining verdict boundaries");
        continue;
      }
      if (same) {  // corners agree: probe the block before settling it
        for (std::size_t i : {b.i0, im, b.i1})
          for (std::size_t j : {b.j0, jm, b.j1}) need(i, j);
        next.push_back(b);
        continue;
      }
      for (std::size_t i : {b.i0, im, b.i1})
        for (std::size_t j : {b.j0, jm, b.j1}) need(i, j);
      for (auto [ia, ib] : {std::pair{b.i0, im}, std::pair{im, b.i1}})
        for (auto [ja, jb] : {std::pair{b.j0, jm}, std::pair{jm, b.j1}})
          if ((ib > ia || b.i1 == b.i0) && (jb > ja || b.j1 == b.j0)) next.push_back({ia, ib, ja, jb});
    }
    run_batch(pts);
    blocks.swap(next);
  }
  // Fill the interiors of uniform blocks: their corners' verdict, bilinear clearance.
  for (const Block& b : uniform) {
    const ClimbCell &c00 = t.cells[idx(b.i0, b.j0)], &c10 = t.cells[idx(b.i1, b.j0)], &c01 = t.cells[idx(b.i0, b.j1)],
                    &c11 = t.cells[idx(b.i1, b.j1)];
    for (std::size_t i = b.i0; i <= b.i1; ++i)
      for (std::size_t j = b.j0; j <= b.j1; ++j) {
        ClimbCell& c = t.cells[idx(i, j)];
        if (c.climbed) continue;
        const double u = b.i1 > b.i0 ? static_cast<double>(i - b.i0) / static_cast<double>(b.i1 - b.i0) : 0;
        const double v = b.j1 > b.j0 ? static_cast<double>(j - b.j0) / static_cast<double>(b.j1 - b.j0) : 0;
        c.code = c00.code;
        c.clearance_mm = static_cast<float>((1 - u) * (1 - v) * c00.clearance_mm + u * (1 - v) * c10.clearance_mm +
                                            (1 - u) * v * c01.clearance_mm + u * v * c11.clearance_mm);
      }
  }
  // Check interpolated cells by full climbs (a fixed, spread-out sample).
  std::vector<std::size_t> interp;
  for (std::size_t k = 0; k < t.cells.size(); ++k)
    if (!t.cells[k].climbed) interp.push_back(k);
  if (!interp.empty()) {
    const std::size_t n = std::min(kClimbTableCheckCells, interp.size());
    std::vector<std::size_t> pick(n);
    for (std::size_t s = 0; s < n; ++s) pick[s] = interp[(s * 7919 + 13) % interp.size()];
    std::sort(pick.begin(), pick.end());
    pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
    bar.reach(nt * nr, "checking interpolated cells");
    const std::vector<ClimbCell> exact = climb_points(pick);
    for (std::size_t k = 0; k < pick.size(); ++k) {
      const ClimbCell& c = t.cells[pick[k]];
      if (c.code != exact[k].code) ++t.check_mismatches;
      else
        t.clearance_check_max_error_mm =
            std::max(t.clearance_check_max_error_mm, std::fabs(static_cast<double>(c.clearance_mm - exact[k].clearance_mm)));
    }
    t.check_cells = pick.size();
    t.climbs += pick.size();
  }
  bar.reach(bar.total());
  t.exact = true;
  for (const auto& c : t.cells) {
    ++t.counts[c.code];
    t.exact = t.exact && c.climbed;
  }
  return t;
}

}  // namespace wheelleg
