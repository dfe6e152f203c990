// Exact outlines for CAD (issue 12): the DXF read back through dxflib's own reader matches
// the model's arcs, and the other writers keep arcs as arcs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/outline_writer.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/outline.hpp"
#include "wheelleg/studies/outlines.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {
namespace {

struct ReadBack : DL_CreationAdapter {
  std::vector<planar::Arc> arcs;
  int lines = 0;
  void addArc(const DL_ArcData& d) override {
    planar::Arc a;
    a.centre = {d.cx, d.cy};
    a.radius_mm = d.radius;
    a.start_rad = d.angle1 * kPi / 180.0;
    a.sweep_rad = planar::wrap_2pi((d.angle2 - d.angle1) * kPi / 180.0);
    arcs.push_back(a);
  }
  void addLine(const DL_LineData&) override { ++lines; }
  std::vector<planar::Arc> circles;
  void addCircle(const DL_CircleData& d) override { circles.push_back(planar::Arc{{d.cx, d.cy}, d.radius, 0, 2 * kPi}); }
};

ReadBack read_dxf(const std::string& text) {
  std::istringstream in(text);
  ReadBack rb;
  DL_Dxf dxf;
  EXPECT_TRUE(dxf.in(in, &rb));
  return rb;
}

TEST(Outline, Pro3DxfReadsBackWithTheModelsArcsAndRadius) {
  const Robot robot = io::load_robot("swhegpro3");
  for (double x : {20.0, 41.73, robot.pro3->stroke_max_mm}) {
    const Pro3Wheel w = make_pro3_wheel(*robot.pro3, x);
    const Outline o = robot_outline(robot, x, std::nullopt);
    const ReadBack rb = read_dxf(io::outline_dxf(o));
    ASSERT_EQ(rb.arcs.size(), w.spokes.size()) << x;
    EXPECT_EQ(rb.lines, 3);
    // The pivoted reading's hub plate is a CIRCLE of radius r1 about the hub.
    ASSERT_EQ(rb.circles.size(), 1u) << x;
    EXPECT_NEAR(rb.circles[0].radius_mm, robot.pro3->r1_mm, 1e-12);
    EXPECT_NEAR(planar::norm(rb.circles[0].centre), 0.0, 1e-12);
    double largest = 0;
    for (const auto& a : rb.arcs) {
      EXPECT_NEAR(a.radius_mm, w.r2_mm, 1e-9);
      EXPECT_NEAR(a.sweep_rad, w.arc_sweep_rad, 1e-9);
      largest = std::max(largest, max_radius_from_origin(a));
    }
    // dxflib writes 15 significant digits; the read-back radius is the model's.
    EXPECT_NEAR(largest, w.max_radius_mm, 1e-9) << x;
    EXPECT_NEAR(o.max_radius_mm(), w.max_radius_mm, 1e-12) << x;
  }
}

// The DIMSTYLE's text-style reference (group 340) is the handle of the STYLE record, not
// whatever dxflib left in an uninitialised member (the sanitizer build's regression: two runs
// of `export outline --format dxf` gave different bytes there).
TEST(Outline, DxfDimStyleRefersToTheWrittenTextStyle) {
  const Robot robot = io::load_robot("swhegpro3");
  const std::string dxf = io::outline_dxf(robot_outline(robot, 41.73, std::nullopt));
  std::istringstream in(dxf);
  std::vector<std::pair<std::string, std::string>> pairs;
  std::string code, value;
  auto trim = [](std::string t) {
    while (!t.empty() && (t.back() == '\r' || t.back() == ' ')) t.pop_back();
    while (!t.empty() && t.front() == ' ') t.erase(t.begin());
    return t;
  };
  while (std::getline(in, code) && std::getline(in, value)) pairs.emplace_back(trim(code), trim(value));
  std::string style_handle, dimstyle_ref, record;
  for (const auto& [c, v] : pairs) {
    if (c == "0") record = v;
    if (record == "STYLE" && c == "5" && style_handle.empty()) style_handle = v;
    if (record == "DIMSTYLE" && c == "340") dimstyle_ref = v;
  }
  ASSERT_FALSE(style_handle.empty());
  EXPECT_EQ(dimstyle_ref, style_handle);
  EXPECT_EQ(dxf, io::outline_dxf(robot_outline(robot, 41.73, std::nullopt)));  // same bytes twice
}

TEST(Outline, SLegDxfReadsBackBothHalfRims) {
  const Robot robot = io::load_robot("swhegpro");
  const Outline o = robot_outline(robot, std::nullopt, 120.0);
  const ReadBack rb = read_dxf(io::outline_dxf(o));
  ASSERT_EQ(rb.arcs.size(), 2u);
  EXPECT_EQ(rb.lines, 2);
  double largest = 0;
  for (const auto& a : rb.arcs) {
    EXPECT_NEAR(a.radius_mm, robot.specs.rim_radius_mm, 1e-9);
    largest = std::max(largest, max_radius_from_origin(a));
  }
  EXPECT_NEAR(largest, o.max_radius_mm(), 1e-9);
  EXPECT_GT(largest, robot.specs.rim_radius_mm);  // opened: the rims swing out of the wheel circle
}

TEST(Outline, SvgAndCsvKeepArcsAsArcs) {
  const Robot robot = io::load_robot("swhegpro3");
  const Outline o = robot_outline(robot, 41.73, std::nullopt);
  const std::string svg = io::outline_svg(o);
  std::size_t arcs = 0;
  for (auto p = svg.find(" A "); p != std::string::npos; p = svg.find(" A ", p + 1)) ++arcs;
  EXPECT_EQ(arcs, 5u);  // three spoke arcs and the hub plate, drawn as two half circles
  const std::string csv = io::outline_csv(o);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 8);  // header, 3 links, 3 arcs, the plate
  EXPECT_EQ(render_outline(o, "svg"), svg);
  EXPECT_THROW(render_outline(o, "pdf"), InputError);
}

TEST(Outline, FixedFormatFoldsNegativeZero) {
  EXPECT_EQ(io::fixed(-0.00001, 4), "0.0000");
  EXPECT_EQ(io::fixed(-1.5, 1), "-1.5");
  EXPECT_EQ(io::fixed(2.0, 0), "2");
}

}  // namespace
}  // namespace wheelleg
