// Issue 24: bounded before work. Output targets of every kind (written atomically, written
// directly, refused), the physical lower bounds that keep denormal inputs out, and problem
// files checked in full before any study starts. The CLI side of the same rules is in the
// bad-input suite (tests/badinput/run.py, classes "denormal", "late", "output", "issue24").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_support.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/table_writer.hpp"
#include "wheelleg/models/leg_clock.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/sim/simulate.hpp"
#include "wheelleg/studies/study.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;
namespace fs = std::filesystem;

namespace {

using test_support::input_error;
using test_support::TempDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// ---- output targets --------------------------------------------------------------------

TEST(OutputTarget, RegularAndNewFilesAreReplacedAtomically) {
  TempDir d;
  EXPECT_EQ(io::check_output_file(d.at("new.csv")).kind, io::OutputKind::Replace);
  std::ofstream(d.at("old.csv")) << "old";
  EXPECT_EQ(io::check_output_file(d.at("old.csv")).kind, io::OutputKind::Replace);
  io::write_file_atomic(d.at("old.csv"), "new");
  EXPECT_EQ(slurp(d.at("old.csv")), "new");
}

TEST(OutputTarget, RefusedTargetsNameThePathAndSayWhy) {
  TempDir d;
  EXPECT_TRUE(contains(input_error([&] { (void)io::check_output_file(d.path.string()); }), "is a folder"));
  EXPECT_TRUE(contains(input_error([&] { (void)io::check_output_file(d.at("no/x.csv")); }), "does not exist"));
  std::ofstream(d.at("file")) << "x";
  EXPECT_TRUE(contains(input_error([&] { (void)io::check_output_file(d.at("file/x.csv")); }), "is not a folder"));
  fs::create_symlink(d.at("nowhere/x.csv"), d.at("dangling.csv"));
  EXPECT_TRUE(contains(input_error([&] { (void)io::check_output_file(d.at("dangling.csv")); }), "symbolic link"));
  EXPECT_TRUE(contains(input_error([] { (void)io::check_output_file(""); }), "empty name"));
  // Nothing was created by any check.
  EXPECT_FALSE(fs::exists(d.at("no")));
}

TEST(OutputTarget, BlockDevicesAreNeverWritten) {
  // Only the check runs here: a regression cannot reach a disk.
  for (const auto& e : fs::directory_iterator("/dev")) {
    std::error_code ec;
    if (!fs::is_block_file(e.status(ec))) continue;
    EXPECT_TRUE(contains(input_error([&] { (void)io::check_output_file(e.path().string()); }), "block device"))
        << e.path();
    return;
  }
  GTEST_SKIP() << "no block device under /dev";
}

TEST(OutputTarget, DevNullAndFifosAreWrittenDirectly) {
  EXPECT_EQ(io::check_output_file("/dev/null").kind, io::OutputKind::Direct);
  io::write_file_atomic("/dev/null", "discarded");
  TempDir d;
  const std::string fifo = d.at("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(io::check_output_file(fifo).kind, io::OutputKind::Direct);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  io::write_file_atomic(fifo, "through the pipe\n");
  reader.join();
  EXPECT_EQ(got, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo));  // still the FIFO, not replaced by a file
  // No temporary sibling was ever made beside a device or FIFO.
  for (const auto& e : fs::directory_iterator(d.path)) EXPECT_EQ(e.path().filename(), "pipe");
}

TEST(OutputTarget, DevStdoutIsThisProcessStdout) {
  // However stdout is connected (a pipe, a file, a terminal), /dev/stdout is that file.
  struct stat st {};
  if (::fstat(1, &st) != 0) GTEST_SKIP() << "stdout is closed";
  EXPECT_EQ(io::check_output_file("/dev/stdout").kind, io::OutputKind::Stdout);
}

TEST(OutputTarget, SymbolicLinksAreFollowedAndKept) {
  TempDir d;
  fs::create_directory(d.at("real"));
  std::ofstream(d.at("real/table.csv")) << "old";
  fs::create_symlink(d.at("real/table.csv"), d.at("link.csv"));
  const io::OutputTarget t = io::check_output_file(d.at("link.csv"));
  EXPECT_EQ(t.kind, io::OutputKind::Replace);
  EXPECT_EQ(fs::path(t.path), fs::canonical(d.at("real/table.csv")));
  io::write_file_atomic(d.at("link.csv"), "new");
  EXPECT_TRUE(fs::is_symlink(d.at("link.csv")));
  EXPECT_EQ(slurp(d.at("real/table.csv")), "new");
}

TEST(OutputTarget, TableSidecarIsCheckedWithTheTable) {
  TempDir d;
  fs::create_directory(d.at("t.csv.meta.json"));
  EXPECT_TRUE(contains(input_error([&] { io::check_table_output(d.at("t.csv"), io::TableFormat::Csv); }), "t.csv.meta.json"));
  // Other formats have no sidecar; a FIFO or /dev/null gets none either.
  io::check_table_output(d.at("t.csv"), io::TableFormat::Json);
  io::check_table_output("/dev/null", io::TableFormat::Csv);
}

TEST(OutputTarget, FolderOutputsRefuseDevicesAndSayHowToDiscard) {
  const std::string why = input_error([] { io::StagedFolder::check_target("/dev/null"); });
  EXPECT_TRUE(contains(why, "not a folder")) << why;
  EXPECT_TRUE(contains(why, "mktemp -d")) << why;
}

// ---- physical lower bounds -----------------------------------------------------------

TEST(PhysicalBounds, StairsOfProblemFilesFollowTheCommandBounds) {
  const nlohmann::json doc = {{"ok", 300}, {"small", 5}, {"huge", 1e308}, {"denormal", 5e-324}};
  const io::JsonNode n(doc, "P.json");
  EXPECT_EQ(problem_stair_tread(n.at("ok")), 300);
  for (const char* key : {"small", "huge", "denormal"}) {
    EXPECT_TRUE(contains(input_error([&] { (void)problem_stair_tread(n.at(key)); }), std::string("P.json: /") + key)) << key;
    EXPECT_TRUE(contains(input_error([&] { (void)problem_stair_riser(n.at(key)); }), "spoke")) << key;
  }
  EXPECT_EQ(kMinStairTread_mm, 10);
  EXPECT_EQ(kMinStairRiser_mm, 10);
}

TEST(PhysicalBounds, StairListsHaveUniqueIds) {
  const nlohmann::json doc = nlohmann::json::parse(
      R"([{"id": "A", "tread_mm": 300, "riser_mm": 150}, {"id": "A", "tread_mm": 260, "riser_mm": 165}])");
  const std::string why = input_error([&] { (void)parse_problem_stairs(io::JsonNode(doc, "P.json", "/parameters/stairs")); });
  EXPECT_TRUE(contains(why, "P.json: /parameters/stairs/1/id")) << why;
}

TEST(PhysicalBounds, LegPhasesLastOneControlPeriod) {
  LegClock c{LegMode::SWheg, 1.0, 0.5, deg_to_rad(-30.0), deg_to_rad(30.0)};
  EXPECT_EQ(leg_clock_problem(c), nullptr);
  c.stance_s = 1e-320;  // a denormal stance: the stance speed would be infinite
  ASSERT_NE(leg_clock_problem(c), nullptr);
  EXPECT_EQ(std::string(leg_clock_problem(c)).rfind("stance time", 0), 0u);
  c.stance_s = 1.0 - 1e-6;  // a flight of a microsecond
  ASSERT_NE(leg_clock_problem(c), nullptr);
  EXPECT_EQ(std::string(leg_clock_problem(c)).rfind("flight time", 0), 0u);
  c.stance_s = kMinLegPhase_s;
  EXPECT_EQ(leg_clock_problem(c), nullptr);
}

TEST(PhysicalBounds, AttitudeCellsAreAnglesAndCostsAreSumsOfSquares) {
  auto log = [](const std::string& row) { return "cost,yaw,pitch,roll\n1.0,0.1,0.02,0.03\n" + row + "\n"; };
  const struct {
    const char* row;
    const char* column;
  } bad[] = {{"1.0,1e308,0.02,0.03", "yaw"}, {"1.0,0.1,1e308,0.03", "pitch"}, {"1.0,0.1,0.02,-1e308", "roll"},
             {"1e308,0.1,0.02,0.03", "cost"}, {"-1,0.1,0.02,0.03", "cost"}, {"1.0,0.1,7,0.03", "pitch"}};
  for (const auto& b : bad) {
    const std::string why = input_error([&] { (void)io::parse_attitude_log(log(b.row), "L.csv"); });
    EXPECT_TRUE(contains(why, std::string("L.csv: line 3: column '") + b.column + "'")) << b.row << ": " << why;
  }
  // The bounds hold every real log's range with a wide margin: one turn for pitch and roll.
  EXPECT_NO_THROW((void)io::parse_attitude_log(log("1.0,-3.1,1.5,3.1"), "L.csv"));
  EXPECT_NEAR(io::kMaxTiltAngle_rad, 2 * kPi, 1e-15);
}

TEST(PhysicalBounds, SlowestSimulatedWheelSpeedIsTheStallRules) {
  const Robot r = io::load_robot("swhegpro3");
  // 20 mm per 3 s at the 220 mm maximum radius.
  EXPECT_NEAR(sim::min_wheel_speed_rad_s(r), 20.0 / (3.0 * 220.0), 1e-12);
  sim::SimRequest q;
  q.stair = {300, 160, 1};
  q.speed_rad_s = 0.5 * sim::min_wheel_speed_rad_s(r);
  EXPECT_TRUE(contains(input_error([&] { (void)sim::simulate(r, q); }), "--speed")) ;
  q.speed_rad_s.reset();
  q.duration_s = 5e-324;
  EXPECT_TRUE(contains(input_error([&] { (void)sim::simulate(r, q); }), "--duration"));
}

// ---- problem files: every key before the study --------------------------------------

namespace {
double cpu_seconds() {
  rusage u {};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

// The last key each built-in problem lists, broken: the study must not start. The CLI-level
// version (every key, CPU of the child process) is the bad-input suite's class "late".
TEST(ProblemBounds, TheLastKeyOfEveryBuiltinProblemFailsBeforeTheStudy) {
  std::size_t broken = 0;
  for (const auto& path : builtin_files_under("problems/")) {
    nlohmann::json doc = io::parse_json_text(builtin_file_or_throw(path), path);
    nlohmann::json* node = &doc["parameters"];
    std::string pointer = "/parameters";
    // Down the last member of each object and the last element of each array, to a value.
    while ((node->is_object() && !node->empty() && !node->contains("assumption")) || (node->is_array() && !node->empty())) {
      if (node->is_object()) {
        const std::string key = (--node->end()).key();
        pointer += "/" + key;
        node = &(*node)[key];
      } else {
        pointer += "/" + std::to_string(node->size() - 1);
        node = &node->back();
      }
    }
    if (pointer == "/parameters") continue;  // a study without parameters
    ++broken;
    *node = node->is_string() ? nlohmann::json(12345) : nlohmann::json("x");
    const double t0 = cpu_seconds();
    const std::string why = input_error([&] { (void)run_problem(doc, path, "", ""); });
    const double cpu = cpu_seconds() - t0;
    EXPECT_TRUE(contains(why, path + ": " + pointer)) << why;
    // Generous even under the sanitizers: a study that started would take seconds.
    EXPECT_LT(cpu, 1.0) << path << " " << pointer;
  }
  EXPECT_GE(broken, 14u);  // every built-in problem but max_load, which has no parameters
}
