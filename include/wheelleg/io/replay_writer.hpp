#pragma once
/// @file replay_writer.hpp
/// Animated replays as self-contained HTML pages (issue 23): no network, no external file,
/// everything (data, script, style) inlined. A replay does not know which robot or model made
/// it: it is a table with one row per frame (the readout, and the data the drawing is posed
/// from) plus a scene of primitives, drawn in 2-D (exact arcs and segments in SVG, arcs as
/// `A` commands) or in 3-D (boxes, capsules, spheres, cylinders, planes in WebGL).
///
/// The one home for the page template, the inlined script and style (src/io/replay/*.js,
/// *.css, embedded at build time) and the data encoding:
///   - a number column is written at its fixed `decimals` (the text the CSV prints, through
///     io::fixed), as the integer value * 10^decimals, delta coded, runs of equal deltas as
///     [count, delta]; a missing cell is null and does not change the running value. The page
///     decodes the integers exactly and prints them back as the same text, so the readout
///     shows exactly what replay_table_csv() prints (tests: Replay.*RoundTrip*).
///   - a label column is the same over the label's index in its `labels` list.
///
/// Units: 2-D scenes in mm, x forward, y up (the stair frame), angles in degrees
/// counter-clockwise; 3-D scenes in mm in a z-up world, quaternions (w, x, y, z).
/// The JSON embedded in the page is described in docs/formats.md ("Replay pages").
///
/// Failure modes: a replay whose columns, shapes or frame counts do not fit together, a
/// value whose scaled integer exceeds 2^53, or more than kMaxReplayFrames frames throws
/// std::logic_error (an internal failure: the builders make consistent replays).
#include <array>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "wheelleg/models/outline.hpp"
#include "wheelleg/models/planar.hpp"

namespace wheelleg::io {

/// Most frames one replay may hold. Builders and commands decimate to this (every n-th frame)
/// before writing, and say so in the page's notes.
inline constexpr std::size_t kMaxReplayFrames = 20000;

/// One column of a replay's table: one cell per frame.
struct ReplayColumn {
  std::string name;        ///< CSV header, unit in the name: "hub_x_mm"
  std::string label;       ///< for people: "front hub x"
  std::string unit;        ///< "mm", "deg", "s", "" (for the readout)
  int decimals = 6;        ///< fixed decimals of a number column; -1 for a label column
  bool readout = true;     ///< shown in the page's readout (hidden ones still go to the CSV)
  std::vector<std::optional<double>> numbers;  ///< number column: nullopt = empty cell
  std::vector<std::string> labels;             ///< label column: "" = empty cell
  bool is_label() const { return decimals < 0; }
  std::size_t size() const { return is_label() ? labels.size() : numbers.size(); }
};

struct ReplayTable {
  std::deque<ReplayColumn> columns;   ///< a deque: add_*() references stay valid as columns are added
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  /// Appends a number / label column and returns it for filling (the reference stays valid).
  ReplayColumn& add_number(std::string name, std::string label, std::string unit, int decimals, bool readout = true);
  ReplayColumn& add_label(std::string name, std::string label, bool readout = true);
  /// The column named `name`; std::logic_error when there is none.
  const ReplayColumn& column(const std::string& name) const;
  bool has(const std::string& name) const;
};

/// The table as RFC 4180 CSV with LF line ends: the header row, then one row per frame, each
/// number at its column's decimals (io::fixed), empty cells empty.
std::string replay_table_csv(const ReplayTable& table);

// ---------------------------------------------------------------- 2-D scenes

/// Primitives in a local frame, mm (an Outline's arcs and segments, or anything else).
struct ReplayShape2D {
  std::vector<planar::Arc> arcs;
  std::vector<planar::Segment> segments;
  static ReplayShape2D of(const Outline& outline);
  /// Largest distance of a point of the shape from its origin (exact).
  double max_radius_mm() const;
};

/// One drawn thing: a shape (the same at every frame, or one per frame), posed at each frame
/// from three columns of the table: x, y (mm) and the angle angle_offset_deg + angle_sign *
/// column (deg, counter-clockwise). No x column: drawn where it stands. A frame with an empty
/// pose cell hides the layer.
struct ReplayLayer2D {
  std::string name;              ///< legend entry
  std::string stroke = "#000000";
  double width_px = 1.5;
  std::string dash;              ///< SVG stroke-dasharray, "" = solid
  std::vector<ReplayShape2D> shapes;  ///< one shape for every frame, or exactly one per frame
  std::string x_column, y_column, angle_column;
  double angle_sign = 1, angle_offset_deg = 0;
  double origin_dot_px = 0;      ///< > 0: a dot of this radius at the pose's origin (a hub)
};

/// Points at each frame from two columns, coloured by a category per frame; with `trail`
/// every earlier frame's point stays drawn (small), the current one large. A path drawn as it
/// is travelled is a trail of one category without a current mark.
struct ReplayMarkers2D {
  std::string name;              ///< readout row, e.g. "contact phase"
  std::string x_column, y_column;
  std::vector<std::pair<std::string, std::string>> categories;  ///< (name, colour)
  std::vector<int> category;     ///< per frame: index into categories, -1 = no point
  bool trail = true;
  double trail_px = 4;           ///< diameter of a trail dot
  bool current = true;           ///< mark the current frame's point (and show its category in the readout)
};

struct ReplayScene2D {
  std::vector<ReplayLayer2D> layers;      ///< drawn in order (later on top)
  std::vector<ReplayMarkers2D> markers;   ///< drawn above the layers
  /// The "follow" view: a window `follow_width_mm` wide centred on (x, y) + (dx, dy) at each
  /// frame; without a follow column the page shows the whole scene only.
  std::string follow_x_column, follow_y_column;
  double follow_dx_mm = 0, follow_dy_mm = 0, follow_width_mm = 0;
};

// ---------------------------------------------------------------- 3-D scenes

/// A solid in a body's frame (or the world's, body = -1): "box" (size = half extents),
/// "capsule" / "cylinder" (size[0] radius, size[1] half length along local z), "sphere"
/// (size[0] radius), "ellipsoid" (semi-axes), "plane" (size[0..1] half extents, 0 = unbounded,
/// normal along local z). mm; quaternion (w, x, y, z); colour RGBA in [0, 1].
struct ReplayGeom3D {
  std::string type;
  std::array<double, 3> size_mm{};
  std::array<double, 3> pos_mm{};
  std::array<double, 4> quat{{1, 0, 0, 0}};
  std::array<double, 4> rgba{{0.6, 0.6, 0.6, 1}};
  int body = -1;
};

/// A moving body posed at each frame from seven columns: position (mm) and quaternion.
struct ReplayBody3D {
  std::string name;
  std::array<std::string, 7> columns;  ///< x, y, z, qw, qx, qy, qz
};

struct ReplayScene3D {
  std::vector<ReplayGeom3D> geoms;
  std::vector<ReplayBody3D> bodies;
  int follow_body = 0;               ///< the camera's target follows this body (-1: none)
  std::vector<std::pair<std::string, std::string>> legend;  ///< (label, colour) of the solids
  std::size_t skipped_geoms = 0;     ///< geoms of a kind the page cannot draw (meshes, height fields)
};

// ---------------------------------------------------------------- the replay

/// Playback: the clock is a non-decreasing table column; at speed x1 it advances
/// `per_second` of its units per second of playback.
struct ReplayClock {
  std::string column;
  double per_second = 1;
  std::string note;                  ///< what x1 means, for the page
};

/// A plot under the view: series over the clock column, a cursor at the current frame, and
/// an optional shaded band of the clock (e.g. the smoothness window).
struct ReplayPlot {
  std::string title;
  std::string y_label;
  struct Series {
    std::string column, label, colour;
  };
  std::vector<Series> series;
  std::optional<std::pair<double, double>> band;
  std::string band_label;
};

struct Replay {
  std::string id;                    ///< element id: letters, digits, '-', '_'
  std::string title, subtitle;
  std::vector<std::string> notes;    ///< shown under the replay (decimation, conventions)
  ReplayTable table;
  ReplayClock clock;
  bool pingpong = false;             ///< playback runs forward and back (a stroke), else once
  std::size_t start_frame = 0;
  std::vector<ReplayPlot> plots;
  std::optional<ReplayScene2D> scene2d;
  std::optional<ReplayScene3D> scene3d;
  std::size_t frames() const { return table.rows(); }
};

/// Checks that the replay fits together (one scene, every referenced column present, shapes
/// and categories one per frame, frames within kMaxReplayFrames, a non-decreasing clock);
/// std::logic_error naming what does not.
void validate_replay(const Replay& r);

/// Every `stride`-th frame (0, stride, 2 stride, ..., and always the last), table rows,
/// per-frame shapes and marker categories alike; a note says so. stride 1 returns a copy.
Replay every_nth_frame(const Replay& r, std::size_t stride);
/// The table's number columns at no more than `max_decimals` decimals (rounded as io::fixed
/// prints), for a smaller page and CSV; a note says so.
Replay with_at_most_decimals(const Replay& r, int max_decimals);
/// The smallest stride that leaves at most `max_frames` frames.
std::size_t stride_for(std::size_t frames, std::size_t max_frames);

/// The `<script>` and `<style>` a page needs once for the replays it holds, and the
/// Content-Security-Policy `<meta>` that forbids every load (default-src 'none').
std::string replay_assets(bool two_d, bool three_d);
std::string replay_csp_meta();

/// One replay as an element: static title, subtitle and notes, the data as JSON in a
/// `<script type="application/json">`, a noscript line. Needs replay_assets() on the page.
std::string replay_element(const Replay& r);

/// A self-contained page holding one replay. `heading` is the page's <h1> (its <title> is
/// "heading: replay title").
std::string replay_page(const Replay& r, const std::string& heading);

/// Text for HTML: & < > and " escaped (the one escape of the replay pages and the report).
std::string html_escape(const std::string& s);

/// The data object embedded by replay_element() (for tests and tools).
std::string replay_data_json(const Replay& r);

}  // namespace wheelleg::io
