#pragma once
// Shared CLI plumbing: option helpers, validators and output. Subcommands live in
// cmd_*.cpp, one file each, with an options struct, a setup function and a run function
// that only calls the library (the CLI11 subcom_in_files pattern).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "wheelleg/models/stair.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg::cli {

/// A finite number > 0.
extern const CLI::Validator kPositiveFinite;
/// A length in mm: finite, 0 < v <= kMaxLength_mm (1e5 mm).
extern const CLI::Validator kLengthMm;
/// A finite number.
extern const CLI::Validator kFinite;
/// A Coulomb friction coefficient: finite, 0.01 <= mu <= 10 (the robot file's contact bounds).
extern const CLI::Validator kFrictionCoefficient;
/// A stair tread: finite, in [kMinStairTread_mm, kMaxStairTread_mm] (models/stair.hpp states
/// why). Every option checked with a stair validator gets the reason in its --help
/// (annotate_help), and a value below the minimum gets it in the error.
extern const CLI::Validator kStairTreadMm;
/// A stair riser: finite, in [kMinStairRiser_mm, kMaxStairRiser_mm].
extern const CLI::Validator kStairRiserMm;
/// A stair size validator in [lo, hi] mm (what: "a stair tread"), named kStairSizeValidator.
CLI::Validator stair_size_in(const std::string& what, double lo, double hi);
inline constexpr const char* kStairSizeValidator = "stair size";
/// A wheelbase: finite, 0 < v <= kMaxWheelbase_mm (3 m: several body lengths of either robot).
inline constexpr double kMaxWheelbase_mm = 3000;
extern const CLI::Validator kWheelbaseMm;
/// A number in (lo, hi] (or [lo, hi] when `lo_closed`), in `unit`: "expected <what> in (lo, hi]
/// unit, got X". The help shows the range. `why_low`, when given, is added to the message of a
/// value below lo: the physical reason for the lower bound.
CLI::Validator number_in(const std::string& what, double lo, double hi, const std::string& unit, bool lo_closed = false,
                         const std::string& why_low = "");
/// 0, or a number of magnitude in [min_magnitude, max_magnitude]: for a flag a result divides by
/// where 0 has its own meaning (a yaw rate of 0 drives straight). `why_small` says why a
/// magnitude below min_magnitude is refused.
CLI::Validator zero_or_magnitude_in(const std::string& what, double min_magnitude, double max_magnitude,
                                    const std::string& unit, const std::string& why_small);
/// A whole number in [lo, hi]; the help shows the range.
CLI::Validator whole_number_in(long lo, long hi);
/// One of `choices`; the help lists them ({a,b,c}).
CLI::Validator one_of(const std::vector<std::string>& choices);

// ---- limits of the loops a command line can ask for (docs/formats.md, "Limits") --------
/// Wheelbase sweep points (wheelbase --min/--max/--step).
inline constexpr std::size_t kMaxSweepPoints = 20000;
/// Cells of a rod-table grid (tread points x riser points) without climb verdicts.
inline constexpr std::size_t kMaxRodTableCells = 100000000;
/// Rows of a rim-angle table.
inline constexpr std::size_t kMaxRimTableRows = 100000;
/// Samples of a gait table (one period at --rate-hz).
inline constexpr std::size_t kMaxGaitSamples = 1000000;
/// Stair steps of one climb (climb/wheelbase --steps).
inline constexpr long kMaxClimbSteps = 1000;

// ---- text output ------------------------------------------------------------------------
/// Text output rounds lengths to 0.001 mm and angles to 0.01 deg (what the models support);
/// `wheelleg --full-precision ...` prints every digit. --json always keeps full precision.
void set_full_precision(bool full);
/// A length for text output, mm: "46.862".
std::string text_mm(double v_mm);
/// An angle for text output, deg: "12.35".
std::string text_deg(double v_deg);
/// Any other number for text output: 4 significant digits ("0.6237").
std::string text_number(double v);
/// A JSON value for text output: numbers through text_number, the rest as JSON.
std::string text_json(const nlohmann::json& v);

/// The closest of `candidates` to `given` (prefix or small edit distance), or "".
std::string closest_name(const std::string& given, const std::vector<std::string>& candidates);
/// Checks the words of the command line against `app` before CLI11 parses them: unknown
/// subcommands and options (with the closest valid name), a flag given twice, a missing
/// value, `--flag=` with nothing after it, values with a leading or trailing space.
/// Throws InputError naming the subcommand or flag.
void check_command_line(const CLI::App& app, int argc, char** argv);
/// A message naming the flag and what was expected, for a CLI11 error that
/// check_command_line let through.
std::string explain_parse_error(const CLI::App& app, const CLI::ParseError& e);

/// Adds `--robot NAME|FILE` with a default of `default_robot`.
CLI::Option* add_robot_option(CLI::App& sub, std::string& target, const std::string& default_robot);
/// Adds `--extension MM` (SWhegPro3 push-rod extension); the help states the valid range.
CLI::Option* add_extension_option(CLI::App& sub, std::optional<double>& target);
/// The valid push-rod extension range of `robot`, "[lo, hi] mm": the one fact that rod-length,
/// climb, wheelbase, their --help and the extension checks all show.
std::string extension_range_text(const Robot& robot);
/// "Valid extension (built-in swhegpro3): [lo, hi] mm ..." for --help footers.
std::string extension_range_note();
/// Adds `--contact friction|rigid`.
CLI::Option* add_contact_option(CLI::App& sub, std::string& target, const std::string& what);
/// Adds `--format csv|json|c-header|ros2-yaml` (table formats); the help lists the choices.
CLI::Option* add_table_format_option(CLI::App& sub, std::string& target);
/// Adds `--json`.
CLI::Option* add_json_flag(CLI::App& sub, bool& target);

// ---- outputs: every target checked while the command line is parsed, before any work ------
/// An output file (io::check_output_file): a new or regular file is written atomically, a FIFO
/// or character device (/dev/null) directly, /dev/stdout through stdout; a folder, a disk, a
/// socket or a missing folder is refused while parsing. Help type OUTPUT_FILE.
extern const CLI::Validator kOutputFile;
/// An output folder (io::StagedFolder::check_target). Help type OUTPUT_FOLDER.
extern const CLI::Validator kOutputFolder;
/// Adds an output-file option `name` ("--csv", "-o,--output") checked with kOutputFile; the
/// help adds how the file is written. Every flag that names a file to write is added this way
/// (the bad-input suite finds output flags by their OUTPUT_FILE type).
CLI::Option* add_output_file_option(CLI::App& sub, const std::string& name, std::string& target,
                                    const std::string& description);
/// The same for a folder to write into ("--out"), checked with kOutputFolder.
CLI::Option* add_output_folder_option(CLI::App& sub, const std::string& name, std::string& target,
                                      const std::string& description);

/// Called by main once every subcommand is set up: adds the reasons for shared bounds to the
/// help of every option that has them (the stair minimum), so a new option inherits them.
void annotate_help(CLI::App& app);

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

/// A LO:HI:STEP range given to a flag. Throws InputError naming `flag` for bad text (spaces
/// included), LO > HI, STEP <= 0, more than `max_points` points, and a range whose points do
/// not land on HI: then the message offers the nearest ranges that do.
struct GridRange {
  double lo = 0, hi = 0, step = 0;
  std::size_t count = 0;   ///< (hi - lo) / step + 1 points, from lo; the last is hi
  double at(std::size_t i) const { return i + 1 == count ? hi : lo + step * static_cast<double>(i); }
};
GridRange parse_grid_range(const std::string& flag, const std::string& text, std::size_t max_points);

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
void setup_problems(CLI::App& app);

}  // namespace wheelleg::cli
