// rod-table performance: 1001 x 1001 = 1,002,001 stairs written as CSV to a file (the full
// `wheelleg rod-table -o FILE` path: interval, bilinear error pass, rows, sidecar), and where
// the time goes (solves, error pass, formatting), beside a plain per-cell bracketed solve.
// Run: build/bench/wheelleg_bench --benchmark_filter=RodTable
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/solvers/rod_table.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

namespace {
const Robot& robot() {
  static const Robot r = io::load_robot("swhegpro3");
  return r;
}
// Tread 240..450 mm, riser 80..180 mm: the A, B and C ranges and beyond, 1001 points each.
RodTableSpec grid() {
  RodTableSpec s;
  s.tread = {240.0, 0.21, 1001};
  s.riser = {80.0, 0.1, 1001};
  return s;
}
std::string out_path() { return (std::filesystem::temp_directory_path() / "wheelleg_bench_rod_table.csv").string(); }

// The whole command: what `wheelleg rod-table ... --format csv -o FILE` does.
void write_csv_table(const std::string& path) {
  const RodTableSpec spec = grid();
  validate_rod_table_spec(spec);
  const SpanInverse inv(*robot().pro3);
  const BilinearError err = rod_table_bilinear_error(inv, spec);
  const io::TableMeta meta = rod_table_meta(spec, inv, err, "bench", robot(), "bench");
  const auto cols = rod_table_columns(spec);
  io::AtomicFile file(path);
  auto w = io::make_table_writer(io::TableFormat::Csv, file.stream(), meta, cols);
  write_rod_table_rows(inv, spec, *w);
  w->finish();
  io::AtomicFile side(path + ".meta.json");
  side.stream() << io::dump_json(io::table_meta_json(meta, cols));
  side.commit();
  file.commit();
}
}  // namespace

static void BM_RodTableCsvToFile(benchmark::State& state) {
  const std::string path = out_path();
  for (auto _ : state) write_csv_table(path);
  state.counters["cells"] = 1001.0 * 1001.0;
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}
BENCHMARK(BM_RodTableCsvToFile)->Unit(benchmark::kMillisecond)->Iterations(5);

// Accuracy of the file just written: every row read back against the bracketed solve.
static void BM_RodTableCsvAccuracy(benchmark::State& state) {
  const std::string path = out_path();
  write_csv_table(path);
  const auto& k = *robot().pro3;
  const SpanInverse inv(k);
  double worst = 0;
  std::size_t rows = 0;
  for (auto _ : state) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    char line[256];
    if (!f || !std::fgets(line, sizeof line, f)) {
      state.SkipWithError("cannot read the table");
      break;
    }
    worst = 0, rows = 0;
    double t, h, slope, x;
    char type[8], status[32];
    while (std::fgets(line, sizeof line, f)) {
      if (std::sscanf(line, "%lf,%lf,%lf,%7[^,],%lf,%31[^\r]", &t, &h, &slope, type, &x, status) != 6) {
        state.SkipWithError("malformed row");
        break;
      }
      const double exact = solve_span_bracketed(k, inv.interval(), pro3_target_span_mm(k, t, h)).extension_mm;
      worst = std::max(worst, std::fabs(x - exact));
      ++rows;
    }
    std::fclose(f);
  }
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["max_abs_err_mm"] = worst;  // requirement: < 1e-6 mm (6 decimals: <= 5e-7)
}
BENCHMARK(BM_RodTableCsvAccuracy)->Unit(benchmark::kMillisecond)->Iterations(1);

// Where the time goes, 1: the fast solves alone (closed-form seed + Newton on the chain).
static void BM_RodTableSolvesOnly(benchmark::State& state) {
  const RodTableSpec s = grid();
  const SpanInverse inv(*robot().pro3);
  RodStatus st;
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t i = 0; i < s.tread.count; ++i)
      for (std::size_t j = 0; j < s.riser.count; ++j) sum += inv.extension_for_stair(s.tread.at(i), s.riser.at(j), st);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["fallbacks"] = static_cast<double>(inv.fallbacks());
  state.counters["ns_per_solve"] =
      benchmark::Counter(1001.0 * 1001.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RodTableSolvesOnly)->Unit(benchmark::kMillisecond)->Iterations(5);

// 2: the bilinear-error bound (no solve per cell: the cell's T_Aim range and the verified
// curvature bins; issue 21, target with the rows: the whole 1e6-cell command <= 1 s).
static void BM_RodTableBilinearError(benchmark::State& state) {
  const RodTableSpec s = grid();
  const SpanInverse inv(*robot().pro3);
  BilinearError e;
  for (auto _ : state) benchmark::DoNotOptimize(e = rod_table_bilinear_error(inv, s));
  state.counters["max_err_mm"] = e.max_mm;
  state.counters["max_err_reachable_mm"] = e.max_reachable_mm;
}
BENCHMARK(BM_RodTableBilinearError)->Unit(benchmark::kMillisecond)->Iterations(5);

// 2b: the verified curvature bins alone (built once per table).
static void BM_RodTableCurvatureBins(benchmark::State& state) {
  const SpanInverse inv(*robot().pro3);
  for (auto _ : state) {
    const BilinearErrorBound b(inv);
    benchmark::DoNotOptimize(b.certified());
  }
}
BENCHMARK(BM_RodTableCurvatureBins)->Unit(benchmark::kMillisecond)->Iterations(5);

// 3: formatting and writing alone: the same rows with a cheap stand-in for the solve.
static void BM_RodTableFormatOnly(benchmark::State& state) {
  const RodTableSpec s = grid();
  const std::string path = out_path() + ".fmt";
  io::TableMeta meta;
  meta.row_count = s.tread.count * s.riser.count;
  const auto cols = rod_table_columns(s);
  for (auto _ : state) {
    io::AtomicFile file(path);
    auto w = io::make_table_writer(io::TableFormat::Csv, file.stream(), meta, cols);
    std::vector<io::TableCell> cells(6);
    for (std::size_t i = 0; i < s.tread.count; ++i)
      for (std::size_t j = 0; j < s.riser.count; ++j) {
        const double t = s.tread.at(i), h = s.riser.at(j);
        cells[0].number = t, cells[1].number = h, cells[2].number = std::atan2(h, t) * 57.29577951308232;
        cells[3].label = 0, cells[4].number = 0.1 * t - 0.05 * h, cells[5].label = 0;
        w->row(cells);
      }
    w->finish();
    file.commit();
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_RodTableFormatOnly)->Unit(benchmark::kMillisecond)->Iterations(5);

// 4: rows (solves + classification + formatting) onto a stream that discards them: no disk.
static void BM_RodTableRowsToNullStream(benchmark::State& state) {
  struct NullBuf : std::streambuf {
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
    int overflow(int c) override { return c; }
  } nullbuf;
  std::ostream null(&nullbuf);
  const RodTableSpec s = grid();
  const SpanInverse inv(*robot().pro3);
  io::TableMeta meta;
  meta.row_count = s.tread.count * s.riser.count;
  for (auto _ : state) {
    auto w = io::make_table_writer(io::TableFormat::Csv, null, meta, rod_table_columns(s));
    benchmark::DoNotOptimize(write_rod_table_rows(inv, s, *w).rows);
    w->finish();
  }
}
BENCHMARK(BM_RodTableRowsToNullStream)->Unit(benchmark::kMillisecond)->Iterations(5);

// Baseline: a plain bracketed (Brent) solve per cell, values only, no output.
static void BM_RodTableBaselineBracketedPerCell(benchmark::State& state) {
  const RodTableSpec s = grid();
  const auto& k = *robot().pro3;
  const Pro3Interval iv = pro3_assembled_interval(k);
  long iters = 0;
  for (auto _ : state) {
    double sum = 0;
    iters = 0;
    for (std::size_t i = 0; i < s.tread.count; ++i)
      for (std::size_t j = 0; j < s.riser.count; ++j) {
        const BracketedRoot b = solve_span_bracketed(k, iv, pro3_target_span_mm(k, s.tread.at(i), s.riser.at(j)));
        sum += b.extension_mm;
        iters += b.iterations;
      }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["brent_iters_per_cell"] = static_cast<double>(iters) / (1001.0 * 1001.0);
}
BENCHMARK(BM_RodTableBaselineBracketedPerCell)->Unit(benchmark::kMillisecond)->Iterations(1);

// Baseline for the whole command: the same CSV file, every value (rows and the error pass's
// corners and midpoints) from a plain per-cell bracketed solve instead of SpanInverse.
static void BM_RodTableCsvToFileBracketedBaseline(benchmark::State& state) {
  const RodTableSpec spec = grid();
  const auto& k = *robot().pro3;
  const Pro3Interval iv = pro3_assembled_interval(k);
  const SpanInverse inv(k, iv);  // only for the metadata
  auto brent = [&](double t, double h) { return solve_span_bracketed(k, iv, pro3_target_span_mm(k, t, h)); };
  const std::string path = out_path() + ".baseline";
  for (auto _ : state) {
    BilinearError err;
    std::vector<double> prev(spec.riser.count), cur(spec.riser.count);
    for (std::size_t i = 0; i < spec.tread.count; ++i) {
      for (std::size_t j = 0; j < spec.riser.count; ++j) cur[j] = brent(spec.tread.at(i), spec.riser.at(j)).extension_mm;
      if (i > 0)
        for (std::size_t j = 0; j + 1 < spec.riser.count; ++j) {
          const double mid = brent(spec.tread.at(i) - 0.5 * spec.tread.step_mm, spec.riser.at(j) + 0.5 * spec.riser.step_mm).extension_mm;
          err.max_mm = std::max(err.max_mm, std::fabs(0.25 * (prev[j] + prev[j + 1] + cur[j] + cur[j + 1]) - mid));
          ++err.cells;
        }
      std::swap(prev, cur);
    }
    const io::TableMeta meta = rod_table_meta(spec, inv, err, "bench", robot(), "bench");
    const auto cols = rod_table_columns(spec);
    io::AtomicFile file(path);
    auto w = io::make_table_writer(io::TableFormat::Csv, file.stream(), meta, cols);
    std::vector<io::TableCell> cells(6);
    for (std::size_t i = 0; i < spec.tread.count; ++i)
      for (std::size_t j = 0; j < spec.riser.count; ++j) {
        const double t = spec.tread.at(i), h = spec.riser.at(j);
        const BracketedRoot b = brent(t, h);
        const StairType ty = classify_stair({t, h});
        cells[0].number = t, cells[1].number = h, cells[2].number = rad_to_deg(stair_slope_rad({t, h}));
        cells[3].label = rod_table_type_label(ty);
        cells[4].number = b.extension_mm;
        cells[5].label = b.status == RodStatus::Ok ? 0 : b.status == RodStatus::BeyondMaxExtension ? 1 : 2;
        w->row(cells);
      }
    w->finish();
    io::AtomicFile side(path + ".meta.json");
    side.stream() << io::dump_json(io::table_meta_json(meta, cols));
    side.commit();
    file.commit();
  }
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".meta.json");
}
BENCHMARK(BM_RodTableCsvToFileBracketedBaseline)->Unit(benchmark::kMillisecond)->Iterations(2);
