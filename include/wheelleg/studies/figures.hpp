#pragma once
/// @file figures.hpp
/// The figures of `wheelleg reproduce`: each an SVG with the data behind it as CSV beside
/// it. Curves are plotted by gnuplot (io/gnuplot.hpp) from the CSV written here; geometric
/// drawings (outlines, the stair, climb snapshots) are the models' own arcs and segments
/// written as SVG paths. All numbers use a fixed format, so the bytes are deterministic.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/io/replay_writer.hpp"

namespace wheelleg {

struct Figure {
  std::string name;     ///< file stem: figures/<name>.svg
  std::string title;    ///< one line, for the report
  std::string caption;  ///< what is drawn and where the numbers come from
  std::string svg;
  std::vector<std::pair<std::string, std::string>> data;  ///< CSV files beside it (name -> content)
};

/// Replays shown together in the report (issue 23): a paper stair's kinematic climb beside
/// its MuJoCo run, or a wheel over its stroke. Each replay's table goes beside the report as
/// replays/<replay id>.csv.
struct ReplaySection {
  std::string id;                    ///< the section's anchor in report.html
  std::string heading;
  std::string caption;
  std::vector<io::Replay> replays;   ///< side by side
};

struct FigureSet {
  std::vector<Figure> figures;
  std::vector<ReplaySection> replays;
  std::vector<std::string> notes;  ///< figures left out, and why (e.g. the SWheg logs are absent)
};

/// Every figure and replay, from a results document of reproduce_results() (the same run) and
/// the built-in robots. The replays re-run the sim_stairs study's MuJoCo runs of the paper
/// stairs with recording on (std::runtime_error when a run's status or time differs from the
/// study's: the simulation is deterministic) and the kinematic climbs of the same flights,
/// decimated to one frame per degree of wheel angle and 25 frames per simulated second, numbers
/// to 0.001. `swheg_logs_dir`: the SWheg IMU logs folder; its J(t) figures are left
/// out with a note when the folder is absent. Throws std::runtime_error when gnuplot fails.
FigureSet make_figures(const nlohmann::json& results, const std::string& swheg_logs_dir);

/// Writes DIR/<name>.svg and each CSV atomically (creating DIR).
void write_figures(const FigureSet& set, const std::string& dir);
/// Writes DIR/<replay id>.csv of every replay atomically (creating DIR).
void write_replay_data(const FigureSet& set, const std::string& dir);

}  // namespace wheelleg
