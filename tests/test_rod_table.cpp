// rod-table: spec validation, streamed bilinear error against a brute-force evaluation,
// CSV read-back, and the generated C header compiled as C99.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/solvers/rod_table.hpp"

using namespace wheelleg;

using wheelleg::test_support::pro3_robot;
namespace {
const SpanInverse& inverse() {
  static const SpanInverse inv(*pro3_robot().pro3);
  return inv;
}
double exact(double tread, double riser) {
  const auto& k = *pro3_robot().pro3;
  return solve_span_bracketed(k, inverse().interval(), pro3_target_span_mm(k, tread, riser)).extension_mm;
}
RodTableSpec spec(double t0, double ts, std::size_t tn, double r0, double rs, std::size_t rn) {
  RodTableSpec s;
  s.tread = {t0, ts, tn};
  s.riser = {r0, rs, rn};
  return s;
}
// The message of the InputError the spec's validation throws, or "(no error)".
std::string spec_error(const RodTableSpec& s) {
  return wheelleg::test_support::input_error([&] { validate_rod_table_spec(s); });
}
// Brute force: every cell on an n x n lattice (edges and corners included) against the
// bracketed solve; a lower bound of the true maximum that tightens as n grows.
double brute_force_error(const RodTableSpec& s, int n = 41) {
  double worst = 0;
  const std::size_t ci = s.tread.count > 1 ? s.tread.count - 1 : 1, cj = s.riser.count > 1 ? s.riser.count - 1 : 1;
  for (std::size_t i = 0; i < ci; ++i)
    for (std::size_t j = 0; j < cj; ++j) {
      const double t0 = s.tread.at(i), r0 = s.riser.at(j);
      const double dt = s.tread.count > 1 ? s.tread.step_mm : 0, dr = s.riser.count > 1 ? s.riser.step_mm : 0;
      const double c00 = exact(t0, r0), c10 = exact(t0 + dt, r0), c01 = exact(t0, r0 + dr), c11 = exact(t0 + dt, r0 + dr);
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const double u = a / (n - 1.0), v = b / (n - 1.0);
          const double interp = (1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + (1 - u) * v * c01 + u * v * c11;
          worst = std::max(worst, std::fabs(interp - exact(t0 + u * dt, r0 + v * dr)));
        }
    }
  return worst;
}
std::string write_table(const RodTableSpec& s, io::TableFormat f) {
  const BilinearError err = rod_table_bilinear_error(inverse(), s);
  const auto meta = rod_table_meta(s, inverse(), err, "test", pro3_robot(), "wheelleg rod-table --test");
  std::ostringstream os;
  auto w = io::make_table_writer(f, os, meta, rod_table_columns(s));
  write_rod_table_rows(inverse(), s, *w);
  w->finish();
  return os.str();
}
}  // namespace

TEST(RodTable, SpecValidationNamesTheFlag) {
  EXPECT_NE(spec_error(spec(0, 1, 3, 100, 1, 3)).find("--tread"), std::string::npos);
  EXPECT_NE(spec_error(spec(-5, 1, 3, 100, 1, 3)).find("--tread"), std::string::npos);
  EXPECT_NE(spec_error(spec(240, 1, 3, 0, 1, 3)).find("--riser"), std::string::npos);
  EXPECT_NE(spec_error(spec(240, 0, 3, 100, 1, 3)).find("--tread"), std::string::npos);
  EXPECT_NE(spec_error(spec(240, 1, 3, 100, -1, 3)).find("--riser"), std::string::npos);
  EXPECT_NE(spec_error(spec(240, 1, 3, NAN, 1, 3)).find("--riser"), std::string::npos);
  const std::string big = spec_error(spec(240, 1e-5, 100001, 100, 1e-3, 1000));
  EXPECT_NE(big.find("1e8"), std::string::npos) << big;
  EXPECT_NE(big.find("--tread"), std::string::npos);
  EXPECT_EQ(spec_error(spec(240, 1e-5, 100000, 100, 1e-3, 1000)), "(no error)");  // exactly 1e8
  EXPECT_EQ(spec_error(spec(240, 1, 1001, 100, 1, 1001)), "(no error)");  // the 1 mm grid
}

// Brute force per cell: the largest error on an n x n lattice of the cell (a lower bound of
// the cell's true maximum).
double cell_brute_force(double t0, double dt, double r0, double dr, int n = 41) {
  const double c00 = exact(t0, r0), c10 = exact(t0 + dt, r0), c01 = exact(t0, r0 + dr), c11 = exact(t0 + dt, r0 + dr);
  double worst = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double u = a / (n - 1.0), v = b / (n - 1.0);
      const double interp = (1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + (1 - u) * v * c01 + u * v * c11;
      worst = std::max(worst, std::fabs(interp - exact(t0 + u * dt, r0 + v * dr)));
    }
  return worst;
}

TEST(RodTable, BilinearErrorBoundIsATrueUpperBound) {
  const BilinearErrorBound bound(inverse());
  ASSERT_TRUE(bound.certified());
  // Coarse cells across the reach boundary (the clamp's kink) and the C range below it.
  const RodTableSpec s = spec(240, 15, 15, 60, 9, 13);
  const BilinearError e = rod_table_bilinear_error(inverse(), s);
  EXPECT_EQ(e.cells, 14u * 12u);
  // Never below a dense evaluation, cell by cell; and not loose: within a small factor of it
  // on the cells that carry the table's figure.
  const double brute = brute_force_error(s);
  EXPECT_GE(e.max_mm + 1e-12, brute);
  EXPECT_LE(e.max_mm, 2.5 * brute) << e.max_mm << " vs " << brute;
  double worst_ratio = 0;
  for (std::size_t i = 0; i + 1 < s.tread.count; ++i)
    for (std::size_t j = 0; j + 1 < s.riser.count; ++j) {
      const double b = bound.cell(s.tread.at(i), 15, s.riser.at(j), 9);
      const double c = cell_brute_force(s.tread.at(i), 15, s.riser.at(j), 9, 21);
      // (+1e-12: the bound is for exact arithmetic; interpolating in double and the exact
      // solves' own 1e-13 mm add a few ulps, e.g. 7e-15 mm on cells clamped at x = 50 mm.)
      EXPECT_GE(b + 1e-12, c) << s.tread.at(i) << " x " << s.riser.at(j);
      if (c > 1e-2 * brute) worst_ratio = std::max(worst_ratio, b / c);
    }
  EXPECT_LT(worst_ratio, 50.0);  // loosest where the kink just grazes a cell
  EXPECT_GT(e.max_mm, 0.0);
  EXPECT_LE(e.max_reachable_mm, e.max_mm);
  // Halving the steps cuts the bound in the reachable cells fourfold (O(h^2)), like the error.
  const RodTableSpec coarse = spec(240, 10, 7, 80, 10, 6), fine = spec(240, 5, 13, 80, 5, 11);
  const double ec = rod_table_bilinear_error(inverse(), coarse).max_reachable_mm;
  const double ef = rod_table_bilinear_error(inverse(), fine).max_reachable_mm;
  EXPECT_GT(ec / ef, 3.0);
  EXPECT_LT(ec / ef, 5.0);
  EXPECT_GE(ef, brute_force_error(fine, 21) * (1 - 1e-9));
}

TEST(RodTable, BilinearErrorBoundHoldsAtRandomPointsOfFirmwareCells) {
  // Firmware-sized cells (0.21 x 0.1 mm and 1 x 1 mm) at random places of the A/B/C ranges
  // and across the reach boundary: the interpolation error at random points never exceeds the
  // cell's bound, and the bound is not far above the largest error found.
  const BilinearErrorBound bound(inverse());
  std::mt19937_64 rng(2101);
  std::uniform_real_distribution<double> tread(240, 450), riser(80, 180), unit(0, 1);
  double worst_smooth_ratio = 0;
  for (int c = 0; c < 400; ++c) {
    const bool fine = c % 2 == 0;
    const double dt = fine ? 0.21 : 1.0, dr = fine ? 0.1 : 1.0;
    const double t0 = tread(rng), r0 = riser(rng);
    const double b = bound.cell(t0, dt, r0, dr);
    const double c00 = exact(t0, r0), c10 = exact(t0 + dt, r0), c01 = exact(t0, r0 + dr), c11 = exact(t0 + dt, r0 + dr);
    double worst = 0;
    for (int k = 0; k < 50; ++k) {
      const double u = unit(rng), v = unit(rng);
      const double interp = (1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + (1 - u) * v * c01 + u * v * c11;
      worst = std::max(worst, std::fabs(interp - exact(t0 + u * dt, r0 + v * dr)));
    }
    ASSERT_LE(worst, b + 1e-12) << t0 << " x " << r0;  // + the exact solves' own 1e-13 mm
    const double span_hi = inverse().interval().span_hi_mm;
    const double tmax = pro3_target_span_mm(*pro3_robot().pro3, t0 + dt, r0 + dr);
    if (tmax < span_hi - 2 && worst > 0) worst_smooth_ratio = std::max(worst_smooth_ratio, b / cell_brute_force(t0, dt, r0, dr, 9));
  }
  EXPECT_LT(worst_smooth_ratio, 3.0);  // smooth cells: the bound is close to the true maximum
}

TEST(RodTable, BilinearErrorOnDegenerateAxes) {
  // One tread: linear interpolation along the riser.
  const RodTableSpec line = spec(280, 1, 1, 60, 10, 9);
  const BilinearError el = rod_table_bilinear_error(inverse(), line);
  EXPECT_EQ(el.cells, 8u);
  double worst = 0;
  for (std::size_t j = 0; j + 1 < 9; ++j)
    for (int k = 1; k < 1000; ++k) {
      const double u = k / 1000.0;
      worst = std::max(worst, std::fabs((1 - u) * exact(280, line.riser.at(j)) + u * exact(280, line.riser.at(j + 1)) -
                                        exact(280, line.riser.at(j) + 10 * u)));
    }
  EXPECT_GE(el.max_mm + 1e-12, worst);
  EXPECT_LE(el.max_mm, worst * 3);
  EXPECT_EQ(rod_table_bilinear_error(inverse(), spec(280, 1, 1, 60, 1, 1)).cells, 0u);
  // Every corner clamped at full extension (B range, far out of reach): x* is constant.
  EXPECT_EQ(rod_table_bilinear_error(inverse(), spec(420, 1, 5, 160, 1, 5)).max_mm, 0.0);
}

TEST(RodTable, CsvReadsBack) {
  const RodTableSpec s = spec(240, 25, 9, 80, 12.5, 8);
  std::istringstream in(write_table(s, io::TableFormat::Csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "tread_mm,riser_mm,slope_deg,type,extension_mm,status\r");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ASSERT_FALSE(line.empty());
    ASSERT_EQ(line.back(), '\r');
    line.pop_back();
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 6u) << line;
    const double t = std::stod(f[0]), r = std::stod(f[1]);
    EXPECT_NEAR(t, s.tread.at(rows / 8), 1e-9);
    EXPECT_NEAR(r, s.riser.at(rows % 8), 1e-9);
    EXPECT_NEAR(std::stod(f[2]), std::atan2(r, t) * 180 / 3.14159265358979323846, 5e-5);
    EXPECT_NEAR(std::stod(f[4]), exact(t, r), 5e-7) << line;
    const RodStatus st = solve_span_bracketed(*pro3_robot().pro3, inverse().interval(),
                                              pro3_target_span_mm(*pro3_robot().pro3, t, r)).status;
    EXPECT_EQ(f[5], to_string(st));
    EXPECT_TRUE(f[3] == "A" || f[3] == "B" || f[3] == "C" || f[3] == "none");
    ++rows;
  }
  EXPECT_EQ(rows, 72u);
}

TEST(RodTable, JsonAndYamlStateTheError) {
  const RodTableSpec s = spec(240, 30, 4, 80, 20, 5);
  const auto j = nlohmann::json::parse(write_table(s, io::TableFormat::Json));
  EXPECT_EQ(j.at("rows").size(), 20u);
  const double e = j.at("meta").at("facts").at("max_bilinear_error_mm").get<double>();
  EXPECT_NEAR(e, rod_table_bilinear_error(inverse(), s).max_mm, 1e-15);
  EXPECT_EQ(j.at("meta").at("robot_sha256").get<std::string>(), pro3_robot().sha256);
  const std::string y = write_table(s, io::TableFormat::Ros2Yaml);
  EXPECT_NE(y.find("max_bilinear_error_mm: "), std::string::npos);
  EXPECT_NE(y.find("      extension_mm: ["), std::string::npos);
  EXPECT_NE(y.find("/**:\n  ros__parameters:\n"), std::string::npos);
  // Double parameters stay doubles in YAML (ROS 2 types a bare "240" as an integer).
  EXPECT_NE(y.find("        origin: 240.0\n"), std::string::npos) << y.substr(0, 2000);
  EXPECT_NE(y.find("    valid_extension_lo_mm: 0.0\n"), std::string::npos);
  EXPECT_NE(y.find("    rod_base_length_mm: 105.0\n"), std::string::npos);
}

TEST(RodTable, CHeaderCompilesAndInterpolates) {
  namespace fs = std::filesystem;
  const RodTableSpec s = spec(240, 20, 4, 80, 20, 3);  // 240..300 x 80..120
  fs::path dir = fs::temp_directory_path() / ("wheelleg_rodtable_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  { std::ofstream(dir / "rod_table.h") << write_table(s, io::TableFormat::CHeader); }
  // Firmware-style lookup at (290, 110): bilinear between the rows the usage text names.
  {
    std::ofstream c(dir / "main.c");
    c << "#include \"rod_table.h\"\n#include <stdio.h>\n"
         "int main(void) {\n"
         "  const struct wheelleg_rod_table_row* t = wheelleg_rod_table_rows();\n"
         "  double it = (290.0 - WHEELLEG_ROD_TABLE_TREAD_MM_ORIGIN) / WHEELLEG_ROD_TABLE_TREAD_MM_STEP;\n"
         "  double ir = (110.0 - WHEELLEG_ROD_TABLE_RISER_MM_ORIGIN) / WHEELLEG_ROD_TABLE_RISER_MM_STEP;\n"
         "  unsigned i0 = (unsigned)it, j0 = (unsigned)ir, n = WHEELLEG_ROD_TABLE_RISER_MM_COUNT;\n"
         "  double ft = it - i0, fr = ir - j0;\n"
         "  double v = (1 - ft) * (1 - fr) * t[i0 * n + j0].extension_mm + (1 - ft) * fr * t[i0 * n + j0 + 1].extension_mm\n"
         "           + ft * (1 - fr) * t[(i0 + 1) * n + j0].extension_mm + ft * fr * t[(i0 + 1) * n + j0 + 1].extension_mm;\n"
         "  if (WHEELLEG_ROD_TABLE_ROWS != 12u || t[0].status != WHEELLEG_ROD_TABLE_STATUS_OK) return 1;\n"
         "  printf(\"%.9f %.9g %s\\n\", v, WHEELLEG_ROD_TABLE_MAX_BILINEAR_ERROR_MM, wheelleg_rod_table_type_label(t[0].type));\n"
         "  return 0;\n}\n";
  }
  const std::string cmd = "gcc -std=c99 -Wall -Wextra -Werror -pedantic -o " + (dir / "demo").string() + " " +
                          (dir / "main.c").string() + " 2>&1 && " + (dir / "demo").string() + " > " +
                          (dir / "out.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream out(dir / "out.txt");
  double v = 0, err = 0;
  std::string type;
  out >> v >> err >> type;
  const double interp = 0.25 * (exact(280, 100) + exact(280, 120) + exact(300, 100) + exact(300, 120));
  EXPECT_NEAR(v, interp, 1e-5);           // the table's own interpolation (6 decimals)
  EXPECT_NEAR(v, exact(290, 110), err + 1e-5);  // within the stated error of the exact value
  EXPECT_EQ(type, "C");
  const std::string header = write_table(s, io::TableFormat::CHeader);
  EXPECT_NE(header.find(pro3_robot().sha256), std::string::npos);
  EXPECT_NE(header.find("wheelleg rod-table --test"), std::string::npos);
  fs::remove_all(dir);
}

// io::format_fixed has a fast integer path (added for the rod-table benchmark); it must give
// the same bytes as std::to_chars fixed, with "-0.000" folded to "0.000".
TEST(RodTable, FormatFixedFastPathMatchesToChars) {
  auto reference = [](double v, int d) {
    char b[80];
    auto res = std::to_chars(b, b + 79, v, std::chars_format::fixed, d);
    std::string s(b, res.ptr);
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
    return s;
  };
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mag(-12, 12), unit(0, 1);
  char buf[64];
  for (int i = 0; i < 200000; ++i) {
    const int d = static_cast<int>(rng() % 10);
    double v = std::pow(10.0, mag(rng)) * (rng() % 2 ? 1 : -1);
    if (i % 4 == 0) v = std::round(v * std::pow(10.0, d)) / std::pow(10.0, d) + (unit(rng) - 0.5) * 1e-12;  // near ties / grid
    if (i % 8 == 1) v = (std::floor(v * std::pow(10.0, d)) + 0.5) / std::pow(10.0, d);                    // halves
    const std::size_t n = io::format_fixed(buf, v, d);
    ASSERT_EQ(std::string(buf, n), reference(v, d)) << v << " " << d;
  }
  for (double v : {0.0, -0.0, -0.0004, 0.0005, 0.0015, 2.5, -2.5, 1e12, -1e15, 123.4565, 0.1 + 0.2})
    for (int d : {0, 1, 3, 6, 9}) {
      const std::size_t n = io::format_fixed(buf, v, d);
      ASSERT_EQ(std::string(buf, n), reference(v, d)) << v << " " << d;
    }
}
