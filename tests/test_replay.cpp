// Replays (issue 23): the data encoding, the climb / stroke / MuJoCo builders and the page.
// The browser side (the page decodes and shows the same numbers) is tests/browser/replay.sh.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "wheelleg/io/outline_writer.hpp"
#include "wheelleg/io/replay_writer.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/outline.hpp"
#include "wheelleg/models/pro_rim.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/studies/outlines.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/studies/replays.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

using wheelleg::test_support::pro3_robot;
namespace {

ClimbResult short_climb(double tread, double riser, int steps) {
  const Pro3Wheel wheel = pro3_wheel_for(pro3_robot(), std::nullopt);
  StairProfile st;
  st.tread_mm = tread;
  st.riser_mm = riser;
  st.steps = steps;
  return simulate_climb(wheel, st, pro3_climb_options(pro3_robot(), tread, riser, ContactModel::Friction, std::nullopt, false));
}

/// The data object of the (first) replay on a page, as the page's script reads it.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" class=\"wl-data\">";
  const auto a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const auto b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

/// An independent decoder of the delta coding (the page's is replay_core.js: WL.decode).
std::vector<std::optional<std::int64_t>> decode(const nlohmann::json& d) {
  std::vector<std::optional<std::int64_t>> out;
  std::int64_t v = 0;
  for (const auto& e : d) {
    if (e.is_null()) {
      out.emplace_back();
    } else if (e.is_number_integer()) {
      v += e.get<std::int64_t>();
      out.emplace_back(v);
    } else {
      for (std::int64_t k = 0; k < e.at(0).get<std::int64_t>(); ++k) out.emplace_back(v += e.at(1).get<std::int64_t>());
    }
  }
  return out;
}

/// The text of a decoded cell at `decimals` (what the page prints; replay_core.js: WL.text).
std::string text_of(std::int64_t q, int decimals) {
  std::string s = std::to_string(q < 0 ? -q : q);
  if (decimals > 0) {
    while (static_cast<int>(s.size()) <= decimals) s = "0" + s;
    s.insert(s.size() - static_cast<std::size_t>(decimals), ".");
  }
  return (q < 0 ? "-" : "") + s;
}

/// The page's table back as CSV text, from its JSON alone.
std::string csv_from_page(const nlohmann::json& data) {
  const auto& cols = data.at("table").at("columns");
  const std::size_t rows = data.at("table").at("rows").get<std::size_t>();
  std::vector<std::vector<std::optional<std::int64_t>>> cells;
  std::string out;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    out += (k ? "," : "") + cols[k].at("name").get<std::string>();
    cells.push_back(decode(cols[k].at("d")));
    EXPECT_EQ(cells.back().size(), rows) << cols[k].at("name");
  }
  out += "\n";
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (k) out += ',';
      const auto& q = cells[k][i];
      if (!q) continue;
      if (cols[k].contains("labels")) out += cols[k].at("labels").at(static_cast<std::size_t>(*q)).get<std::string>();
      else out += text_of(*q, cols[k].at("decimals").get<int>());
    }
    out += "\n";
  }
  return out;
}

planar::Vec2 posed(planar::Vec2 local, double x, double y, double deg) {
  return planar::Vec2{x, y} + planar::rotate(local, deg_to_rad(deg));
}

/// How far the model's world wheel is from the shape posed at (x, y, deg): for every arc of
/// the model the nearest posed arc (centre, radius, both ends), for every link its nearest
/// posed segment (both ends). The outline may hold more parts than these; each of these must
/// be drawn.
double mismatch(const io::ReplayShape2D& shape, const WorldWheel& w, double x, double y, double deg) {
  double worst = 0;
  for (const auto& a : w.arcs) {
    double best = INFINITY;
    for (const auto& b : shape.arcs) {
      const planar::Vec2 c = posed(b.centre, x, y, deg);
      const planar::Vec2 p = posed(b.start_point(), x, y, deg), q = posed(b.end_point(), x, y, deg);
      best = std::min(best, std::max({planar::norm(c - a.centre), std::fabs(b.radius_mm - a.radius_mm),
                                      planar::norm(p - a.start_point()), planar::norm(q - a.end_point())}));
    }
    worst = std::max(worst, best);
  }
  for (const auto& l : w.links) {
    double best = INFINITY;
    for (const auto& g : shape.segments)
      best = std::min(best, std::max(planar::norm(posed(g.a, x, y, deg) - l.a), planar::norm(posed(g.b, x, y, deg) - l.b)));
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

// The climb page's data, decoded independently, gives back `climb --csv` byte for byte: every
// column, every digit, the empty rear cells included.
TEST(Replay, ClimbPageRoundTripsTheTrajectoryCsv) {
  for (bool rigid : {false, true}) {
    ClimbResult c = short_climb(300, 120, 3);
    if (rigid) {
      const Pro3Wheel wheel = pro3_wheel_for(pro3_robot(), std::nullopt);
      StairProfile st{300, 160, 2};
      c = simulate_climb(wheel, st, pro3_climb_options(pro3_robot(), 300, 160, ContactModel::Rigid, std::nullopt, false));
    }
    for (std::optional<double> wb : {std::optional<double>(), std::optional<double>(510.0)}) {
      ClimbReplayOptions o;
      o.robot = "swhegpro3";
      o.wheelbase_mm = wb;
      const ReplayPage page = replay_page_of(climb_replay(c, o));
      EXPECT_EQ(page.stride, 1u);
      EXPECT_EQ(page.frames, c.samples.size());
      const std::string csv = climb_csv(c, wb);
      EXPECT_EQ(csv_from_page(page_data(page.html)), csv) << (rigid ? "rigid" : "friction") << (wb ? " with wheelbase" : "");
      EXPECT_NE(csv.find(wb ? ",,,,,," : "\n"), std::string::npos);  // the rear cells are empty at the start
    }
  }
}

// The wheels the page draws, posed by its rule (x, y, offset + sign * angle column), are the
// model's own wheels at each sample (wheel_in_world, which does not go through the outline).
TEST(Replay, PosedOutlineIsTheModelWheelAtEverySample) {
  const ClimbResult c = short_climb(300, 150, 2);
  ClimbReplayOptions o;
  o.wheelbase_mm = 510;
  const io::Replay r = climb_replay(c, o);
  ASSERT_TRUE(r.scene2d);
  const io::ReplayLayer2D* front = nullptr;
  const io::ReplayLayer2D* rear = nullptr;
  for (const auto& l : r.scene2d->layers) {
    if (l.name == "front wheel") front = &l;
    if (l.name == "rear wheel") rear = &l;
  }
  ASSERT_TRUE(front && rear);
  ASSERT_EQ(front->shapes.size(), 1u);
  const std::vector<std::optional<BodySample>> two = climb_two_wheel(c, 510);
  double worst = 0;
  std::size_t rear_checked = 0;
  for (std::size_t i = 0; i < c.samples.size(); i += 7) {
    const ClimbSample& s = c.samples[i];
    // The page's numbers are the table's, at its 6 decimals.
    auto cell = [&](const std::string& name) { return std::stod(io::fixed(*r.table.column(name).numbers[i], 6)); };
    const double deg = front->angle_offset_deg + front->angle_sign * cell(front->angle_column);
    const WorldWheel w = wheel_in_world(c.wheel, s.hub, s.theta_rad);
    worst = std::max(worst, mismatch(front->shapes[0], w, cell("hub_x_mm"), cell("hub_y_mm"), deg));
    if (two[i]) {
      const double rdeg = rear->angle_offset_deg + rear->angle_sign * cell(rear->angle_column);
      const WorldWheel rw = wheel_in_world(c.wheel, two[i]->rear_hub, c.theta_at(two[i]->rear_phi_rad));
      worst = std::max(worst, mismatch(rear->shapes[0], rw, cell("rear_hub_x_mm"), cell("rear_hub_y_mm"), rdeg));
      ++rear_checked;
    } else {
      EXPECT_FALSE(r.table.column("rear_hub_x_mm").numbers[i].has_value());
    }
  }
  EXPECT_GT(rear_checked, 10u);
  // 6 decimals of mm and deg: 1e-6 deg at 250 mm is 4.4e-6 mm.
  EXPECT_LT(worst, 2e-5);
}

// Every contact point is coloured by its phase, one category per frame, and the classification
// is the figure's (contact_phase).
TEST(Replay, ContactMarkersCarryThePhaseOfEverySample) {
  const ClimbResult c = short_climb(300, 120, 3);
  const io::Replay r = climb_replay(c, {});
  ASSERT_EQ(r.scene2d->markers.size(), 2u);  // the hub path, then the contacts
  const auto& m = r.scene2d->markers[1];
  EXPECT_FALSE(r.scene2d->markers[0].current);
  ASSERT_EQ(m.category.size(), c.samples.size());
  std::vector<int> seen(4, 0);
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    EXPECT_EQ(m.category[i], static_cast<int>(contact_phase(c.samples[i])));
    ++seen[static_cast<std::size_t>(m.category[i])];
  }
  EXPECT_GT(seen[static_cast<std::size_t>(ContactPhase::Stick)], 0);
  EXPECT_GT(seen[static_cast<std::size_t>(ContactPhase::RiserContact)], 0);  // 300 x 120 touches its risers
  EXPECT_EQ(m.categories[static_cast<std::size_t>(ContactPhase::RiserContact)].second,
            contact_phase_colour(ContactPhase::RiserContact));
}

// The coding's corner cases, through the same independent decoder: negative values, runs,
// empty cells, labels with empty cells, whole numbers; values the page cannot hold are refused.
TEST(Replay, DeltaCodingRoundTripsEdgeCases) {
  io::Replay r;
  r.id = "edge";
  auto& t = r.table.add_number("t_s", "time", "s", 2);
  auto& v = r.table.add_number("v_mm", "value", "mm", 6);
  auto& k = r.table.add_number("count", "count", "", 0);
  auto& l = r.table.add_label("state", "state");
  const std::vector<std::optional<double>> values = {0.0, -1e-7, -0.0000005, 1.5, 1.5, 1.5, 1.5, std::nullopt, -3.25, 1e6, 1e6 + 1e-6, 2e6 + 2e-6};
  for (std::size_t i = 0; i < values.size(); ++i) {
    t.numbers.push_back(0.01 * static_cast<double>(i));
    v.numbers.push_back(values[i]);
    k.numbers.push_back(i % 3 == 0 ? std::optional<double>(static_cast<double>(i)) : std::nullopt);
    l.labels.push_back(i % 4 == 1 ? "" : (i % 2 ? "slide" : "stick"));
  }
  r.clock = {"t_s", 1, ""};
  io::ReplayScene2D s;
  s.layers.push_back({});
  s.layers.back().shapes.push_back({});
  r.scene2d = s;
  const nlohmann::json data = nlohmann::json::parse(io::replay_data_json(r));
  EXPECT_EQ(csv_from_page(data), io::replay_table_csv(r.table));
  EXPECT_NE(io::replay_table_csv(r.table).find("0.000000,"), std::string::npos);  // -1e-7 prints as 0
  EXPECT_EQ(io::replay_table_csv(r.table).find("-0.000000"), std::string::npos);
  // Runs are coded as [count, delta].
  bool run = false;
  for (const auto& e : data.at("table").at("columns").at(0).at("d")) run = run || e.is_array();
  EXPECT_TRUE(run);

  io::Replay big = r;
  big.table.columns[1].numbers[3] = 1e10;  // 1e16 at 6 decimals: beyond 2^53
  EXPECT_THROW(io::replay_data_json(big), std::logic_error);
  big.table.columns[1].numbers[3] = std::nan("");
  EXPECT_THROW(io::replay_data_json(big), std::logic_error);
}

TEST(Replay, InconsistentReplaysAreRefused) {
  const io::Replay good = climb_replay(short_climb(300, 160, 1), {});
  EXPECT_NO_THROW(io::validate_replay(good));
  auto refused = [](io::Replay r, const std::string& why) {
    EXPECT_THROW(io::validate_replay(r), std::logic_error) << why;
  };
  io::Replay r = good;
  r.scene2d->layers.back().x_column = "no_such_mm";
  refused(r, "missing pose column");
  r = good;
  r.scene2d->layers.back().shapes.push_back({});
  refused(r, "two shapes for many frames");
  r = good;
  r.scene2d->markers[1].category.pop_back();
  refused(r, "a category short");
  r = good;
  r.table.columns[0].numbers[5] = -1.0;
  refused(r, "clock going back");
  r = good;
  r.id = "has space";
  refused(r, "id");
  r = good;
  r.scene3d = io::ReplayScene3D{};
  refused(r, "two scenes");
  r = good;
  r.start_frame = r.frames();
  refused(r, "start beyond the end");
  r = good;
  r.table.columns[2].name = r.table.columns[1].name;
  refused(r, "two columns of one name");
}

// Decimation keeps every n-th frame and the last, in the table, the per-frame shapes and the
// marker categories alike; the stride leaves at most the limit.
TEST(Replay, EveryNthFrameKeepsTheLastAndStaysConsistent) {
  const io::Replay s = stroke_replay(pro3_robot(), std::nullopt, std::nullopt, 10);
  ASSERT_EQ(s.frames(), 10u);
  const io::Replay d = io::every_nth_frame(s, 4);
  EXPECT_EQ(d.frames(), 4u);  // 0, 4, 8, 9
  EXPECT_NO_THROW(io::validate_replay(d));
  EXPECT_EQ(*d.table.column("extension_mm").numbers[3], *s.table.column("extension_mm").numbers[9]);
  EXPECT_EQ(*d.table.column("extension_mm").numbers[1], *s.table.column("extension_mm").numbers[4]);
  EXPECT_EQ(d.start_frame, 3u);  // started at the last frame, still does
  EXPECT_EQ(d.notes.size(), s.notes.size() + 1);
  for (std::size_t n : {1u, 2u, 19999u, 20000u, 20001u, 40001u, 123457u}) {
    const std::size_t st = io::stride_for(n, io::kMaxReplayFrames);
    const std::size_t kept = (n - 1 + st - 1) / st + 1;
    EXPECT_LE(kept, io::kMaxReplayFrames) << n;
    if (st > 1) {
      EXPECT_GT((n - 1 + (st - 1) - 1) / (st - 1) + 1, io::kMaxReplayFrames) << n;  // the smallest such stride
    }
  }
}

// The stroke replay's frame at each extension or rod length is the outline `export outline`
// writes there, and its readout the model's numbers.
TEST(Replay, StrokeFramesAreTheExportedOutline) {
  const io::Replay r = stroke_replay(pro3_robot(), 25.0, std::nullopt, 21);
  ASSERT_EQ(r.frames(), 21u);
  const auto& ext = r.table.column("extension_mm").numbers;
  EXPECT_EQ(r.table.column("configuration").labels[0], "closed (wheel mode)");
  const ExtensionRange er = valid_extension_range(pro3_robot());
  EXPECT_DOUBLE_EQ(*ext[1], er.lo_mm);
  EXPECT_DOUBLE_EQ(*ext[20], er.hi_mm);
  EXPECT_NEAR(*ext[r.start_frame], 25.0, (er.hi_mm - er.lo_mm) / 19 / 2 + 1e-9);
  const io::ReplayLayer2D* arcs = nullptr;
  for (const auto& l : r.scene2d->layers)
    if (l.name == "spoke arcs") arcs = &l;
  ASSERT_TRUE(arcs);
  for (std::size_t i = 1; i < r.frames(); i += 6) {
    const Outline o = robot_outline(pro3_robot(), *ext[i], std::nullopt);
    ASSERT_EQ(arcs->shapes[i].arcs.size(), o.arcs.size());
    for (std::size_t k = 0; k < o.arcs.size(); ++k)
      EXPECT_EQ(io::svg_path_data(arcs->shapes[i].arcs[k]), io::svg_path_data(o.arcs[k].arc));
    EXPECT_NEAR(*r.table.column("max_radius_mm").numbers[i], o.max_radius_mm(), 1e-12);
    EXPECT_NEAR(*r.table.column("rod_length_mm").numbers[i], pro3_robot().pro3->rod_base_length_mm + *ext[i], 1e-12);
  }
  const Robot pro = io::load_robot("swhegpro");
  const io::Replay s = stroke_replay(pro, std::nullopt, 115.0, 31);
  const RimTriangle t = rim_triangle(pro);
  EXPECT_DOUBLE_EQ(*s.table.column("rod_mm").numbers[0], t.closed_rod_mm);
  EXPECT_DOUBLE_EQ(*s.table.column("rod_mm").numbers[30], t.open_rod_mm);
  EXPECT_NEAR(*s.table.column("rod_mm").numbers[s.start_frame], 115.0, 1e-9);
  EXPECT_NEAR(*s.table.column("theta_trans_deg").numbers[s.start_frame], rad_to_deg(*theta_trans_rad(t, 115.0)), 1e-12);
  EXPECT_TRUE(s.pingpong && r.pingpong);
}

// Recording the MuJoCo state changes nothing of the run, keeps one pose per 100 Hz sample, and
// the recorded body frame is the one the run reports (position and attitude).
TEST(Replay, SimRecordingPosesEveryBodyAtEverySample) {
  sim::SimRequest q;
  q.stair = {300, 150, 1};
  q.duration_s = 2.5;
  const sim::SimResult plain = sim::simulate(pro3_robot(), q);
  q.record = true;
  const sim::SimResult rec = sim::simulate(pro3_robot(), q);
  EXPECT_FALSE(plain.recording.has_value());
  ASSERT_TRUE(rec.recording.has_value());
  EXPECT_EQ(rec.status, plain.status);
  EXPECT_EQ(rec.time_s, plain.time_s);
  ASSERT_EQ(rec.attitude.size(), plain.attitude.size());
  for (std::size_t i = 0; i < rec.attitude.size(); ++i) EXPECT_EQ(rec.attitude[i].pitch_rad, plain.attitude[i].pitch_rad);
  const sim::SimRecording& R = *rec.recording;
  ASSERT_EQ(R.poses.size(), rec.attitude.size());
  ASSERT_EQ(R.time_s.size(), rec.attitude.size());
  EXPECT_NEAR(R.time_s[1] - R.time_s[0], 0.01, 1e-12);
  ASSERT_EQ(R.bodies.size(), 5u);  // the body and four wheel modules
  EXPECT_EQ(R.bodies[0], "body");
  EXPECT_EQ(R.body_parent[0], -1);
  for (std::size_t b = 1; b < 5; ++b) EXPECT_EQ(R.body_parent[b], 0);
  std::size_t planes = 0, stair_boxes = 0, capsules = 0;
  for (const auto& g : R.geoms) {
    planes += g.type == "plane" && g.body == -1;
    stair_boxes += g.type == "box" && g.body == -1;
    capsules += g.type == "capsule" && g.body > 0;
  }
  EXPECT_EQ(planes, 1u);
  EXPECT_EQ(stair_boxes, 3u);  // one step: three strips
  EXPECT_EQ(capsules % 4, 0u);
  EXPECT_GT(capsules, 12u);
  for (std::size_t i = 0; i < R.poses.size(); i += 17) {
    const sim::BodyPose& p = R.poses[i][0];
    EXPECT_NEAR(p.pos_mm[0], rec.body_x_mm[i], 1e-9);
    EXPECT_NEAR(p.pos_mm[2], rec.body_z_mm[i], 1e-9);
    const double w = p.quat[0], x = p.quat[1], y = p.quat[2], z = p.quat[3];
    EXPECT_NEAR(w * w + x * x + y * y + z * z, 1.0, 1e-9);
    EXPECT_NEAR(std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0)), rec.attitude[i].pitch_rad, 1e-9);
  }
  // The replay: the readout's pitch is nose up positive, every body posed from its columns.
  const io::Replay r = sim_replay(pro3_robot(), rec);
  EXPECT_NO_THROW(io::validate_replay(r));
  EXPECT_EQ(r.frames(), rec.attitude.size());
  ASSERT_TRUE(r.scene3d);
  EXPECT_EQ(r.scene3d->bodies.size(), 5u);
  const std::size_t mid = r.frames() / 2;
  EXPECT_DOUBLE_EQ(*r.table.column("body_pitch_deg").numbers[mid], -rad_to_deg(rec.attitude[mid].pitch_rad));
  EXPECT_DOUBLE_EQ(*r.table.column("body_x_mm").numbers[mid], R.poses[mid][0].pos_mm[0]);
  EXPECT_DOUBLE_EQ(*r.table.column("pose_wheel_front_left_qw").numbers[mid], R.poses[mid][1].quat[0]);
  EXPECT_THROW(sim_replay(pro3_robot(), plain), std::logic_error);
}

// A page is one file: every load is forbidden by its policy, nothing refers to another file or
// a server, nothing closes its script early, and the same replay gives the same bytes.
TEST(Replay, PageIsSelfContainedAndDeterministic) {
  const ClimbResult c = short_climb(300, 120, 2);
  ClimbReplayOptions o;
  o.wheelbase_mm = 510;
  const std::string html = replay_page_of(climb_replay(c, o)).html;
  EXPECT_EQ(html, replay_page_of(climb_replay(short_climb(300, 120, 2), o)).html);
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'"), std::string::npos);
  for (const char* bad : {" src=", " href=", "url(", "@import", "https:", "<link", "<iframe", "<img"})
    EXPECT_EQ(html.find(bad), std::string::npos) << bad;
  // The only "http:" is the SVG namespace the script creates elements in.
  std::size_t at = 0, http = 0;
  while ((at = html.find("http:", at)) != std::string::npos) {
    EXPECT_EQ(html.compare(at, 26, "http://www.w3.org/2000/svg"), 0) << html.substr(at, 40);
    ++http, ++at;
  }
  EXPECT_GE(http, 1u);
  EXPECT_EQ(html.find("</script", html.find("class=\"wl-data\">")), html.find("</script>", html.find("class=\"wl-data\">")));
  // One data block, one player.
  EXPECT_EQ(html.find("class=\"wl-data\"", html.find("class=\"wl-data\"") + 1), std::string::npos);
  EXPECT_NE(html.find("WLReplay.start();"), std::string::npos);
  // A title with markup stays text.
  io::Replay r = climb_replay(c, {});
  r.title = "a </script><b>";
  const std::string h2 = io::replay_element(r);
  EXPECT_EQ(h2.find("</script><b>"), std::string::npos);
  EXPECT_NE(h2.find("a &lt;/script&gt;&lt;b&gt;"), std::string::npos);
  EXPECT_NE(h2.find("a \\u003c/script>\\u003cb>"), std::string::npos);
}
