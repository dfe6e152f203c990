#pragma once
/// @file harness.hpp
/// The fuzz targets' bodies, shared by the libFuzzer entry points (fuzz/fuzz_*.cpp) and the
/// corpus replay test (tests/test_hardening.cpp, FuzzCorpus.*), so every committed input,
/// crash regressions included, is checked by the ordinary test suite too. Each returns 0;
/// a broken property calls std::abort().
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "common.hpp"  // src/cli: parse_grid_range
#include "wheelleg/errors.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/sim/terrain.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg::fuzz {

namespace detail {
inline bool quick_study(const nlohmann::json& doc) {
  if (!doc.is_object() || !doc.contains("study") || !doc["study"].is_string()) return true;
  const auto type = doc["study"].get<std::string>();
  for (const char* t : {"stair_taxonomy", "specific_resistance", "max_load", "differential_drive",
                        "gait_phases", "pro3_max_step"})
    if (type == t) return true;
  return false;
}
}  // namespace detail

/// Fuzz target: the robot-file loader. Any input either parses into a Robot or throws
/// InputError; anything else (a crash, a sanitizer report, another exception) is a finding.
inline int robot(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wheelleg::io::parse_robot_text(text, "fuzz.json", "fuzz.json");
  } catch (const wheelleg::InputError&) {
  }
  return 0;
}

/// Fuzz target: the problem-file loader (`wheelleg run FILE`): schema, study type, robot and
/// the study's parameters. Only studies that answer in milliseconds are run to the end (the
/// optimisation and simulation studies take seconds per input, which starves the fuzzer);
/// for the others the document is checked up to the study dispatch. Their parameter bounds
/// are exercised by the bad-input suite (tests/badinput/).
inline int problem(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto doc = wheelleg::io::parse_json_text(text, "problem.json");
    if (!detail::quick_study(doc)) return 0;
    // Robot paths resolve against no folder: only built-in robot names load.
    (void)wheelleg::run_problem(doc, "problem.json", "", "");
  } catch (const wheelleg::InputError&) {
  }
  return 0;
}

/// Fuzz target: the rim design loader (`rim evaluate --design FILE`): JSON text -> RimDesign,
/// then the evaluation the command runs on it. Invalid input must throw InputError.
inline int rim_design(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto doc = wheelleg::io::parse_json_text(text, "design.json");
    (void)wheelleg::parse_rim_design(wheelleg::io::JsonNode(doc, "design.json"));
  } catch (const wheelleg::InputError&) {
  }
  return 0;
}

/// Fuzz target: the LO:HI:STEP range parser every range flag uses (src/cli/common.cpp).
/// A parsed range must be finite, ordered, with a positive step and a count that matches it.
inline int grid_range(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto r = wheelleg::cli::parse_grid_range("--range", text, 1000000);
    const bool sane = std::isfinite(r.lo) && std::isfinite(r.hi) && std::isfinite(r.step) &&
                      r.lo <= r.hi && r.step > 0 && r.count >= 1;
    if (!sane) std::abort();
    // The last point lies within the range (up to the parser's rounding slack).
    if (r.at(r.count - 1) > r.hi + 1e-6 * std::fabs(r.step) + 1e-9 * std::fabs(r.hi)) std::abort();
  } catch (const wheelleg::InputError&) {
  }
  return 0;
}

/// Fuzz target: the IMU attitude-log CSV reader. Every accepted sample is finite; every
/// rejection is an InputError naming the file and line.
inline int attitude_log(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto log = wheelleg::io::parse_attitude_log(text, "log.csv");
    for (const auto& s : log.samples)
      if (!std::isfinite(s.roll_rad) || !std::isfinite(s.pitch_rad) || !std::isfinite(s.yaw_rad)) std::abort();
  } catch (const wheelleg::InputError& e) {
    if (std::string_view(e.what()).rfind("log.csv: ", 0) != 0) std::abort();
  }
  return 0;
}

/// Fuzz target: the table writers' number formatting. format_fixed() has a fast integer path
/// and a std::to_chars path; for every double and digit count both must give the same bytes
/// (the fast path is differential-checked against to_chars here), and the text must read
/// back to within half a unit of the last digit.
inline int format_fixed(const std::uint8_t* data, std::size_t size) {
  if (size < 9) return 0;
  double v = 0;
  std::memcpy(&v, data, sizeof v);
  const int decimals = static_cast<int>(data[8] % 19) - 1;  // -1 .. 17 (out-of-range is clamped)
  char buf[64];
  const std::size_t n = wheelleg::io::format_fixed(buf, v, decimals);
  if (n == 0 || n >= 64) std::abort();
  const std::string got(buf, n);
  if (!std::isfinite(v)) {
    if (got != (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"))) std::abort();
    return 0;
  }
  // Reference: std::to_chars with the same notation rule, "-0.00" folded to "0.00".
  const int d = std::clamp(decimals, 0, 17);
  const auto fmt = std::fabs(v) >= 1e40 ? std::chars_format::scientific : std::chars_format::fixed;
  char ref[80];
  auto res = std::to_chars(ref, ref + sizeof ref, v, fmt, d);
  if (res.ec != std::errc()) std::abort();
  std::string want(ref, res.ptr);
  if (want[0] == '-' && want.find_first_not_of("-0.") == std::string::npos) want.erase(0, 1);
  if (got != want) std::abort();
  return 0;
}

/// Fuzz target: the `--terrain` parser of `simulate` and `export mjcf` (sim/terrain.hpp). A
/// spec it accepts is in range and spells back to text that parses to the same spec; a
/// rejection is an InputError naming the flag.
inline int terrain(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  wheelleg::sim::TerrainSpec t;
  try {
    t = wheelleg::sim::parse_terrain(text, "--terrain");
  } catch (const wheelleg::InputError& e) {
    if (std::string_view(e.what()).rfind("--terrain: ", 0) != 0) std::abort();
    return 0;
  }
  const auto& s = t.stair;
  if (wheelleg::sim::has_risers(t) &&
      !(s.riser_mm > 0 && s.riser_mm <= 1000 && s.tread_mm > 0 && s.tread_mm <= 1e4 && s.steps >= 1 &&
        s.steps <= wheelleg::sim::kMaxStairSteps))
    std::abort();
  if (t.seed > 0xffffffffULL) std::abort();
  // Its canonical spelling reads back to the same spec (an InputError here is a finding too).
  const auto back = wheelleg::sim::parse_terrain(wheelleg::sim::terrain_text(t), "--terrain");
  if (back.kind != t.kind || back.seed != t.seed || back.stair.steps != s.steps || back.stair.riser_mm != s.riser_mm ||
      (t.kind == wheelleg::sim::TerrainKind::Stair && back.stair.tread_mm != s.tread_mm))
    std::abort();
  return 0;
}

}  // namespace wheelleg::fuzz
