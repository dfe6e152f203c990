#pragma once
/// @file reproduce.hpp
/// `wheelleg reproduce`: runs every built-in problem (problems/*.json) and sets each paper
/// claim beside the computed value.
#include <string>

#include <nlohmann/json.hpp>

#include "wheelleg/studies/figures.hpp"

namespace wheelleg {

/// Runs every built-in problem and returns the results.json document:
/// {"tool", "version", "robots": [...], "studies": [...], "claims": [...], "summary": {...}}.
/// Per-study results go under "studies"[i]["result"]. Deterministic.
nlohmann::json reproduce_results();

/// The Markdown report for a results document. It opens with a short summary; with
/// `figures` it embeds each figure as `figures/<name>.svg` (relative to the report).
std::string render_report(const nlohmann::json& results, const FigureSet* figures = nullptr);

/// The same report as one self-contained HTML page: figures inlined as SVG, no network, no
/// JavaScript.
std::string render_report_html(const nlohmann::json& results, const FigureSet& figures);

/// The SWheg IMU logs folder reproduce reads by default (relative to the working directory).
inline constexpr const char* kSwhegLogsDir = "../shared/data/swheg-logs";

/// Writes DIR/results.json, DIR/report.md, DIR/report.html and DIR/figures/ (each SVG with
/// its CSV) atomically, creating the folders. Returns the results.
nlohmann::json reproduce_to(const std::string& out_dir, const std::string& swheg_logs_dir = kSwhegLogsDir);

}  // namespace wheelleg
