#include "wheelleg/studies/replays.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/outline_writer.hpp"
#include "wheelleg/models/outline.hpp"
#include "wheelleg/models/pro_rim.hpp"
#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/models/stair_geometry.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/studies/outlines.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {

using io::fixed;

io::ReplayLayer2D layer(std::string name, std::string stroke, double width_px, std::vector<io::ReplayShape2D> shapes) {
  io::ReplayLayer2D l;
  l.name = std::move(name);
  l.stroke = std::move(stroke);
  l.width_px = width_px;
  l.shapes = std::move(shapes);
  return l;
}

io::ReplayShape2D circle_shape(double r_mm) {
  io::ReplayShape2D s;
  s.arcs.push_back(planar::Arc{{0, 0}, r_mm, 0, 2 * kPi});
  return s;
}

io::ReplayShape2D arcs_only(const Outline& o) {
  io::ReplayShape2D s = io::ReplayShape2D::of(o);
  s.segments.clear();
  return s;
}
io::ReplayShape2D segments_only(const Outline& o) {
  io::ReplayShape2D s = io::ReplayShape2D::of(o);
  s.arcs.clear();
  return s;
}

/// A wheel posed from the table: (x, y) columns and the body rotation theta = theta0 - phi
/// (the wheel angle turns clockwise, counter-clockwise angles are positive).
io::ReplayLayer2D posed_wheel(std::string name, std::string stroke, const io::ReplayShape2D& shape, const char* x,
                              const char* y, const char* phi, double theta0_deg) {
  io::ReplayLayer2D l = layer(std::move(name), std::move(stroke), 2.2, {shape});
  l.x_column = x;
  l.y_column = y;
  l.angle_column = phi;
  l.angle_sign = -1;
  l.angle_offset_deg = theta0_deg;
  l.origin_dot_px = 3.5;
  return l;
}

std::string climb_subtitle(const ClimbResult& c, const ClimbReplayOptions& o) {
  std::string s = "Verdict " + c.verdict() + (c.status != "ok" ? " (" + c.reason + ")" : "") + "; extension " +
                  fixed(c.wheel.extension_mm, 3) + " mm; " + to_string(c.contact_model) + " contact model";
  if (c.contact_model == ContactModel::Friction)
    s += " (mu " + io::format_number(c.loads.mu) + "): " + std::to_string(c.riser_contacts) + " riser contacts, " +
         fixed(c.slip_mm, 1) + " mm of sliding";
  if (o.wheelbase_mm) s += "; wheelbase " + io::format_number(*o.wheelbase_mm) + " mm";
  return s + ".";
}

}  // namespace

// ---------------------------------------------------------------- the kinematic climb

// Paper, section "Wheelbase Identification": the climb the wheelbase and pitch studies rest
// on, shown as it happens (models/stair_climb.hpp; notes sections 10 and 15).
io::Replay climb_replay(const ClimbResult& c, const ClimbReplayOptions& o) {
  if (c.samples.empty()) throw std::logic_error("climb_replay: the climb has no samples");
  io::Replay r;
  r.id = o.id;
  r.table = climb_table(c, o.wheelbase_mm);
  const io::ReplayShape2D wheel = io::ReplayShape2D::of(pro3_outline(c.wheel, o.robot));
  const double theta0_deg = rad_to_deg(c.samples.front().theta_rad + c.samples.front().phi_rad);
  const double R = c.wheel.max_radius_mm;

  io::ReplayScene2D s;
  io::ReplayShape2D stair;
  for (const auto& seg : build_stair(c.stair).segs) stair.segments.push_back(seg.seg);
  s.layers.push_back(layer("stair", "#555555", 2.5, {stair}));
  if (o.wheelbase_mm) {
    s.layers.push_back(posed_wheel("rear wheel", "#8c6d31", wheel, "rear_hub_x_mm", "rear_hub_y_mm", "rear_wheel_angle_deg", theta0_deg));
    io::ReplayShape2D bar;
    bar.segments.push_back({{0, 0}, {*o.wheelbase_mm, 0}});
    io::ReplayLayer2D body = layer("body (hub to hub)", "#1f77b4", 4, {bar});
    body.x_column = "rear_hub_x_mm";
    body.y_column = "rear_hub_y_mm";
    body.angle_column = "body_pitch_deg";
    s.layers.push_back(body);
  }
  s.layers.push_back(posed_wheel("front wheel", "#222222", wheel, "hub_x_mm", "hub_y_mm", "wheel_angle_deg", theta0_deg));

  io::ReplayMarkers2D path;  // the hub's path so far, from the table's own columns
  path.name = "front hub path";
  path.x_column = "hub_x_mm";
  path.y_column = "hub_y_mm";
  path.categories = {{"path", "#aaaaaa"}};
  path.category.assign(c.samples.size(), 0);
  path.trail_px = 2;
  path.current = false;
  s.markers.push_back(path);
  io::ReplayMarkers2D m;
  m.name = "contact phase";
  m.x_column = "contact_x_mm";
  m.y_column = "contact_y_mm";
  for (ContactPhase p : {ContactPhase::Stick, ContactPhase::Slide, ContactPhase::Drop, ContactPhase::RiserContact})
    m.categories.emplace_back(to_string(p), contact_phase_colour(p));
  for (const auto& smp : c.samples) m.category.push_back(static_cast<int>(contact_phase(smp)));
  s.markers.push_back(m);

  // The view follows the front hub, centred between the hubs on the stair's slope.
  const double slope = std::atan2(c.stair.riser_mm, c.stair.tread_mm);
  const double wb = o.wheelbase_mm.value_or(0);
  s.follow_x_column = "hub_x_mm";
  s.follow_y_column = "hub_y_mm";
  s.follow_dx_mm = -0.5 * wb * std::cos(slope);
  s.follow_dy_mm = -0.5 * wb * std::sin(slope);
  s.follow_width_mm = wb * std::cos(slope) + 5 * R;
  r.scene2d = s;

  r.clock = {"wheel_angle_deg", rad_to_deg(o.wheel_speed_rad_s),
             "x1: the wheel turns at " + io::format_number(o.wheel_speed_rad_s) + " rad/s (the kinematic climb is quasi-static: "
             "its clock is the wheel angle)"};
  io::ReplayPlot p;
  if (o.wheelbase_mm) {
    p.title = "body pitch and cost J";
    p.y_label = "deg";
    p.series = {{"body_pitch_deg", "body pitch", "#1f77b4"}, {"cost_J_deg", "J", "#ff7f0e"}};
  } else {
    p.title = "front hub height";
    p.y_label = "mm";
    p.series = {{"hub_y_mm", "hub y", "#222222"}};
  }
  if (c.steady) {
    p.band = std::make_pair(rad_to_deg(c.steady_phi_start_rad), rad_to_deg(c.steady_phi_end_rad));
    p.band_label = "steady cycle";
  }
  r.plots.push_back(p);

  r.title = (o.robot.empty() ? std::string("SWhegPro3") : o.robot) + " wheel climbing " + io::format_number(c.stair.tread_mm) +
            " x " + io::format_number(c.stair.riser_mm) + " mm (kinematic, " + std::to_string(std::min(c.steps_simulated, c.stair.steps)) + " steps)";
  r.subtitle = climb_subtitle(c, o);
  r.notes = {"Stair frame: x forward, y up, mm, the origin at the foot of the first riser; the wheel angle turns clockwise "
             "when driving forward; body pitch is nose up positive. The readout shows the columns of `climb --csv`.",
             "Contact points by phase: stick (pivot or roll), slide (double slide), drop (down a riser face), riser "
             "contact (on a riser face); the trail keeps the earlier contacts."};
  if (o.wheelbase_mm)
    r.notes.push_back("The rear wheel rides the front wheel's trajectory at the wheelbase's straight-line distance; it "
                      "appears once the trajectory reaches that far back (the CSV's rear columns are empty before).");
  return r;
}

// ---------------------------------------------------------------- the stroke

namespace {

struct StrokeFrame {
  Outline outline;
  std::vector<std::optional<double>> values;
  std::string configuration;
};

io::Replay stroke_of(const std::vector<StrokeFrame>& frames, const std::vector<std::array<std::string, 3>>& columns,
                     const std::string& arcs_name, const std::string& segments_name, std::optional<double> reference_radius_mm,
                     const std::string& reference_name) {
  io::Replay r;
  std::vector<io::ReplayShape2D> arcs, segs, radius;
  for (const auto& f : frames) {
    arcs.push_back(arcs_only(f.outline));
    segs.push_back(segments_only(f.outline));
    radius.push_back(circle_shape(f.outline.max_radius_mm()));
  }
  io::ReplayScene2D s;
  if (reference_radius_mm) {
    io::ReplayLayer2D ref = layer(reference_name, "#aaaaaa", 1, {circle_shape(*reference_radius_mm)});
    ref.dash = "4 4";
    s.layers.push_back(ref);
  }
  io::ReplayLayer2D rad = layer("largest radius", "#1f77b4", 1, radius);
  rad.dash = "6 4";
  s.layers.push_back(rad);
  s.layers.push_back(layer(segments_name, "#ff7f0e", 2, segs));
  io::ReplayLayer2D a = layer(arcs_name, "#000000", 2.5, arcs);
  s.layers.push_back(a);
  io::ReplayLayer2D hub = layer("", "#000000", 1, {io::ReplayShape2D{}});  // a dot at the hub (the origin)
  hub.origin_dot_px = 3.5;
  s.layers.push_back(hub);
  r.scene2d = s;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    auto& col = r.table.add_number(columns[k][0], columns[k][1], columns[k][2], 3);
    for (const auto& f : frames) col.numbers.push_back(f.values[k]);
  }
  auto& conf = r.table.add_label("configuration", "configuration");
  for (const auto& f : frames) conf.labels.push_back(f.configuration);
  auto& rmax = r.table.add_number("max_radius_mm", "largest radius", "mm", 3);
  for (const auto& f : frames) rmax.numbers.push_back(f.outline.max_radius_mm());
  r.pingpong = true;
  return r;
}

std::size_t nearest_frame(const io::ReplayColumn& c, double v) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < c.numbers.size(); ++i)
    if (c.numbers[i] && std::fabs(*c.numbers[i] - v) < std::fabs(c.numbers[best].value_or(kPi * 1e300) - v)) best = i;
  return best;
}

}  // namespace

// Paper, "Wheel Module Control" (SWhegPro3) and "Transformation Mechanism" (SWhegPro): the
// wheel's exact outline at each push-rod position.
io::Replay stroke_replay(const Robot& robot, std::optional<double> start_extension_mm, std::optional<double> start_rod_mm,
                         int frames, const std::string& id) {
  if (frames < 3) throw std::logic_error("stroke_replay: at least 3 frames");
  std::vector<StrokeFrame> fs;
  io::Replay r;
  const double seconds = 2.5;  // the whole stroke at x1: a viewing pace, not the actuator's speed
  if (robot.pro3) {
    const Pro3Linkage& k = *robot.pro3;
    const ExtensionRange er = valid_extension_range(robot);
    const Pro3Wheel closed = make_pro3_closed_wheel(k);
    fs.push_back({pro3_outline(closed, robot.name), {closed.extension_mm, k.rod_base_length_mm + closed.extension_mm, closed.tip_radius_mm},
                  "closed (wheel mode)"});
    for (int i = 0; i + 1 < frames; ++i) {
      const double x = i + 2 == frames ? er.hi_mm : er.lo_mm + (er.hi_mm - er.lo_mm) * i / (frames - 2);
      const Pro3Wheel w = pro3_wheel_for(robot, x);
      fs.push_back({robot_outline(robot, x, std::nullopt), {x, k.rod_base_length_mm + x, w.tip_radius_mm}, "opened"});
    }
    r = stroke_of(fs, {{"extension_mm", "push-rod extension", "mm"}, {"rod_length_mm", "push-rod length", "mm"},
                       {"tip_radius_mm", "tip radius", "mm"}},
                  "spoke arcs", "links", std::nullopt, "");
    r.clock = {"extension_mm", (er.hi_mm - closed.extension_mm) / seconds,
               "x1: the whole stroke in " + io::format_number(seconds) + " s (a viewing pace, not the actuator's speed)"};
    r.title = robot.name + " wheel over its push-rod stroke";
    r.subtitle = "The closed wheel (wheel mode, extension " + fixed(closed.extension_mm, 3) + " mm), then " +
                 std::to_string(frames - 1) + " extensions from " + fixed(er.lo_mm, 3) + " to " + fixed(er.hi_mm, 3) +
                 " mm (the valid range); the exact outline at each, hub at the origin, mm.";
    r.start_frame = start_extension_mm ? nearest_frame(r.table.column("extension_mm"), *start_extension_mm) : fs.size() - 1;
  } else if (robot.pro) {
    const RimTriangle t = rim_triangle(robot);
    for (int i = 0; i < frames; ++i) {
      const double l = i + 1 == frames ? t.open_rod_mm : t.closed_rod_mm + (t.open_rod_mm - t.closed_rod_mm) * i / (frames - 1);
      const auto th = theta_trans_rad(t, l);
      fs.push_back({robot_outline(robot, std::nullopt, l), {l, th ? std::optional<double>(rad_to_deg(*th)) : std::nullopt},
                    i == 0 ? "closed (wheel mode)" : "opening"});
    }
    r = stroke_of(fs, {{"rod_mm", "push-rod length", "mm"}, {"theta_trans_deg", "rim opening theta_trans", "deg"}},
                  "half-rims", "push rods", robot.specs.rim_radius_mm, "wheel-mode circle");
    r.clock = {"rod_mm", (t.open_rod_mm - t.closed_rod_mm) / seconds,
               "x1: the whole stroke in " + io::format_number(seconds) + " s (a viewing pace, not the actuator's speed)"};
    r.title = robot.name + " module opening into the S-leg";
    r.subtitle = "Both half-rims and push rods at " + std::to_string(frames) + " rod lengths from " + fixed(t.closed_rod_mm, 3) +
                 " mm (wheel mode) to " + fixed(t.open_rod_mm, 3) + " mm (end of the stroke); hub at the origin, mm.";
    r.start_frame = start_rod_mm ? nearest_frame(r.table.column("rod_mm"), *start_rod_mm) : fs.size() - 1;
  } else {
    throw InputError("--robot: robot \"" + robot.name + "\" has neither a wheel_linkage nor a rim_transform section");
  }
  r.id = id;
  r.notes = {"Exact outline (models/outline.hpp, the outline `export outline` writes) at each frame: arcs as SVG arcs; the "
             "largest radius dashed. Played forward and back."};
  return r;
}

// ---------------------------------------------------------------- MuJoCo

namespace {

bool default_rgba(const std::array<double, 4>& c) {
  return std::fabs(c[0] - 0.5) < 1e-6 && std::fabs(c[1] - 0.5) < 1e-6 && std::fabs(c[2] - 0.5) < 1e-6 && c[3] == 1;
}

std::string colour_hex(const std::array<double, 4>& c) {
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for (int k = 0; k < 3; ++k) {
    const int v = static_cast<int>(std::lround(std::clamp(c[static_cast<std::size_t>(k)], 0.0, 1.0) * 255));
    s += digits[v / 16];
    s += digits[v % 16];
  }
  return s;
}

// Colours for MuJoCo's default grey: the static solids (stair) stone, the ground pale, the
// root bodies blue, the bodies carried by them orange. A model's own colours are kept.
constexpr std::array<double, 4> kStairRgba{{0.80, 0.77, 0.72, 1}}, kGroundRgba{{0.91, 0.92, 0.93, 1}},
    kRootRgba{{0.29, 0.47, 0.69, 1}}, kChildRgba{{0.90, 0.50, 0.13, 1}};

io::ReplayScene3D sim_scene(const sim::SimRecording& rec, io::ReplayTable& table) {
  io::ReplayScene3D s;
  s.skipped_geoms = rec.skipped_geoms;
  for (const auto& g : rec.geoms) {
    io::ReplayGeom3D o{g.type, g.size_mm, g.pos_mm, g.quat, g.rgba, g.body};
    if (default_rgba(g.rgba)) {
      if (g.body < 0) o.rgba = g.type == "plane" ? kGroundRgba : kStairRgba;
      else o.rgba = rec.body_parent[static_cast<std::size_t>(g.body)] < 0 ? kRootRgba : kChildRgba;
    }
    s.geoms.push_back(o);
  }
  std::string roots, children;
  for (std::size_t b = 0; b < rec.bodies.size(); ++b) {
    std::string& names = rec.body_parent[b] < 0 ? roots : children;
    names += (names.empty() ? "" : ", ") + rec.bodies[b];
    io::ReplayBody3D body;
    body.name = rec.bodies[b];
    // Pose columns pose_<body>_x_mm ... pose_<body>_qz: world position (mm) and quaternion.
    static const char* suffix[7] = {"_x_mm", "_y_mm", "_z_mm", "_qw", "_qx", "_qy", "_qz"};
    for (int k = 0; k < 7; ++k) {
      body.columns[static_cast<std::size_t>(k)] = "pose_" + rec.bodies[b] + suffix[k];
      auto& col = table.add_number(body.columns[static_cast<std::size_t>(k)], rec.bodies[b] + suffix[k], k < 3 ? "mm" : "",
                                   k < 3 ? 3 : 6, false);
      for (const auto& sample : rec.poses)
        col.numbers.push_back(k < 3 ? sample[b].pos_mm[static_cast<std::size_t>(k)] : sample[b].quat[static_cast<std::size_t>(k - 3)]);
    }
    s.bodies.push_back(body);
  }
  s.follow_body = s.bodies.empty() ? -1 : 0;
  if (!roots.empty()) s.legend.emplace_back(roots, colour_hex(kRootRgba));
  if (!children.empty()) s.legend.emplace_back(children, colour_hex(kChildRgba));
  s.legend.emplace_back("stair", colour_hex(kStairRgba));
  return s;
}

}  // namespace

// Paper, "Wheelbase Identification" and "Stair Climbing Experiments": the Webots runs redone in
// MuJoCo (notes section 14), shown as they ran.
io::Replay sim_replay(const Robot& robot, const sim::SimResult& run, const std::string& id) {
  if (!run.recording) throw std::logic_error("sim_replay: the run was not recorded (SimRequest::record)");
  const sim::SimRecording& rec = *run.recording;
  const std::size_t n = rec.time_s.size();
  if (n == 0 || n != run.attitude.size() || n != run.body_x_mm.size() || n != run.steps_climbed_series.size())
    throw std::logic_error("sim_replay: the recording and the attitude samples differ in number");
  io::Replay r;
  r.id = id;
  auto& t = r.table.add_number("time_s", "time", "s", 2);
  auto& bx = r.table.add_number("body_x_mm", "body x (hub-line midpoint)", "mm", 3);
  auto& bz = r.table.add_number("body_z_mm", "body z", "mm", 3);
  auto& pitch = r.table.add_number("body_pitch_deg", "body pitch (nose up +)", "deg", 3);
  auto& roll = r.table.add_number("roll_deg", "roll", "deg", 3);
  auto& yaw = r.table.add_number("yaw_deg", "yaw", "deg", 3);
  auto& cost = r.table.add_number("J_deg", "J", "deg", 3);
  auto& wheel = r.table.add_number("front_wheel_angle_deg", "first wheel angle", "deg", 3);
  auto& steps = r.table.add_number("steps_climbed", "steps climbed", "", 0);
  const std::vector<double> J = cost_series_rad(run.attitude, YawReference::Mean);
  for (std::size_t i = 0; i < n; ++i) {
    t.numbers.push_back(rec.time_s[i]);
    bx.numbers.push_back(run.body_x_mm[i]);
    bz.numbers.push_back(run.body_z_mm[i]);
    pitch.numbers.push_back(-rad_to_deg(run.attitude[i].pitch_rad));
    roll.numbers.push_back(rad_to_deg(run.attitude[i].roll_rad));
    yaw.numbers.push_back(rad_to_deg(run.attitude[i].yaw_rad));
    cost.numbers.push_back(rad_to_deg(J[i]));
    wheel.numbers.push_back(rad_to_deg(run.front_wheel_angle_rad[i]));
    steps.numbers.push_back(run.steps_climbed_series[i]);
  }
  r.scene3d = sim_scene(rec, r.table);
  r.clock = {"time_s", 1.0, "x1: real time"};
  io::ReplayPlot p;
  p.title = "body pitch and J";
  p.y_label = "deg";
  p.series = {{"body_pitch_deg", "body pitch", "#1f77b4"}, {"J_deg", "J", "#ff7f0e"}};
  if (run.window_to > run.window_from + 1) {
    p.band = std::make_pair(rec.time_s[run.window_from], rec.time_s[run.window_to - 1]);
    p.band_label = "smoothness window (every hub on the flight)";
  }
  r.plots.push_back(p);
  const sim::MjcfLayout& L = run.layout;
  r.title = robot.name + " in MuJoCo " + sim::mujoco_version_string() + ": " +
            (L.stair ? io::format_number(L.stair->tread_mm) + " x " + io::format_number(L.stair->riser_mm) + " mm, " +
                           std::to_string(L.stair->steps) + " steps"
                     : std::string("flat ground"));
  r.subtitle = "Status " + run.status + ": " + run.reason + "; " + std::to_string(run.steps_climbed) + " steps climbed in " +
               fixed(run.time_s, 2) + " s; extension " + fixed(L.extension_mm, 3) + " mm, wheelbase " +
               io::format_number(L.wheelbase_mm) + " mm, wheel speed " + io::format_number(run.speed_rad_s) + " rad/s.";
  r.notes = {"World frame: x forward (the climbing direction), y left, z up, mm. Posed from the simulated state at every "
             "100 Hz attitude sample. Drag to turn the camera, Shift-drag or right-drag to pan, the mouse wheel "
             "zooms once the replay is clicked, a double click resets.",
             "Body pitch is nose up positive (the negative of the ZYX pitch `simulate --log` writes); J = sqrt(roll^2 + "
             "pitch^2 + yaw^2) with yaw from its mean heading over the whole run (the smoothness block of `--json` "
             "takes it over the window)."};
  if (rec.skipped_geoms)
    r.notes.push_back(std::to_string(rec.skipped_geoms) + " solids of a kind the page cannot draw (meshes, height fields) are left out.");
  return r;
}

ReplayPage replay_page_of(const io::Replay& replay) {
  ReplayPage p;
  p.computed_frames = replay.frames();
  p.stride = io::stride_for(replay.frames(), io::kMaxReplayFrames);
  const io::Replay kept = io::every_nth_frame(replay, p.stride);
  p.frames = kept.frames();
  p.html = io::replay_page(kept, "wheelleg replay");
  return p;
}

nlohmann::json replay_page_json(const ReplayPage& page, const std::string& file) {
  return {{"file", file}, {"frames", page.frames}, {"computed_frames", page.computed_frames}, {"frame_stride", page.stride},
          {"bytes", page.html.size()}};
}

}  // namespace wheelleg
