#pragma once
/// @file replays.hpp
/// The replays of `climb --html`, `simulate --html`, `export outline --html` and the report
/// (issue 23): each model's result turned into an io::Replay (io/replay_writer.hpp), which
/// knows nothing of robots. Wheels are drawn from the exact outline (models/outline.hpp) at
/// each pose, MuJoCo runs from the solids and poses the simulation recorded
/// (sim/recording.hpp).
#include <optional>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "wheelleg/io/replay_writer.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/sim/simulate.hpp"

namespace wheelleg {

struct ClimbReplayOptions {
  std::string id = "climb";
  std::string robot;                    ///< robot name, for the title
  std::optional<double> wheelbase_mm;   ///< the rear wheel and the body, as `climb --wheelbase`
  /// Playback at x1: the wheel turns at this speed (the kinematic climb is quasi-static, its
  /// clock is the wheel angle); default 2 rad/s, `simulate`'s default wheel speed.
  double wheel_speed_rad_s = 2.0;
};

/// The kinematic climb in 2-D: the stair and the hub path, the front wheel's exact outline at
/// every output step (and the rear wheel and the body with a wheelbase), the contact points
/// coloured by their phase (stick, slide, drop, riser contact: contact_phase()), and the table
/// of climb_table() (exactly the `--csv` columns and digits). Plots body pitch and J with a
/// wheelbase, else the hub height; the steady cycle shaded.
io::Replay climb_replay(const ClimbResult& climb, const ClimbReplayOptions& options);

/// The wheel over its push-rod stroke (SWhegPro3: from the closed wheel through the valid
/// extensions to fully opened) or the SWhegPro module opening into the S-leg (rod from the
/// closed to the open length), `frames` frames (at least 3), played forward and back. Starts
/// at the frame nearest `start_extension_mm` / `start_rod_mm` when given (else fully opened).
/// InputError naming --robot for a robot with neither mechanism.
io::Replay stroke_replay(const Robot& robot, std::optional<double> start_extension_mm, std::optional<double> start_rod_mm,
                         int frames = 121, const std::string& id = "stroke");

/// A MuJoCo run in 3-D from its recording (SimRequest::record): the solids, every moving
/// body posed at each 100 Hz sample, body pitch (nose up positive) and J plotted under the
/// view with the smoothness window shaded. std::logic_error without a recording.
io::Replay sim_replay(const Robot& robot, const sim::SimResult& run, const std::string& id = "simulate");

/// A replay's self-contained page, headed by its title. A replay of more than
/// io::kMaxReplayFrames frames is decimated first (every n-th frame, said on the page).
struct ReplayPage {
  std::string html;
  std::size_t frames = 0;            ///< frames on the page
  std::size_t computed_frames = 0;   ///< frames of the replay before decimation
  std::size_t stride = 1;            ///< every stride-th frame kept (1: all)
};
ReplayPage replay_page_of(const io::Replay& replay);
/// The `html` object of a command's --json: {"file", "frames", "computed_frames",
/// "frame_stride", "bytes"}.
nlohmann::json replay_page_json(const ReplayPage& page, const std::string& file);

}  // namespace wheelleg
