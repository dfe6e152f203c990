#pragma once
/// @file reproduce.hpp
/// `wheelleg reproduce`: runs every built-in problem (problems/*.json) and sets each paper
/// claim beside the computed value.
#include <string>

#include <nlohmann/json.hpp>

#include "wheelleg/progress.hpp"
#include "wheelleg/studies/figures.hpp"

namespace wheelleg {

/// Runs every built-in problem and returns the results.json document:
/// {"tool", "version", "robots": [...], "studies": [...], "claims": [...], "summary": {...}}.
/// Per-study results go under "studies"[i]["result"]. Each claim carries "documented": true
/// when it fails as listed in data/paper/documented_disagreements.json (with its
/// "paper_notes_section"). "summary" counts: total, passed, failed; reproductions and
/// consistency checks apart; documented_disagreements (failing as documented),
/// unexpected_disagreements (failing, not documented; ids in "unexpected"), and
/// documented_but_passing (ids). Deterministic. `progress` is told after each problem.
nlohmann::json reproduce_results(const ProgressFn& progress = {});

/// The one-line verdict of a results document: "N claims reproduce, M disagree as documented
/// in docs/paper-notes.md (K disagree unexpectedly; C of D consistency checks pass)".
std::string reproduce_verdict_line(const nlohmann::json& results);

/// GitHub's anchor for a Markdown heading: "11. T(x) and x*" -> "11-tx-and-x".
std::string markdown_anchor(const std::string& heading);

/// The Markdown report for a results document. It opens with a short summary; with
/// `figures` it embeds each figure as `figures/<name>.svg` (relative to the report).
std::string render_report(const nlohmann::json& results, const FigureSet* figures = nullptr);

/// The same report as one self-contained HTML page: figures inlined as SVG (they need no
/// JavaScript), the replays with their inlined player (io/replay_writer.hpp), no network (a
/// Content-Security-Policy forbids every load).
std::string render_report_html(const nlohmann::json& results, const FigureSet& figures);

/// The SWheg IMU logs folder reproduce reads by default (relative to the working directory).
inline constexpr const char* kSwhegLogsDir = "../shared/data/swheg-logs";

/// Writes DIR/results.json, DIR/report.md, DIR/report.html, DIR/figures/ (each SVG with
/// its CSV) and DIR/replays/ (each replay's CSV) atomically, creating the folders. Returns the results.
/// Checks that `out_dir` can be created before computing (InputError naming it otherwise).
nlohmann::json reproduce_to(const std::string& out_dir, const std::string& swheg_logs_dir = kSwhegLogsDir,
                            const ProgressFn& progress = {});

}  // namespace wheelleg
