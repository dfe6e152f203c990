// Issue 9: bounded readers, nothing left behind, no non-finite output. Inputs the fuzzers
// found live in fuzz/corpus/<target>/ and are replayed here (FuzzCorpus.*).
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.hpp"  // fuzz/
#include "test_support.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/table_writer.hpp"

using namespace wheelleg;
namespace fs = std::filesystem;

namespace {

using test_support::input_error;
using test_support::TempDir;

std::string robot_text(const std::string& name) {
  return std::string(builtin_file_or_throw("data/robots/" + name + ".json"));
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

// ---------------------------------------------------------------- JSON reader

TEST(JsonBounds, NumbersNoDoubleHoldsAreInputErrors) {
  // nlohmann throws out_of_range (not parse_error) for 1e999: it used to escape as exit 1.
  const std::string e = input_error([] { (void)io::parse_json_text("{\"a\": 1e999}", "f.json"); });
  EXPECT_EQ(e.rfind("f.json: malformed JSON", 0), 0u) << e;
  EXPECT_NE(input_error([] { (void)io::parse_json_text("{\"a\": NaN}", "f.json"); }), "(no error)");
  EXPECT_NE(input_error([] { (void)io::parse_json_text("{\"a\": Infinity}", "f.json"); }), "(no error)");
}

TEST(JsonBounds, NestingIsBounded) {
  const std::string ok = std::string(io::kMaxJsonDepth, '[') + std::string(io::kMaxJsonDepth, ']');
  EXPECT_EQ(input_error([&] { (void)io::parse_json_text(ok, "f.json"); }), "(no error)");
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const std::string e = input_error([&] { (void)io::parse_json_text(deep, "f.json"); });
  EXPECT_NE(e.find("f.json: nesting deeper than"), std::string::npos) << e;
}

TEST(JsonBounds, InvalidUtf8IsAnInputError) {
  const std::string e = input_error([] { (void)io::parse_json_text("{\"name\": \"\xff\xfe\"}", "f.json"); });
  EXPECT_EQ(e.rfind("f.json: malformed JSON", 0), 0u) << e;
}

TEST(JsonBounds, DescribeNeverDumpsWholeContainers) {
  nlohmann::json big = nlohmann::json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  EXPECT_EQ(io::describe_json(big), "an array of 100000");
  EXPECT_EQ(io::describe_json(nlohmann::json::object()), "an object");
}

TEST(JsonBounds, ReadTextFileRefusesDevicesFoldersAndMissingFiles) {
  EXPECT_NE(input_error([] { (void)io::read_text_file("/dev/zero"); }).find("not a regular file"), std::string::npos);
  EXPECT_NE(input_error([] { (void)io::read_text_file("/"); }).find("not a regular file"), std::string::npos);
  EXPECT_NE(input_error([] { (void)io::read_text_file("/no/such/file.json"); }).find("cannot open"), std::string::npos);
}

// ---------------------------------------------------------------- robot files

TEST(RobotBounds, ObjectsAndOverflowInPlaceOfNumbersNameFileAndKey) {
  const std::string text = robot_text("swhegpro3");
  const std::string with_obj = replace_once(text, "\"body_width_mm\": ", "\"body_width_mm\": {}, \"x_body_width_mm\": ");
  std::string e = input_error([&] { (void)io::parse_robot_text(with_obj, "R.json", "R.json"); });
  EXPECT_EQ(e.rfind("R.json: /", 0), 0u) << e;
  const std::string with_inf = replace_once(text, "\"schema\"", "\"x\": 1e999, \"schema\"");
  e = input_error([&] { (void)io::parse_robot_text(with_inf, "R.json", "R.json"); });
  EXPECT_EQ(e.rfind("R.json: malformed JSON", 0), 0u) << e;
}

TEST(RobotBounds, NamesMustBePlainIdentifiers) {
  const std::string text = robot_text("swhegpro");
  for (const char* bad : {"NaN", "nan", "Infinity", "inf", "", " swheg", "a/b", "9lives"}) {
    const std::string t = replace_once(text, "\"name\": \"swhegpro\"", std::string("\"name\": \"") + bad + "\"");
    const std::string e = input_error([&] { (void)io::parse_robot_text(t, "R.json", "R.json"); });
    EXPECT_EQ(e.rfind("R.json: /name: expected a name", 0), 0u) << bad << ": " << e;
  }
  const std::string ok = replace_once(text, "\"name\": \"swhegpro\"", "\"name\": \"swhegpro-mk2_b\"");
  EXPECT_EQ(io::parse_robot_text(ok, "R.json", "R.json").name, "swhegpro-mk2_b");
}

TEST(RobotBounds, LinkageTheModelCannotAssembleNamesTheSection) {
  // r1 scaled by 100: the chain's triangles cannot close anywhere in the stroke.
  const std::string text = robot_text("swhegpro3");
  auto doc = nlohmann::json::parse(text);
  auto& r2 = doc["wheel_linkage"]["r1_mm"];
  if (r2.is_object()) r2["value"] = r2["value"].get<double>() * 100;
  else r2 = r2.get<double>() * 100;
  const std::string e = input_error([&] { (void)io::parse_robot(doc, "R.json"); });
  EXPECT_EQ(e.rfind("R.json: /wheel_linkage: geometry the wheel model cannot assemble", 0), 0u) << e;
}

// ---------------------------------------------------------------- IMU logs

TEST(AttitudeLogBounds, CommaDecimalsNonFiniteAndBadCellsNameFileAndLine) {
  const std::string head = "cost,yaw,pitch,roll\n1.0,0.1,0.02,0.03\n";
  for (const char* row : {"0,5,0,1,0,02,0,03", "1.0,0.1,NaN,0.03", "1.0,0.1,inf,0.03", "1.0,0.1,1e999,0.03",
                          "1.0,0.1, 0.02,0.03", "1.0,0.1,0x1p-3,0.03", "1.0,0.1,,0.03", "1.0,0.1,0.02"}) {
    const std::string e = input_error([&] { (void)io::parse_attitude_log(head + row + "\n", "L.csv"); });
    EXPECT_EQ(e.rfind("L.csv: line 3: ", 0), 0u) << row << ": " << e;
  }
  const auto log = io::parse_attitude_log(head + "2e-1,1.5E-2,-3e-3,4.0\r\n", "L.csv");
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(log.samples[1].pitch_rad, -3e-3);
}

// ---------------------------------------------------------------- output

TEST(OutputBounds, NonFiniteNumbersNeverBecomeNull) {
  nlohmann::json j = {{"a", 1.0}, {"b", {{"c", std::nan("")}}}};
  try {
    (void)io::dump_json(j);
    FAIL() << "dump_json wrote a NaN";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("/b/c"), std::string::npos) << e.what();
  }
  EXPECT_EQ(io::first_non_finite({{"x", {1.0, std::numeric_limits<double>::infinity()}}}), "/x/1");
  EXPECT_EQ(io::first_non_finite({{"x", nullptr}, {"y", 2.5}}), "");
}

TEST(OutputBounds, Utf8Validation) {
  EXPECT_TRUE(io::valid_utf8("plain.csv"));
  EXPECT_TRUE(io::valid_utf8("r\xc3\xa9sultat.csv"));
  EXPECT_FALSE(io::valid_utf8("\xff.csv"));
  EXPECT_FALSE(io::valid_utf8("\xc0\xaf"));           // overlong '/'
  EXPECT_FALSE(io::valid_utf8("\xed\xa0\x80"));       // surrogate
  EXPECT_FALSE(io::valid_utf8("\xe2\x82"));           // truncated
  EXPECT_NE(input_error([] { io::write_file_atomic("\xff.csv", "x"); }).find("not valid UTF-8"), std::string::npos);
}

TEST(StagedFolder, AppearsOnlyOnCommit) {
  TempDir d;
  const std::string target = (d.path / "out" / "deeper").string();
  {
    io::StagedFolder stage(target);
    io::ensure_directory(stage.path() + "/figures");
    io::write_file_atomic(stage.path() + "/figures/a.svg", "<svg/>");
    io::write_file_atomic(stage.path() + "/result.json", "{}\n");
    EXPECT_FALSE(fs::exists(target));
    // abandoned: nothing may remain
  }
  EXPECT_EQ(d.entries(), 0u);
  {
    io::StagedFolder stage(target);
    io::write_file_atomic(stage.path() + "/result.json", "{}\n");
    stage.commit();
  }
  EXPECT_TRUE(fs::is_regular_file(target + "/result.json"));
  // Into an existing folder: files are replaced one by one, other files are kept.
  std::ofstream(target + "/keep.txt") << "k";
  {
    io::StagedFolder stage(target);
    io::ensure_directory(stage.path() + "/figures");
    io::write_file_atomic(stage.path() + "/figures/a.svg", "<svg/>");
    io::write_file_atomic(stage.path() + "/result.json", "[]\n");
    stage.commit();
  }
  EXPECT_TRUE(fs::is_regular_file(target + "/keep.txt"));
  EXPECT_TRUE(fs::is_regular_file(target + "/figures/a.svg"));
  std::ifstream in(target + "/result.json");
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "[]");
  std::size_t hidden = 0;
  for (const auto& e : fs::recursive_directory_iterator(d.path))
    hidden += e.path().filename().string().rfind(".", 0) == 0 ? 1 : 0;
  EXPECT_EQ(hidden, 0u);
  // A target that is a file is refused up front.
  EXPECT_NE(input_error([&] { io::StagedFolder s2(target + "/keep.txt"); }).find("exists and is not a folder"),
            std::string::npos);
}

TEST(SignalCleanup, TermRemovesTempFilesAndStagedFolders) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    TempDir d;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      io::install_output_cleanup_handlers();
      io::AtomicFile f((d.path / "table.csv").string());
      f.stream() << "partial";
      f.stream().flush();
      io::StagedFolder stage((d.path / "out").string());
      io::ensure_directory(stage.path() + "/figures/deep");
      io::write_file_atomic(stage.path() + "/figures/deep/x.svg", "<svg/>");
      io::write_file_atomic(stage.path() + "/result.json", "{}");
      std::raise(sig);
      ::_exit(0);  // not reached: the handler re-raises with the default action
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig << ", status " << status;
    EXPECT_EQ(d.entries(), 0u) << "signal " << sig << " left files behind";
  }
}

TEST(SignalCleanup, FilesCommittedTogetherStayTogether) {
  // commit_together puts both files in place and gives the caller its signal mask back; a
  // signal raised before it (held pending by the caller) removes both temporaries, one raised
  // after it none of the files.
  for (bool before : {true, false}) {
    TempDir d;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      io::install_output_cleanup_handlers();
      io::AtomicFile a((d.path / "t.csv").string()), b((d.path / "t.csv.meta.json").string());
      a.stream() << "x\n";
      b.stream() << "{}";
      a.stream().flush();
      b.stream().flush();
      if (before) std::raise(SIGTERM);
      sigset_t m0, m1;
      ::pthread_sigmask(SIG_SETMASK, nullptr, &m0);
      io::commit_together({&a, &b});
      ::pthread_sigmask(SIG_SETMASK, nullptr, &m1);
      if (sigismember(&m0, SIGTERM) != sigismember(&m1, SIGTERM)) ::_exit(3);
      std::raise(SIGTERM);
      ::_exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
    EXPECT_EQ(d.entries(), before ? 0u : 2u);
  }
}

// ---------------------------------------------------------------- table number formatting

TEST(FormatFixed, FastPathMatchesToChars) {
  // The differential check of fuzz/fuzz_format_fixed.cpp on a fixed sweep of values.
  char buf[64], ref[80];
  for (int d = 0; d <= 9; ++d) {
    for (double v : {0.0, -0.0, 0.5, 1.5, 2.5, -2.5, 0.125, 1e-7, 123456.789, 1099511.627776, -0.0004, 7.0000005}) {
      const std::size_t n = io::format_fixed(buf, v, d);
      auto r = std::to_chars(ref, ref + sizeof ref, v, std::chars_format::fixed, d);
      std::string want(ref, r.ptr);
      if (want[0] == '-' && want.find_first_not_of("-0.") == std::string::npos) want.erase(0, 1);
      EXPECT_EQ(std::string(buf, n), want) << v << " with " << d << " decimals";
    }
  }
}

// ---------------------------------------------------------------- fuzz corpora

// Every committed fuzz input (the seeds and every crash regression) through its target's
// harness: none may crash, abort or throw anything but InputError.
TEST(FuzzCorpus, EveryCommittedInputIsHandled) {
  const std::pair<const char*, int (*)(const std::uint8_t*, std::size_t)> targets[] = {
      {"robot", &fuzz::robot},         {"problem", &fuzz::problem},
      {"rim_design", &fuzz::rim_design}, {"grid_range", &fuzz::grid_range},
      {"attitude_log", &fuzz::attitude_log}, {"format_fixed", &fuzz::format_fixed},
      {"terrain", &fuzz::terrain}};
  for (const auto& [name, run] : targets) {
    const fs::path dir = fs::path(WHEELLEG_FUZZ_CORPUS_DIR) / name;
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      const std::string bytes = ss.str();
      SCOPED_TRACE(e.path().string());
      EXPECT_EQ(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
      ++n;
    }
    EXPECT_GE(n, 1u) << name;
  }
}
