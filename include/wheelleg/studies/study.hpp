#pragma once
/// @file study.hpp
/// A study is one computation described by a problem file (problems/*.json):
///
///   {"schema": "wheelleg.problem/1", "study": "<type>", "description": "...",
///    "robot": "<builtin name or path relative to the problem file>",   (optional)
///    "compare_with_paper": true,                                        (optional, default false)
///    "parameters": { ...study-specific... }}
///
/// Paper verdicts (claims) are kept only when the file asks for them with
/// "compare_with_paper": true AND its study, robot and parameters equal those of a built-in
/// paper problem: the paper's numbers belong to the paper's inputs. A user's copy with another
/// stair gets its results and no verdicts (StudyOutput::paper_comparison says why).
///
/// `wheelleg run FILE` runs one; `wheelleg reproduce` runs every built-in problem and
/// collects the claims. To add a study: write its runner, add it to study_registry()
/// (src/studies/registry.cpp), and add its problem file to problems/ and CMakeLists.txt.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/io/json_reader.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/studies/claims.hpp"

namespace wheelleg {

struct StudyContext {
  std::string problem_file;        ///< label for messages
  std::optional<Robot> robot;      ///< loaded from the problem's "robot", if given
  std::string out_dir;             ///< where the study may write extra files ("" = none)
};

struct StudyOutput {
  nlohmann::json result = nlohmann::json::object();  ///< the study's computed result
  std::vector<Claim> claims;                         ///< paper comparisons, may be empty
  std::vector<std::string> files_written;            ///< extra files, relative to out_dir
  bool compared_with_paper = false;                  ///< claims kept (see run_problem)
  std::string paper_comparison;                      ///< why claims were kept or dropped
};

/// One built-in problem (problems/*.json embedded in the library).
struct BuiltinProblem {
  std::string name;         ///< "swhegpro_energy": `wheelleg run NAME` from any directory
  std::string study;        ///< study type
  std::string robot;        ///< built-in robot name, "" when the study picks its default
  bool compare_with_paper = false;
  std::string description;
};
/// Every built-in problem, sorted by name.
std::vector<BuiltinProblem> builtin_problems();
/// The name of the built-in paper problem whose study, robot and parameters equal `doc`'s,
/// or "" when there is none.
std::string paper_problem_like(const nlohmann::json& doc);

/// A runner validates its "parameters" node (InputError with the JSON path on bad input)
/// and computes. It must be deterministic. Bounded before work: a runner reads and checks
/// EVERY key of its parameters (types, ranges, stair sizes, the ids one key names in another,
/// the counts of work they ask for) before its first computation, so a malformed key anywhere
/// fails in milliseconds, not after minutes of climbs or simulations; the bad-input suite
/// mutates every key of every built-in problem and bounds the CPU time of the failure.
using StudyRunner = StudyOutput (*)(const io::JsonNode& parameters, const StudyContext& ctx);

struct StudyInfo {
  const char* type;        ///< value of "study" in a problem file
  const char* summary;
  StudyRunner run;
};

/// Every study type the tool knows.
const std::vector<StudyInfo>& study_registry();

/// Runs a parsed problem document (claims filtered as described at the top). `file` labels errors; relative robot paths resolve
/// against `base_dir`.
StudyOutput run_problem(const nlohmann::json& doc, const std::string& file,
                        const std::string& base_dir, const std::string& out_dir);

/// Loads and runs a problem file from disk, or a built-in problem by name
/// ("stair_taxonomy" = problems/stair_taxonomy.json) when no such file exists.
StudyOutput run_problem_file(const std::string& path_or_name, const std::string& out_dir);

/// Most entries one list of a problem file may hold (stairs, runs, commands; a stair may cost
/// climbs of a second each).
inline constexpr std::size_t kMaxProblemListEntries = 1000;

/// A stair size of a problem file, mm: a tread in [kMinStairTread_mm, kMaxStairTread_mm] or a
/// riser in [kMinStairRiser_mm, kMaxStairRiser_mm] (models/stair.hpp, with the reason in the
/// message); anything else fails on `n`.
double problem_stair_tread(const io::JsonNode& n);
double problem_stair_riser(const io::JsonNode& n);

/// One stair of a problem file's list.
struct ProblemStair {
  std::string id;
  double tread_mm = 0, riser_mm = 0;
};
/// A list of {"id", "tread_mm", "riser_mm"} objects: at most kMaxProblemListEntries, sizes through
/// problem_stair_tread/riser, ids unique (a repeated id fails on its "id").
std::vector<ProblemStair> parse_problem_stairs(const io::JsonNode& list);

/// Robot for a study: ctx.robot, or the built-in `default_name` when the problem names none.
Robot study_robot(const StudyContext& ctx, const std::string& default_name);

}  // namespace wheelleg
