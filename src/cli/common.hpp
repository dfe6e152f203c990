#pragma once
// Shared CLI plumbing: option helpers, validators and output. Subcommands live in
// cmd_*.cpp, one file each, with an options struct, a setup function and a run function
// that only calls the library (the CLI11 subcom_in_files pattern).
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "wheelleg/robot.hpp"

namespace wheelleg::cli {

/// A finite number > 0.
extern const CLI::Validator kPositiveFinite;
/// A length in mm: finite, 0 < v <= kMaxLength_mm (1e5 mm).
extern const CLI::Validator kLengthMm;
/// A finite number.
extern const CLI::Validator kFinite;
/// A Coulomb friction coefficient: finite, 0 < mu <= 10.
extern const CLI::Validator kFrictionCoefficient;
/// Largest tread `plan` takes, mm: longer "stairs" are flat ground, and the wheelbase sweep
/// over one stair period would grow without bound.
inline constexpr double kMaxStairTread_mm = 2000;
/// A stair tread: finite, 0 < v <= kMaxStairTread_mm.
extern const CLI::Validator kStairTreadMm;

/// Adds `--robot NAME|FILE` with a default of `default_robot`.
CLI::Option* add_robot_option(CLI::App& sub, std::string& target, const std::string& default_robot);
/// Adds `--json`.
CLI::Option* add_json_flag(CLI::App& sub, bool& target);

/// Loads the robot named by --robot (errors name the flag).
Robot load_robot_option(const std::string& value);
/// Switches a SWhegPro3 robot to another spoke reading named in its robot file
/// (`--spoke-reading`); "" keeps the file's. InputError naming the flag for an unknown name.
void apply_spoke_reading(Robot& robot, const std::string& reading);
/// Adds `--spoke-reading NAME`.
CLI::Option* add_spoke_reading_option(CLI::App& sub, std::string& target);

/// Prints exactly one JSON object followed by a newline on stdout.
void print_json(const nlohmann::json& j);

/// The command line as typed, for provenance (set by main).
void set_command_line(int argc, char** argv);
const std::string& command_line();

/// A LO:HI:STEP range given to a flag; bad text, LO > HI or STEP <= 0 throw InputError naming `flag`.
struct GridRange {
  double lo = 0, hi = 0, step = 0;
  std::size_t count = 0;   ///< floor((hi - lo) / step + 1e-9) + 1 points, from lo
  double at(std::size_t i) const { return lo + step * static_cast<double>(i); }
};
GridRange parse_grid_range(const std::string& flag, const std::string& text);

// Subcommand setup functions, one per cmd_*.cpp.
void setup_stair(CLI::App& app);
void setup_specific_resistance(CLI::App& app);
void setup_max_load(CLI::App& app);
void setup_drive(CLI::App& app);
void setup_run(CLI::App& app);
void setup_reproduce(CLI::App& app);
void setup_smoothness(CLI::App& app);
void setup_gait(CLI::App& app);
void setup_wheelbase(CLI::App& app);
void setup_climb(CLI::App& app);
void setup_rod_length(CLI::App& app);
void setup_rod_table(CLI::App& app);
void setup_plan(CLI::App& app);
void setup_rim_angle(CLI::App& app);
void setup_rim(CLI::App& app);
void setup_export(CLI::App& app);
/// `export outline`, added under the `export` subcommand (cmd_export_outline.cpp).
void setup_export_outline(CLI::App& export_app);
void setup_simulate(CLI::App& app);

}  // namespace wheelleg::cli
