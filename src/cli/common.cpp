#include "common.hpp"

#include <cmath>
#include <iostream>
#include <cstdio>
#include <sstream>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::cli {

namespace {
/// Strict: the whole text is one number, no spaces around it.
bool parse_double(const std::string& s, double& out) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
  std::istringstream is(s);
  is >> out;
  return !is.fail() && is.eof();
}
std::string g_command_line;
bool g_full_precision = false;

std::string fixed(double v, int decimals) {
  if (g_full_precision) return io::format_number(v, 17);
  if (!std::isfinite(v)) return io::format_number(v);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}
}  // namespace

const CLI::Validator kPositiveFinite(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!parse_double(s, v) || !std::isfinite(v) || v <= 0)
        return "expected a finite positive number, got " + s;
      return "";
    },
    "POSITIVE", "positive finite");

const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      double v = 0;
      if (!parse_double(s, v) || !std::isfinite(v)) return "expected a finite number, got " + s;
      return "";
    },
    "NUMBER", "finite");

CLI::Validator number_in(const std::string& what, double lo, double hi, const std::string& unit, bool lo_closed,
                         const std::string& why_low) {
  const std::string range = std::string(lo_closed ? "[" : "(") + io::format_number(lo, 10) + ", " +
                            io::format_number(hi, 10) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double v = 0;
        if (!parse_double(s, v) || !std::isfinite(v) || v > hi || v < lo || (!lo_closed && v == lo)) {
          const bool low = parse_double(s, v) && std::isfinite(v) && v >= 0 && v <= lo && !why_low.empty();
          return "expected " + what + " in " + range + ", got " + s + (low ? " (" + why_low + ")" : "");
        }
        return "";
      },
      "NUMBER in " + range, what);
}

CLI::Validator zero_or_magnitude_in(const std::string& what, double min_magnitude, double max_magnitude,
                                    const std::string& unit, const std::string& why_small) {
  const std::string range = "0 or +-[" + io::format_number(min_magnitude, 10) + ", " + io::format_number(max_magnitude, 10) +
                            "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double v = 0;
        if (!parse_double(s, v) || !std::isfinite(v) || std::fabs(v) > max_magnitude)
          return "expected " + what + " of " + range + ", got " + s;
        if (v != 0 && std::fabs(v) < min_magnitude) return "expected " + what + " of " + range + ", got " + s + " (" + why_small + ")";
        return "";
      },
      "NUMBER " + range, what);
}

CLI::Validator stair_size_in(const std::string& what, double lo, double hi) {
  CLI::Validator v = number_in(what, lo, hi, "mm", true, kStairLimitsReason);
  v.name(kStairSizeValidator);
  return v;
}

CLI::Validator whole_number_in(long lo, long hi) {
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        std::size_t used = 0;
        long v = 0;
        bool ok = !s.empty() && (std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '-');
        try {
          if (ok) v = std::stol(s, &used);
        } catch (const std::exception&) {
          ok = false;
        }
        if (!ok || used != s.size() || v < lo || v > hi) return "expected a whole number from " + range + ", got " + s;
        return "";
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "whole number");
}

CLI::Validator one_of(const std::vector<std::string>& choices) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ",") + c;
  return CLI::Validator(
      [choices, list](std::string& s) -> std::string {
        for (const auto& c : choices)
          if (s == c) return "";
        const std::string near = closest_name(s, choices);
        return "expected one of {" + list + "}, got \"" + s + "\"" + (near.empty() ? "" : "; did you mean " + near + "?");
      },
      "{" + list + "}", "one of");
}

const CLI::Validator kLengthMm = number_in("a length", 0, kMaxLength_mm, "mm");
const CLI::Validator kFrictionCoefficient =
    number_in("a friction coefficient", 0.01, 10, "", true,
              "the robot file's bound: no surface a wheel meets is that slippery (wet ice is about 0.02, PTFE on steel 0.04)");
const CLI::Validator kStairTreadMm = stair_size_in("a stair tread", kMinStairTread_mm, kMaxStairTread_mm);
const CLI::Validator kStairRiserMm = stair_size_in("a stair riser", kMinStairRiser_mm, kMaxStairRiser_mm);
const CLI::Validator kWheelbaseMm = number_in("a wheelbase", 0, kMaxWheelbase_mm, "mm");

void set_full_precision(bool full) { g_full_precision = full; }
std::string text_mm(double v_mm) { return fixed(v_mm, 3); }
std::string text_deg(double v_deg) { return fixed(v_deg, 2); }
std::string text_number(double v) { return g_full_precision ? io::format_number(v, 17) : io::format_number(v, 4); }
std::string text_json(const nlohmann::json& v) {
  if (v.is_number_float()) return text_number(v.get<double>());
  if (v.is_array()) {
    std::string out = "[";
    for (const auto& e : v) out += (out.size() > 1 ? ", " : "") + text_json(e);
    return out + "]";
  }
  return v.dump();
}


CLI::Option* add_robot_option(CLI::App& sub, std::string& target, const std::string& default_robot) {
  target = default_robot;
  return sub.add_option("--robot", target,
                        "Robot: built-in name (swhegpro, swhegpro3) or path to a robot JSON file")
      ->capture_default_str();
}

std::string extension_range_text(const Robot& robot) { return extension_range_text(valid_extension_range(robot)); }

std::string extension_range_note() {
  static const std::string note = [] {
    try {
      return "Valid extension range (swhegpro3: " + extension_range_text(io::load_robot("swhegpro3")) +
             "; another --robot: its own range, stated in errors and by rod-length).";
    } catch (const std::exception&) {
      return std::string();
    }
  }();
  return note;
}

CLI::Option* add_extension_option(CLI::App& sub, std::optional<double>& target) {
  sub.footer([] { return extension_range_note(); });  // computed only when --help is printed
  return sub.add_option("--extension", target,
                        "Push-rod extension x, mm, inside the robot's valid extension range (see below; default: fully "
                        "opened)")
      ->check(number_in("a push-rod extension", -kMaxLength_mm, kMaxLength_mm, "mm", true));
}

CLI::Option* add_contact_option(CLI::App& sub, std::string& target, const std::string& what) {
  return sub.add_option("--contact", target, what + ": friction (default) or rigid")
      ->check(one_of({"friction", "rigid"}))
      ->capture_default_str();
}

CLI::Option* add_table_format_option(CLI::App& sub, std::string& target) {
  return sub.add_option("--format", target, "Table format: csv, json, c-header or ros2-yaml")
      ->check(one_of({"csv", "json", "c-header", "ros2-yaml"}))
      ->capture_default_str();
}

CLI::Option* add_json_flag(CLI::App& sub, bool& target) {
  return sub.add_flag("--json", target, "Print exactly one JSON object on stdout");
}

namespace {
/// A validator that runs `check` on the value and reports its InputError.
CLI::Validator path_check(void (*check)(const std::string&), const std::string& desc) {
  return CLI::Validator(
      [check](std::string& s) -> std::string {
        try {
          check(s);
        } catch (const InputError& e) {
          return e.what();
        }
        return "";
      },
      desc, desc);
}
}  // namespace

const CLI::Validator kOutputFile = path_check([](const std::string& p) { (void)io::check_output_file(p); }, "OUTPUT_FILE");
const CLI::Validator kOutputFolder = path_check(&io::StagedFolder::check_target, "OUTPUT_FOLDER");

CLI::Option* add_output_file_option(CLI::App& sub, const std::string& name, std::string& target,
                                    const std::string& description) {
  return sub.add_option(name, target,
                        description + " (written atomically; a FIFO or device such as /dev/null directly, "
                                      "/dev/stdout to stdout)")
      ->check(kOutputFile);
}

CLI::Option* add_output_folder_option(CLI::App& sub, const std::string& name, std::string& target,
                                      const std::string& description) {
  return sub.add_option(name, target, description + " (created if missing; the files appear only when the run succeeds)")
      ->check(kOutputFolder);
}

void annotate_help(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    try {
      (void)o->get_validator(kStairSizeValidator);
    } catch (const CLI::OptionNotFound&) {
      continue;
    }
    o->description(o->get_description() + "; " + kStairLimitsReason);
  }
  for (CLI::App* s : app.get_subcommands([](CLI::App*) { return true; })) annotate_help(*s);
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

GridRange parse_grid_range(const std::string& flag, const std::string& text, std::size_t max_points) {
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
  const double intervals = (r.hi - r.lo) / r.step;
  if (intervals + 1 > static_cast<double>(max_points))
    throw InputError(flag + ": " + text + " has " + io::format_number(std::floor(intervals + 1e-9) + 1, 4) +
                     " points, more than the limit of " + std::to_string(max_points));
  const double whole = std::round(intervals);
  // The points must land on HI (within 1e-9 of a step): a table that silently stops short of
  // the range asked for is a table for another range.
  if (std::abs(intervals - whole) > 1e-9 * std::max(1.0, whole)) {
    const double below = r.lo + std::floor(intervals) * r.step, above = r.lo + std::ceil(intervals) * r.step;
    auto range = [&](double hi) {
      return io::format_number(r.lo, 10) + ":" + io::format_number(hi, 10) + ":" + io::format_number(r.step, 10);
    };
    std::string msg = flag + ": " + text + " does not land on HI = " + io::format_number(r.hi, 10) + " (the last point would be " +
                      io::format_number(below, 10) + "); nearest ranges that do: " + range(below) + " or " + range(above);
    // A step near the one asked for that divides HI - LO, when it is a short decimal.
    for (double k : {std::floor(intervals), std::ceil(intervals)}) {
      if (k < 1) continue;
      const double s = (r.hi - r.lo) / k;
      if (std::abs(s * 1000 - std::round(s * 1000)) < 1e-6) {
        msg += ", or " + io::format_number(r.lo, 10) + ":" + io::format_number(r.hi, 10) + ":" + io::format_number(s, 10);
        break;
      }
    }
    throw InputError(msg);
  }
  r.count = static_cast<std::size_t>(whole) + 1;
  return r;
}

void apply_spoke_reading(Robot& robot, const std::string& reading) {
  if (reading.empty()) return;
  if (!robot.pro3) throw InputError("--spoke-reading: robot \"" + robot.name + "\" has no SWhegPro3 wheel");
  try {
    select_spoke_reading(*robot.pro3, reading);
  } catch (const std::invalid_argument& e) {
    throw InputError("--spoke-reading: robot \"" + robot.name + "\": " + e.what());
  }
}

CLI::Option* add_spoke_reading_option(CLI::App& sub, std::string& target) {
  return sub.add_option("--spoke-reading", target,
                        "Spoke reading from the robot file's wheel_linkage/spoke_readings, e.g. pivoted_arc, centre_line "
                        "(default: the file's spoke_reading)");
}

}  // namespace wheelleg::cli
