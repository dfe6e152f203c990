#include "common.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::cli {

namespace {
bool parse_double(const std::string& s, double& out) {
  std::istringstream is(s);
  is >> out;
  return !is.fail() && is.eof();
}
std::string g_command_line;
}  // namespace

const CLI::Validator kPositiveFinite(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!parse_double(s, v) || !std::isfinite(v) || v <= 0)
        return "expected a finite positive number, got " + s;
      return "";
    },
    "POSITIVE", "positive finite");

const CLI::Validator kLengthMm(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!parse_double(s, v) || !std::isfinite(v) || v <= 0 || v > kMaxLength_mm)
        return "expected a length in (0, 100000] mm, got " + s;
      return "";
    },
    "MM", "length in mm");

const CLI::Validator kFrictionCoefficient(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!parse_double(s, v) || !std::isfinite(v) || v <= 0 || v > 10)
        return "expected a friction coefficient in (0, 10], got " + s;
      return "";
    },
    "MU", "friction coefficient");

const CLI::Validator kStairTreadMm(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!parse_double(s, v) || !std::isfinite(v) || v <= 0 || v > kMaxStairTread_mm)
        return "expected a stair tread in (0, 2000] mm, got " + s;
      return "";
    },
    "MM", "stair tread in mm");

const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!parse_double(s, v) || !std::isfinite(v)) return "expected a finite number, got " + s;
      return "";
    },
    "NUMBER", "finite");

CLI::Option* add_robot_option(CLI::App& sub, std::string& target, const std::string& default_robot) {
  target = default_robot;
  return sub.add_option("--robot", target,
                        "Robot: built-in name (swhegpro, swhegpro3) or path to a robot JSON file")
      ->capture_default_str();
}

CLI::Option* add_json_flag(CLI::App& sub, bool& target) {
  return sub.add_flag("--json", target, "Print exactly one JSON object on stdout");
}

Robot load_robot_option(const std::string& value) { return io::load_robot(value); }

void print_json(const nlohmann::json& j) { std::cout << io::dump_json(j) << std::flush; }

void set_command_line(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i) g_command_line += ' ';
    g_command_line += argv[i];
  }
}
const std::string& command_line() { return g_command_line; }

GridRange parse_grid_range(const std::string& flag, const std::string& text) {
  GridRange r;
  auto bad = [&](const std::string& why) -> InputError {
    return InputError(flag + ": " + why + " (expected LO:HI:STEP, got \"" + text + "\")");
  };
  auto p1 = text.find(':');
  auto p2 = p1 == std::string::npos ? p1 : text.find(':', p1 + 1);
  if (p1 == std::string::npos || p2 == std::string::npos || text.find(':', p2 + 1) != std::string::npos)
    throw bad("malformed range");
  if (!parse_double(text.substr(0, p1), r.lo) || !parse_double(text.substr(p1 + 1, p2 - p1 - 1), r.hi) ||
      !parse_double(text.substr(p2 + 1), r.step))
    throw bad("non-numeric range");
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || !std::isfinite(r.step)) throw bad("non-finite range");
  if (r.lo > r.hi) throw bad("inverted range, LO > HI");
  if (r.step <= 0) throw bad("STEP must be positive");
  double n = std::floor((r.hi - r.lo) / r.step + 1e-9) + 1.0;
  if (n > 1e12) throw bad("too many points");
  r.count = static_cast<std::size_t>(n);
  return r;
}

void apply_spoke_reading(Robot& robot, const std::string& reading) {
  if (reading.empty()) return;
  if (!robot.pro3) throw InputError("--spoke-reading: robot \"" + robot.name + "\" has no SWhegPro3 wheel");
  std::string known;
  for (const auto& [name, off] : robot.pro3->spoke_readings) {
    if (name == reading) {
      robot.pro3->spoke_reading = name;
      robot.pro3->spoke_offset_mm = off;
      return;
    }
    known += (known.empty() ? "" : ", ") + name;
  }
  throw InputError("--spoke-reading: \"" + reading + "\" is not a reading of robot \"" + robot.name + "\" (" + known + ")");
}

CLI::Option* add_spoke_reading_option(CLI::App& sub, std::string& target) {
  return sub.add_option("--spoke-reading", target,
                        "Spoke reading from the robot file's wheel_linkage/spoke_readings (default: the file's spoke_reading)");
}

}  // namespace wheelleg::cli
