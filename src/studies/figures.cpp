#include "wheelleg/studies/figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "wheelleg/design/report.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/gnuplot.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/outline_writer.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/outline.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/models/stair_geometry.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/studies/outlines.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/studies/replays.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/studies/swhegpro_sim_studies.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {

using io::fixed;

std::string f6(double v) { return fixed(v, 6); }
std::string f1(double v) { return fixed(v, 1); }
std::string f2(double v) { return fixed(v, 2); }

const nlohmann::json& study_result(const nlohmann::json& results, const std::string& study) {
  for (const auto& s : results.at("studies"))
    if (s.at("study") == study) return s.at("result");
  throw std::runtime_error("figures: no study \"" + study + "\" in the results");
}

// ------------------------------------------------------------------ direct SVG drawings
const char* const kFont = "font-family=\"sans-serif\"";

struct Canvas {
  int width = 0, height = 0;
  std::ostringstream body;
  std::string text(double x, double y, const std::string& s, int size = 13, const char* anchor = "middle",
                   const char* colour = "black") const {
    return "<text x=\"" + f1(x) + "\" y=\"" + f1(y) + "\" " + kFont + " font-size=\"" + std::to_string(size) +
           "\" text-anchor=\"" + anchor + "\" fill=\"" + colour + "\">" + s + "</text>\n";
  }
  std::string document(const std::string& title) const {
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\">\n<title>" << title << "</title>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height << "\" fill=\"white\"/>\n"
      << body.str() << "</svg>\n";
    return s.str();
  }
};

std::string path(const std::string& d, const std::string& stroke, double width, const std::string& extra = "") {
  return "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + stroke + "\" stroke-width=\"" + f2(width) + "\"" +
         (extra.empty() ? "" : " " + extra) + "/>\n";
}

std::string dot(planar::Vec2 p, const io::SvgFrame& f, double r, const std::string& fill) {
  return "<circle cx=\"" + fixed(f.scale * p.x + f.dx) + "\" cy=\"" + fixed(-f.scale * p.y + f.dy) + "\" r=\"" +
         f2(r) + "\" fill=\"" + fill + "\"/>\n";
}

planar::Arc circle(double r) { return planar::Arc{{0, 0}, r, 0, 2 * kPi}; }

// A 100 mm scale bar at (x, y) px.
std::string scale_bar(const Canvas& c, double x, double y, double scale) {
  const double w = 100 * scale;
  return path("M " + f1(x) + " " + f1(y) + " L " + f1(x + w) + " " + f1(y), "black", 2) +
         c.text(x + w / 2, y - 5, "100 mm", 11);
}

// Outline rows of io::outline_csv with leading columns.
std::string prefixed_rows(const std::string& csv, const std::string& prefix, bool with_header,
                          const std::string& header_prefix) {
  std::istringstream in(csv);
  std::string line, out;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      first = false;
      if (with_header) out += header_prefix + line + "\n";
      continue;
    }
    out += prefix + line + "\n";
  }
  return out;
}

// A row of equal square panels, each centred on a hub, with two caption lines below.
struct Panels {
  Canvas canvas;
  double scale = 1, panel = 0;
  Panels(std::size_t n, double r_max_mm, double scale_px_per_mm, double pad_mm)
      : scale(scale_px_per_mm), panel(2 * (r_max_mm + pad_mm) * scale_px_per_mm) {
    canvas.width = static_cast<int>(std::ceil(static_cast<double>(n) * panel));
    canvas.height = static_cast<int>(std::ceil(panel + 70));
  }
  io::SvgFrame frame(std::size_t i) const { return {scale, panel * (static_cast<double>(i) + 0.5), panel / 2 + 10}; }
  void caption(std::size_t i, const std::string& line1, const std::string& line2) {
    const double x = frame(i).dx;
    canvas.body << canvas.text(x, panel + 30, line1) << canvas.text(x, panel + 50, line2, 12, "middle", "#1f77b4");
  }
  void finish() { canvas.body << scale_bar(canvas, 20, 25, scale); }
};

Figure make_figure(std::string name, std::string title, std::string caption,
                   std::vector<std::pair<std::string, std::string>> data) {
  Figure fig;
  fig.name = std::move(name);
  fig.title = std::move(title);
  fig.caption = std::move(caption);
  fig.data = std::move(data);
  return fig;
}

Figure fig_pro3_outline(const Robot& robot) {
  const Pro3Linkage& k = *robot.pro3;
  const bool pivoted = k.reading.kind == SpokeReadingKind::PivotedArc;
  // Five points of the stroke; the chain reading has no wheel at its bottom (L5 -> 0): its
  // 0 % panel is its separately assumed closed rim.
  const double fractions[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  std::vector<Pro3Wheel> wheels;
  for (double fr : fractions)
    wheels.push_back(fr == 0.0 && !pivoted ? make_pro3_closed_wheel(k)
                                           : make_pro3_wheel(k, k.stroke_min_mm + fr * (k.stroke_max_mm - k.stroke_min_mm)));
  double r_max = 0;
  for (const auto& w : wheels) r_max = std::max(r_max, w.max_radius_mm);
  Panels p(wheels.size(), r_max, 0.75, 12);
  std::string csv;
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const Pro3Wheel& w = wheels[i];
    const io::SvgFrame f = p.frame(i);
    const Outline o = pro3_outline(w, robot.name);
    p.canvas.body << path(io::svg_path_data(circle(w.max_radius_mm), f), "#1f77b4", 1, "stroke-dasharray=\"5 4\"")
                  << path(io::svg_path_data(circle(k.r2_mm), f), "#aaaaaa", 0.8, "stroke-dasharray=\"2 3\"")
                  << path(io::svg_path_data(o, f), "black", 2.2) << dot({0, 0}, f, 3, "black");
    for (const auto& s : w.spokes) {
      if (pivoted) {
        p.canvas.body << path(io::svg_path_data(planar::Segment{s.rod_base, s.rod_end}, f), "#ff7f0e", 1.5)
                      << dot(s.pivot, f, 2.5, "#2ca02c") << dot(s.arc.centre, f, 2.2, "#9467bd");
      }
      p.canvas.body << dot(s.tip, f, 3, "#d62728");
    }
    p.caption(i, f1(100 * fractions[i]) + " %: x = " + f2(w.extension_mm) + " mm" +
                     (pivoted ? ", alpha2 = " + f2(rad_to_deg(w.alpha2_rad)) + " deg" : (w.closed ? " (closed rim)" : "")),
              "largest radius " + f2(w.max_radius_mm) + " mm, tip " + f2(w.tip_radius_mm) + " mm");
    csv += prefixed_rows(io::outline_csv(o), fixed(fractions[i], 2) + "," + f6(w.extension_mm) + "," +
                                                 f6(rad_to_deg(w.alpha2_rad)) + "," + f6(w.max_radius_mm) + "," +
                                                 f6(w.tip_radius_mm) + ",",
                         i == 0, "stroke_fraction,extension_mm,alpha2_deg,max_radius_mm,tip_radius_mm,");
  }
  p.finish();
  Figure fig = make_figure(
      "pro3_outline", "SWhegPro3 wheel opening over the push-rod stroke (spoke reading " + k.reading.name + ")",
      pivoted ? "Exact outline at 0, 25, 50, 75 and 100 % of the assumed 0-50 mm stroke, to scale: three spoke arcs of "
                "radius r2 about their centres F (purple), links from the pivots P (green) to the arcs' roots, the hub "
                "plate of radius r1; push rods B-A in orange, tips in red. Dashed: the largest radius (spec: 0.12 m "
                "closed, 0.22 m opened); dotted: the 124 mm rim circle. Each spoke turns about its pivot by alpha2 "
                "(Eqs. alpha1, alpha2), so the wheel opens gradually from the rim (docs/paper-notes.md section 17)."
              : "Exact outline (spoke arcs of radius r2 and the hub-to-root links) at 0, 25, 50, 75 and 100 % of the stroke, "
                "to scale; tips in red, the largest radius dashed. 0 % is the closed rim, a separate assumption of this "
                "reading (the chain's limit L0 -> 0; docs/paper-notes.md section 10).",
      {{"pro3_outline.csv", csv}});
  fig.svg = p.canvas.document(fig.title);
  return fig;
}

// A climb verdict as a table cell: its colour and a short label.
const char* verdict_colour(const std::string& v) {
  if (v == "ok") return "#b7e1b0";
  if (v == "no_steady_state") return "#ffd59e";
  return "#f4a6a6";
}
std::string verdict_label(const std::string& v) {
  if (v == "ok") return "ok";
  if (v == "no_steady_state") return "drift";
  return "jam";
}
std::string number_cell(const nlohmann::json& v, int decimals) {
  return v.is_number() ? fixed(v.get<double>(), decimals) : std::string("-");
}

// The paper stairs' verdicts fully opened / at T_Aim, row by row (spoke readings, or arc
// placements), as a coloured table with the C shrink ratios and, where given, range fractions.
Figure verdict_table(const std::string& name, const std::string& title, const std::string& caption,
                     const nlohmann::json& rows, const std::string& row_key, bool fractions) {
  std::vector<std::string> stairs;
  for (auto it = rows.at(0).at("stairs").begin(); it != rows.at(0).at("stairs").end(); ++it) stairs.push_back(it.key());
  std::vector<std::string> shrink;
  for (auto it = rows.at(0).at("shrink_ratio").begin(); it != rows.at(0).at("shrink_ratio").end(); ++it) shrink.push_back(it.key());
  const std::vector<std::string> ranges = {"A", "B", "C"};
  const double label_w = 170, cell_w = 46, row_h = 26, top = 70;
  const double x_radius = label_w + 2 * cell_w * static_cast<double>(stairs.size()) + 10;
  const double x_shrink = x_radius + 110;
  const double x_frac = x_shrink + 60 * static_cast<double>(shrink.size()) + 10;
  Canvas c;
  c.width = static_cast<int>(std::ceil(x_frac + (fractions ? 100 * 3 : 0) + 10));
  c.height = static_cast<int>(std::ceil(top + row_h * static_cast<double>(rows.size()) + 60));
  c.body << c.text(10, 20, title, 14, "start");
  std::string csv = row_key + ",stair,fully_opened,t_aim,x_aim_mm,delta_J_fully_opened_deg,delta_J_t_aim_deg\n";
  for (std::size_t j = 0; j < stairs.size(); ++j) {
    const double x = label_w + 2 * cell_w * static_cast<double>(j);
    c.body << c.text(x + cell_w, top - 28, stairs[j], 12) << c.text(x + cell_w / 2, top - 10, "open", 10)
           << c.text(x + 1.5 * cell_w, top - 10, "T_Aim", 10);
  }
  c.body << c.text(x_radius + 50, top - 28, "largest radius mm", 11) << c.text(x_radius + 50, top - 10, "closed / open", 10);
  for (std::size_t j = 0; j < shrink.size(); ++j)
    c.body << c.text(x_shrink + 60 * static_cast<double>(j) + 28, top - 28, "shrink " + shrink[j], 11)
           << c.text(x_shrink + 60 * static_cast<double>(j) + 28, top - 10, "open/T_Aim", 10);
  if (fractions)
    for (std::size_t j = 0; j < ranges.size(); ++j)
      c.body << c.text(x_frac + 100 * static_cast<double>(j) + 48, top - 28, ranges[j] + " climbs", 11)
             << c.text(x_frac + 100 * static_cast<double>(j) + 48, top - 10, "open / T_Aim", 10);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows.at(i);
    const double y = top + row_h * static_cast<double>(i);
    const std::string label = r.at(row_key).is_string() ? r.at(row_key).get<std::string>() : fixed(r.at(row_key).get<double>(), 2) + " deg";
    c.body << c.text(10, y + 17, label, 12, "start");
    for (std::size_t j = 0; j < stairs.size(); ++j) {
      const auto& st = r.at("stairs").at(stairs[j]);
      for (int h = 0; h < 2; ++h) {
        const std::string v = st.at(h == 0 ? "fully_opened" : "t_aim").get<std::string>();
        const double x = label_w + 2 * cell_w * static_cast<double>(j) + cell_w * h;
        c.body << "<rect x=\"" << f1(x + 1) << "\" y=\"" << f1(y + 1) << "\" width=\"" << f1(cell_w - 2) << "\" height=\""
               << f1(row_h - 2) << "\" fill=\"" << verdict_colour(v) << "\"/>\n"
               << c.text(x + cell_w / 2, y + 17, verdict_label(v), 11);
      }
      csv += (r.at(row_key).is_string() ? r.at(row_key).get<std::string>() : f6(r.at(row_key).get<double>())) + "," +
             stairs[j] + "," + st.at("fully_opened").get<std::string>() + "," + st.at("t_aim").get<std::string>() + "," +
             f6(st.at("x_aim_mm").get<double>()) + "," + number_cell(st.at("delta_J_fully_opened_deg"), 6) + "," +
             number_cell(st.at("delta_J_t_aim_deg"), 6) + "\n";
    }
    c.body << c.text(x_radius + 50, y + 17, f1(r.at("closed_max_radius_mm").get<double>()) + " / " +
                                                f1(r.at("fully_opened_max_radius_mm").get<double>()), 12);
    for (std::size_t j = 0; j < shrink.size(); ++j)
      c.body << c.text(x_shrink + 60 * static_cast<double>(j) + 28, y + 17, number_cell(r.at("shrink_ratio").at(shrink[j]), 2), 12);
    if (fractions)
      for (std::size_t j = 0; j < ranges.size(); ++j) {
        const auto& fr = r.at("climbable_fraction").at(ranges[j]);
        c.body << c.text(x_frac + 100 * static_cast<double>(j) + 48, y + 17,
                         fixed(100 * fr.at("fully_opened").get<double>(), 0) + " / " + fixed(100 * fr.at("t_aim").get<double>(), 0) + " %", 12);
      }
  }
  // Row rules under the header and each row.
  std::string rules;
  for (std::size_t i = 0; i <= rows.size(); ++i) {
    const double y = top + row_h * static_cast<double>(i);
    rules += "M10 " + f1(y) + " H" + f1(c.width - 10) + " ";
  }
  c.body << "<path d=\"" << rules << "\" stroke=\"#999999\" stroke-width=\"0.6\" fill=\"none\"/>\n";
  const double ly = top + row_h * static_cast<double>(rows.size()) + 25;
  double lx = 10;
  for (const char* v : {"ok", "no_steady_state", "cannot_climb"}) {
    c.body << "<rect x=\"" << f1(lx) << "\" y=\"" << f1(ly - 12) << "\" width=\"16\" height=\"14\" fill=\"" << verdict_colour(v) << "\"/>\n"
           << c.text(lx + 22, ly, std::string(verdict_label(v)) + " = " + v, 11, "start");
    lx += 190;
  }
  Figure fig = make_figure(name, title, caption, {{name + ".csv", csv}});
  fig.svg = c.document(title);
  return fig;
}

Figure fig_pro3_readings(const nlohmann::json& climb) {
  const auto& rows = climb.at("spoke_readings");
  const double step = rows.at(0).at("climbable_fraction").at("A").at("step_mm").get<double>();
  return verdict_table("pro3_readings", "SWhegPro3 stairs under every spoke reading of the robot file",
                       "Friction climb model (docs/paper-notes.md sections 15, 17): each paper stair fully opened and at its "
                       "T_Aim extension (ok: climbs and settles; drift: climbs without settling; jam: cannot climb), the "
                       "closed and fully opened largest radius (spec 120 / 220 mm), the kinematic Delta-J shrink ratio on C1 "
                       "and C2 (paper: 2.87 and 4.33), and the fraction of the A, B and C ranges that climbs on a " +
                           fixed(step, 0) + " mm grid (the default reading's finer grids are in the claims).",
                       rows, "reading", true);
}

Figure fig_pro3_arc_placement(const nlohmann::json& climb) {
  return verdict_table("pro3_arc_placement", "SWhegPro3 stairs across the arc placement of the pivoted reading",
                       "The arc's root in the closed wheel at each angle from the spoke's pivot (the robot file fixes it at "
                       "theta3 = 21.53 deg before any climb; docs/paper-notes.md section 17): the paper stairs' verdicts fully "
                       "opened and at T_Aim, the largest radii and the C shrink ratios. Not tuned, not claims.",
                       climb.at("arc_root_sensitivity").at("rows"), "arc_root_from_pivot_deg", false);
}

Figure fig_sleg(const Robot& robot) {
  const RimTriangle t = rim_triangle(robot);
  const double fractions[4] = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  std::vector<std::pair<double, Outline>> poses;
  double r_max = 0;
  for (double fr : fractions) {
    const double l = t.closed_rod_mm + fr * (t.open_rod_mm - t.closed_rod_mm);
    poses.emplace_back(l, robot_outline(robot, std::nullopt, l));
    r_max = std::max(r_max, poses.back().second.max_radius_mm());
  }
  Panels p(poses.size(), r_max, 1.0, 12);
  std::string csv;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& [l, o] = poses[i];
    const io::SvgFrame f = p.frame(i);
    const double th = rad_to_deg(theta_trans_rad(t, l).value_or(0.0));
    p.canvas.body << path(io::svg_path_data(circle(robot.specs.rim_radius_mm), f), "#aaaaaa", 1,
                          "stroke-dasharray=\"4 4\"");
    for (const auto& a : o.arcs) p.canvas.body << path(io::svg_path_data(a.arc, f), "black", 2.5);
    for (const auto& s : o.segments) p.canvas.body << path(io::svg_path_data(s.segment, f), "#ff7f0e", 2);
    p.canvas.body << dot({0, 0}, f, 3, "black");
    p.caption(i, "rod " + f2(l) + " mm, theta_trans = " + f2(th) + " deg", "largest radius " + f2(o.max_radius_mm()) + " mm");
    csv += prefixed_rows(io::outline_csv(o), f6(l) + "," + f6(th) + "," + f6(o.max_radius_mm()) + ",", i == 0,
                         "rod_mm,theta_trans_deg,max_radius_mm,");
  }
  p.finish();
  Figure fig = make_figure("sleg_openings", "SWhegPro module opening into the S-leg",
                           "Both half-rims (black arcs) and push rods (orange) at four rod lengths from wheel mode to "
                           "the end of the stroke, to scale; the wheel-mode circle dashed.",
                           {{"sleg_openings.csv", csv}});
  fig.svg = p.canvas.document(fig.title);
  return fig;
}

Figure fig_climb(const Robot& robot, const nlohmann::json& rod) {
  const nlohmann::json* c1 = nullptr;
  for (const auto& s : rod.at("stairs"))
    if (s.at("id") == "C1") c1 = &s;
  if (!c1) throw std::runtime_error("figures: stair C1 missing from the rod_length study");
  const double tread = c1->at("tread_mm").get<double>(), riser = c1->at("riser_mm").get<double>();
  const double x = c1->at("extension_mm").get<double>();
  const ClimbResult climb = climb_at(robot, tread, riser, x, ContactModel::Friction);
  const StairGeom g = build_stair(climb.stair);
  if (climb.samples.empty()) throw std::runtime_error("figures: the C1 climb has no samples");
  const double R = climb.wheel.max_radius_mm;
  const double x0 = climb.samples.front().hub.x - R - 20, x1 = climb.samples.front().hub.x + 3 * tread + R;
  std::vector<const ClimbSample*> in;
  for (const auto& s : climb.samples)
    if (s.hub.x <= x1 - R) in.push_back(&s);
  double y_top = 0;
  for (const auto* s : in) y_top = std::max(y_top, s->hub.y + R + 20);
  const double scale = 0.8, margin = 40;
  const io::SvgFrame f{scale, margin - scale * x0, margin + scale * y_top};
  Canvas c;
  c.width = static_cast<int>(std::ceil(2 * margin + scale * (x1 - x0)));
  c.height = static_cast<int>(std::ceil(2 * margin + scale * (y_top + 30)));
  std::string stair_d;
  for (const auto& s : g.segs)
    if (std::min(s.seg.a.x, s.seg.b.x) < x1 && std::max(s.seg.a.x, s.seg.b.x) > x0)
      stair_d += (stair_d.empty() ? "" : " ") + io::svg_path_data(s.seg, f);
  c.body << "<g clip-path=\"url(#climb-window)\">\n";
  c.body << path(stair_d, "#555555", 3);
  // Wheel snapshots every 30 deg of wheel angle.
  int next = 0;
  for (const auto* s : in) {
    if (s->phi_rad + 1e-9 < deg_to_rad(30.0 * next)) continue;
    ++next;
    const WorldWheel w = wheel_in_world(climb.wheel, s->hub, s->theta_rad);
    std::string d;
    for (const auto& a : w.arcs) d += (d.empty() ? "" : " ") + io::svg_path_data(a, f);
    for (const auto& l : w.links) d += " " + io::svg_path_data(l, f);
    c.body << path(d, "#7f7f7f", 1, "stroke-opacity=\"0.6\"");
  }
  std::string hub_d;
  std::string csv = "phi_deg,hub_x_mm,hub_y_mm,theta_deg,contact_x_mm,contact_y_mm,motion,contact,riser_contact\n";
  for (std::size_t i = 0; i < in.size(); i += 2) {
    const ClimbSample& s = *in[i];
    hub_d += (hub_d.empty() ? "M " : " L ") + fixed(f.scale * s.hub.x + f.dx) + " " + fixed(-f.scale * s.hub.y + f.dy);
    const ContactPhase phase = contact_phase(s);
    const bool riser_contact = phase == ContactPhase::RiserContact;
    c.body << dot(s.contact, f, riser_contact ? 4.0 : 2.2, contact_phase_colour(phase));
    csv += f6(rad_to_deg(s.phi_rad)) + "," + f6(s.hub.x) + "," + f6(s.hub.y) + "," + f6(rad_to_deg(s.theta_rad)) + "," +
           f6(s.contact.x) + "," + f6(s.contact.y) + "," + to_string(s.motion) + "," + s.info.kind() + "," +
           (riser_contact ? "1" : "0") + "\n";
  }
  c.body << path(hub_d, "black", 1.5, "stroke-dasharray=\"6 3\"") << "</g>\n";
  c.body << "<defs><clipPath id=\"climb-window\"><rect x=\"0\" y=\"0\" width=\"" << c.width << "\" height=\""
         << c.height << "\"/></clipPath></defs>\n";
  // Legend.
  const std::pair<const char*, const char*> legend[] = {{contact_phase_colour(ContactPhase::Stick), "stick (pivot / roll)"},
                                                        {contact_phase_colour(ContactPhase::Slide), "double slide"},
                                                        {contact_phase_colour(ContactPhase::Drop), "drop"},
                                                        {contact_phase_colour(ContactPhase::RiserContact), "riser contact"}};
  double ly = 20;
  for (const auto& [colour, label] : legend) {
    c.body << "<circle cx=\"20\" cy=\"" << f1(ly) << "\" r=\"4\" fill=\"" << colour << "\"/>\n"
           << c.text(30, ly + 4, label, 12, "start");
    ly += 18;
  }
  c.body << path("M 14 " + f1(ly) + " L 26 " + f1(ly), "black", 1.5, "stroke-dasharray=\"6 3\"")
         << c.text(30, ly + 4, "hub path", 12, "start");
  c.body << scale_bar(c, c.width - 40 - 100 * scale, 25, scale);
  Figure fig;
  fig.name = "climb_C1";
  fig.title = "SWhegPro3 climbing the " + fixed(tread, 0) + " x " + fixed(riser, 0) + " mm stair at x* = " + f2(x) + " mm";
  fig.caption = "Friction contact model; the wheel every 30 deg of wheel angle (grey), the hub path (dashed) and "
                "the contact point coloured by the motion of its phase, over the first three steps. " +
                std::to_string(climb.riser_contacts) + " riser contacts and " + f1(climb.slip_mm) +
                " mm of sliding over the whole climb (verdict: " + climb.verdict() + ").";
  fig.svg = c.document(fig.title);
  fig.data = {{fig.name + ".csv", csv}};
  return fig;
}

// ------------------------------------------------------------------ gnuplot figures
std::string gp_header(int w, int h) { return io::gnuplot_figure_head(w, h); }

// Axis labels; with a right-hand axis label the left ticks stop mirroring onto it.
std::string gp_axes(const std::string& x, const std::string& y, const std::string& y2 = "") {
  std::string out = "set xlabel '" + x + "'\nset ylabel '" + y + "'\n";
  if (!y2.empty()) out += "set y2label '" + y2 + "'\nset ytics nomirror\nset y2tics\n";
  return out;
}

Figure fig_span(const Robot& robot, const nlohmann::json& rod) {
  const Pro3Linkage& k = *robot.pro3;
  const Pro3Interval iv = robot_pro3_interval(robot, "swhegpro3");
  std::string csv = "extension_mm,T_mm\n";
  const int n = static_cast<int>(std::lround((iv.hi_mm - iv.lo_mm) / 0.25));
  for (int i = 0; i <= n; ++i) {
    const double x = i == n ? iv.hi_mm : iv.lo_mm + 0.25 * i;
    const auto st = pro3_chain(k, x);
    if (pro3_chain_valid(st)) csv += f6(x) + "," + f6(st.span_mm) + "\n";
  }
  std::string stairs = "id,tread_mm,riser_mm,target_T_mm,extension_mm,achieved_T_mm,status\n";
  std::string arrows;
  for (const auto& s : rod.at("stairs")) {
    const double ta = s.at("target_T_mm").get<double>();
    stairs += s.at("id").get<std::string>() + "," + f6(s.at("tread_mm").get<double>()) + "," +
              f6(s.at("riser_mm").get<double>()) + "," + f6(ta) + "," + f6(s.at("extension_mm").get<double>()) + "," +
              f6(s.at("achieved_T_mm").get<double>()) + "," + s.at("status").get<std::string>() + "\n";
    arrows += "set arrow from graph 0, first " + f6(ta) + " to graph 1, first " + f6(ta) +
              " nohead dt 2 lc rgb '#999999'\nset label '" + s.at("id").get<std::string>() + " T_{Aim}' at graph 0.01, first " +
              f6(ta) + " offset 0,0.5 font ',9' tc rgb '#666666'\n";
  }
  Figure fig;
  fig.name = "span_T";
  fig.title = "Spoke span T(x) over the push-rod stroke, with the paper stairs' T_Aim and x*";
  fig.caption = "T(x) of the paper's linkage chain over the assembled interval; dashed: T_Aim = sqrt(H^2 + (L - L_Arc)^2) "
                "of the five paper stairs; points: the solved x* (clamped at the stroke end when T_Aim is out of reach).";
  fig.data = {{fig.name + ".csv", csv}, {fig.name + "_stairs.csv", stairs}};
  fig.svg = io::run_gnuplot(
      gp_header(760, 440) + gp_axes("push-rod extension x (mm)", "spoke span T (mm)") + "set key left top\n" +
          arrows + "plot '" + fig.name + ".csv' skip 1 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'T(x)', \\\n  '" +
          fig.name + "_stairs.csv' skip 1 using 5:6 with points pt 7 ps 1.2 lc rgb '#d62728' title 'x* of the paper stairs', \\\n  '" +
          fig.name + "_stairs.csv' skip 1 using 5:6:1 with labels offset char -1.5,0.8 notitle\n",
      fig.data);
  return fig;
}

double interpolate_sweep(const nlohmann::json& sweep, double w, const char* key) {
  for (std::size_t i = 1; i < sweep.size(); ++i) {
    const double a = sweep[i - 1].at("wheelbase_mm").get<double>(), b = sweep[i].at("wheelbase_mm").get<double>();
    if (w >= a && w <= b) {
      const double t = (w - a) / (b - a);
      return (1 - t) * sweep[i - 1].at(key).get<double>() + t * sweep[i].at(key).get<double>();
    }
  }
  throw std::runtime_error("figures: wheelbase " + f2(w) + " mm outside the sweep");
}

Figure fig_wheelbase(const nlohmann::json& wb, const nlohmann::json& sim) {
  std::string csv = "wheelbase_mm,rmse_mm,pitch_rmse_deg\n";
  for (const auto& p : wb.at("sweep"))
    csv += f6(p.at("wheelbase_mm").get<double>()) + "," + f6(p.at("rmse_mm").get<double>()) + "," +
           f6(p.at("pitch_rmse_deg").get<double>()) + "\n";
  std::vector<std::pair<std::string, std::pair<double, double>>> marks;
  for (const auto& c : wb.at("comparisons"))
    marks.push_back({f1(c.at("wheelbase_mm").get<double>()), {c.at("wheelbase_mm").get<double>(), c.at("rmse_mm").get<double>()}});
  marks.push_back({"510 (paper)", {510.0, interpolate_sweep(wb.at("sweep"), 510.0, "rmse_mm")}});
  const auto& opt = wb.at("optimum");
  marks.push_back({"optimum " + f1(opt.at("wheelbase_mm").get<double>()),
                   {opt.at("wheelbase_mm").get<double>(), opt.at("rmse_mm").get<double>()}});
  std::sort(marks.begin(), marks.end(), [](const auto& a, const auto& b) { return a.second.first < b.second.first; });
  std::string mk = "label,wheelbase_mm,rmse_mm\n", labels;
  int side = 0;
  for (const auto& [label, p] : marks) {
    mk += label + "," + f6(p.first) + "," + f6(p.second) + "\n";
    labels += "set label '" + label + "' at first " + f6(p.first) + ", first " + f6(p.second) + " center offset char 0," +
              (side++ % 2 ? "1.3" : "-1.3") + " font ',9'\n";
  }
  std::string mj = "wheelbase_mm,J_mean_deg,delta_J_bar_deg,status\n";
  for (const auto& p : sim.at("wheelbase").at("curve"))
    if (p.at("J_mean_deg").is_number() && p.at("delta_J_bar_deg").is_number())
      mj += f6(p.at("wheelbase_mm").get<double>()) + "," + f6(p.at("J_mean_deg").get<double>()) + "," +
            f6(p.at("delta_J_bar_deg").get<double>()) + "," + p.at("status").get<std::string>() + "\n";
  Figure fig;
  fig.name = "wheelbase_rmse";
  fig.title = "Body-centre RMSE against wheelbase on the " + fixed(wb.at("tread_mm").get<double>(), 0) + " x " +
              fixed(wb.at("riser_mm").get<double>(), 0) + " mm stair";
  fig.caption = "Kinematic RMSE of the body centre over one steady cycle (1 mm sweep), the paper's 460, 510 and 560 mm "
                "(510 interpolated on the sweep) and the NLopt optimum; on the right axis the MuJoCo climb's "
                "Delta-J-bar (dynamic J range per spoke cycle while every hub is on the flight) at the paper's three "
                "wheelbases and on the simulated sweep (" + std::to_string(sim.at("wheelbase").at("curve").size()) +
                " wheelbases; runs without a whole cycle on the flight are left out).";
  fig.data = {{fig.name + ".csv", csv}, {fig.name + "_marks.csv", mk}, {fig.name + "_mujoco.csv", mj}};
  fig.svg = io::run_gnuplot(
      gp_header(760, 480) +
          gp_axes("wheelbase (mm)", "body-centre RMSE (mm)", "MuJoCo Delta J-bar (deg)") + "set key below\n" + labels +
          "plot '" + fig.name + ".csv' skip 1 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'RMSE (kinematic)', \\\n  '" +
          fig.name + "_marks.csv' skip 1 using 2:3 with points pt 7 ps 1.3 lc rgb '#d62728' title '460 / 510 / 560 mm and optimum', \\\n  '" +
          fig.name + "_mujoco.csv' skip 1 using 1:3 axes x1y2 with linespoints pt 5 dt 2 lc rgb '#2ca02c' title 'MuJoCo Delta J-bar'\n",
      fig.data);
  return fig;
}

Figure fig_phase(const nlohmann::json& wb) {
  const auto& pd = wb.at("phase_difference");
  std::string csv = "cycle_fraction,front_wheel_deg,rear_wheel_deg,phase_difference_deg,body_pitch_deg\n";
  for (const auto& p : pd.at("series"))
    csv += f6(p.at("cycle_fraction").get<double>()) + "," + f6(p.at("front_wheel_deg").get<double>()) + "," +
           f6(p.at("rear_wheel_deg").get<double>()) + "," + f6(p.at("phase_difference_deg").get<double>()) + "," +
           f6(p.at("body_pitch_deg").get<double>()) + "\n";
  Figure fig;
  fig.name = "phase_difference";
  fig.title = "Front-rear wheel phase difference over a steady cycle (wheelbase " +
              f1(pd.at("wheelbase_mm").get<double>()) + " mm)";
  fig.caption = "Front minus rear wheel angle over one steady 120-deg cycle of the front wheel (both wheels on the "
                "same no-slip trajectory), with the body pitch on the right axis.";
  fig.data = {{fig.name + ".csv", csv}};
  fig.svg = io::run_gnuplot(
      gp_header(760, 400) +
          gp_axes("fraction of the steady cycle", "phase difference (deg)", "body pitch (deg)") + "set key center top\n"
          "plot '" + fig.name + ".csv' skip 1 using 1:4 with lines lw 2 lc rgb '#1f77b4' title 'front - rear', \\\n  '" +
          fig.name + ".csv' skip 1 using 1:5 axes x1y2 with lines dt 2 lc rgb '#7f7f7f' title 'body pitch'\n",
      fig.data);
  return fig;
}

Figure fig_rod_theta(const Robot& robot, const nlohmann::json& mapping) {
  const RimTriangle t = rim_triangle(robot);
  const auto& fit = mapping.at("linear_fit");
  const double slope = fit.at("slope_deg_per_mm").get<double>(), icpt = fit.at("intercept_deg").get<double>();
  std::string csv = "rod_mm,theta_trans_deg,fit_deg,deviation_deg\n";
  const int n = static_cast<int>(std::lround((t.open_rod_mm - t.closed_rod_mm) / 0.25));
  for (int i = 0; i <= n; ++i) {
    const double l = t.closed_rod_mm + 0.25 * i;
    const auto th = theta_trans_rad(t, l);
    if (!th) continue;
    const double deg = rad_to_deg(*th), lin = slope * l + icpt;
    csv += f6(l) + "," + f6(deg) + "," + f6(lin) + "," + f6(deg - lin) + "\n";
  }
  Figure fig;
  fig.name = "rod_theta";
  fig.title = "SWhegPro push-rod length to rim angle theta_trans, with the linear fit";
  fig.caption = "Exact two-circle mapping over the stroke, the Ceres line fit of the rim_mapping study (slope " +
                fixed(slope, 4) + " deg/mm) and its deviation on the right axis (largest " +
                fixed(fit.at("max_deviation_deg").get<double>(), 3) + " deg).";
  fig.data = {{fig.name + ".csv", csv}};
  fig.svg = io::run_gnuplot(
      gp_header(760, 400) +
          gp_axes("push-rod length (mm)", "rim angle θ_{trans} (deg)", "exact - fit (deg)") + "set key left top\n"
          "plot '" + fig.name + ".csv' skip 1 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'exact', \\\n  '" +
          fig.name + ".csv' skip 1 using 1:3 with lines dt 2 lc rgb '#d62728' title 'linear fit', \\\n  '" +
          fig.name + ".csv' skip 1 using 1:4 axes x1y2 with lines lc rgb '#2ca02c' title 'deviation'\n",
      fig.data);
  return fig;
}

Figure fig_tradeoff(const nlohmann::json& rim) {
  std::string csv = "max_radius_limit_mm,objective_mm,leg_max_radius_mm,feasible\n";
  for (const auto& p : rim.at("tradeoff").at("points"))
    csv += f6(p.at("max_radius_limit_mm").get<double>()) + "," + f6(p.at("objective_mm").get<double>()) + "," +
           f6(p.at("leg_max_radius_mm").get<double>()) + "," + (p.at("feasible").get<bool>() ? "1" : "0") + "\n";
  Figure fig;
  fig.name = "rim_tradeoff";
  fig.title = "SWhegPro rim trade-off: best compliant arc against the leg's maximum-radius limit";
  fig.caption = "Each point is an NLopt COBYLA optimum of the compliant rim arc AC under the named constraints, with "
                "the maximum-radius limit swept.";
  fig.data = {{fig.name + ".csv", csv}};
  fig.svg = io::run_gnuplot(
      gp_header(760, 400) +
          gp_axes("maximum-radius limit (mm)", "compliant arc AC (mm)") + "set key left top\n"
          "plot '" + fig.name + ".csv' skip 1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'best AC'\n",
      fig.data);
  return fig;
}

std::vector<Figure> fig_swheg_logs(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> logs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".csv") logs.push_back(e.path());
  std::sort(logs.begin(), logs.end());
  std::vector<Figure> out;
  for (const auto& p : logs) {
    const io::AttitudeLog log = io::read_attitude_log(p.string());
    const std::vector<double> J = cost_series_rad(log.samples, YawReference::Mean);
    std::string csv = "t_s,J_deg\n";
    for (std::size_t i = 0; i < J.size(); ++i)
      csv += fixed(static_cast<double>(i) / 100.0, 2) + "," + f6(rad_to_deg(J[i])) + "\n";
    std::string stem = p.stem().string();
    std::string lower = stem;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    Figure fig;
    fig.name = "swheg_J_" + lower;
    fig.title = "SWheg log " + stem + ": smoothness cost J over time";
    fig.caption = "J = sqrt(roll^2 + pitch^2 + yaw^2) of each IMU sample (yaw from its mean heading), 100 Hz, from " +
                  p.filename().string() + ".";
    fig.data = {{fig.name + ".csv", csv}};
    fig.svg = io::run_gnuplot(gp_header(760, 320) +
                                  gp_axes("time (s)", "J (deg)") + "set key off\n"
                                  "plot '" + fig.name + ".csv' skip 1 using 1:2 with lines lc rgb '#1f77b4'\n",
                              fig.data);
    out.push_back(std::move(fig));
  }
  return out;
}

// ------------------------------------------------------------------ replays (issue 23)

/// Report replays keep one kinematic frame per degree of wheel angle and 25 MuJoCo frames per
/// second of simulated time (a quarter of the 100 Hz samples), numbers to 0.001 (mm, deg, s):
/// smooth to watch, a fraction of the size.
constexpr std::size_t kReportClimbStride = 4;   // the climb samples every 0.25 deg
constexpr std::size_t kReportSimStride = 4;
constexpr int kReportDecimals = 3;

/// The MuJoCo run of the study, again, with recording: the request from its settings block.
io::Replay report_sim_replay(const Robot& robot, const std::string& id, const nlohmann::json& summary) {
  const auto& st = summary.at("settings");
  sim::SimRequest q;
  q.stair = {st.at("tread_mm").get<double>(), st.at("riser_mm").get<double>(), st.at("steps").get<int>()};
  q.extension_mm = st.at("extension_mm").get<double>();
  q.wheelbase_mm = st.at("wheelbase_mm").get<double>();
  q.speed_rad_s = st.at("speed_rad_s").get<double>();
  q.duration_s = st.at("duration_s").get<double>();
  q.record = true;
  const sim::SimResult run = sim::simulate(robot, q);
  if (run.status != summary.at("status").get<std::string>() || run.time_s != summary.at("time_s").get<double>())
    throw std::runtime_error("figures: the replayed MuJoCo run " + id + " ends " + run.status + " at " + f2(run.time_s) +
                             " s, the study's " + summary.at("status").get<std::string>() + " at " +
                             f2(summary.at("time_s").get<double>()) + " s");
  return io::with_at_most_decimals(io::every_nth_frame(sim_replay(robot, run, id), kReportSimStride), kReportDecimals);
}

std::vector<ReplaySection> stair_replays(const Robot& pro3, const nlohmann::json& sim) {
  struct Job {
    std::string id;
    double tread_mm, riser_mm;
    const nlohmann::json* summary;
  };
  std::vector<Job> jobs;
  for (const auto& row : sim.at("stairs")) {
    const std::string id = row.at("id").get<std::string>();
    jobs.push_back({id, row.at("tread_mm").get<double>(), row.at("riser_mm").get<double>(), &sim.at("runs").at("stair_" + id)});
  }
  // Both cores: job 2k is stair k's kinematic climb, 2k + 1 its MuJoCo run.
  auto replays = parallel_map<io::Replay>(2 * jobs.size(), [&](std::size_t t) {
    const Job& j = jobs[t / 2];
    const auto& st = j.summary->at("settings");
    if (t % 2 == 1) return report_sim_replay(pro3, "replay-" + j.id + "-mujoco", *j.summary);
    // The flight MuJoCo climbs: the same steps, each simulated, and the landing.
    StairProfile flight;
    flight.tread_mm = j.tread_mm;
    flight.riser_mm = j.riser_mm;
    flight.steps = st.at("steps").get<int>();
    const ClimbResult climb =
        simulate_climb(pro3_wheel_for(pro3, st.at("extension_mm").get<double>()), flight,
                       pro3_climb_options(pro3, j.tread_mm, j.riser_mm, ContactModel::Friction, std::nullopt, false));
    ClimbReplayOptions o;
    o.id = "replay-" + j.id + "-kinematic";
    o.robot = pro3.name;
    o.wheelbase_mm = st.at("wheelbase_mm").get<double>();
    o.wheel_speed_rad_s = st.at("speed_rad_s").get<double>();
    return io::with_at_most_decimals(io::every_nth_frame(climb_replay(climb, o), kReportClimbStride), kReportDecimals);
  });
  std::vector<ReplaySection> out;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    ReplaySection s;
    s.id = "replays-" + j.id;
    s.heading = "Stair " + j.id + " (" + fixed(j.tread_mm, 0) + " x " + fixed(j.riser_mm, 0) + " mm): kinematic climb beside MuJoCo";
    s.caption = "Left, the kinematic climb of the same flight (friction contact model, every step and the landing) with "
                "both wheels on its trajectory; right, the sim_stairs study's MuJoCo run, run again with its state "
                "recorded. Fully opened wheels, the robot's wheelbase, the same wheel speed.";
    s.replays = {std::move(replays[2 * k]), std::move(replays[2 * k + 1])};
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<ReplaySection> make_replays(const nlohmann::json& results, const Robot& pro3, const Robot& pro) {
  std::vector<ReplaySection> out = stair_replays(pro3, study_result(results, "sim_stairs"));
  ReplaySection stroke;
  stroke.id = "replays-stroke";
  stroke.heading = "The wheels over their push-rod strokes";
  stroke.caption = "The SWhegPro3 wheel from the closed wheel to fully opened, and the SWhegPro module opening into the "
                   "S-leg: the exact outline at each push-rod position (the outline `export outline` writes).";
  stroke.replays = {stroke_replay(pro3, std::nullopt, std::nullopt, 61, "replay-swhegpro3-stroke"),
                    stroke_replay(pro, std::nullopt, std::nullopt, 61, "replay-swhegpro-stroke")};
  out.push_back(std::move(stroke));
  return out;
}

}  // namespace

FigureSet make_figures(const nlohmann::json& results, const std::string& swheg_logs_dir) {
  const Robot pro3 = io::load_robot("swhegpro3");
  const Robot pro = io::load_robot("swhegpro");
  const auto& rod = study_result(results, "rod_length");
  const auto& wb = study_result(results, "pro3_wheelbase");
  FigureSet set;
  set.figures.push_back(fig_pro3_outline(pro3));
  set.figures.push_back(fig_span(pro3, rod));
  set.figures.push_back(fig_climb(pro3, rod));
  const auto& climb = study_result(results, "pro3_climb");
  set.figures.push_back(fig_pro3_readings(climb));
  if (climb.contains("arc_root_sensitivity")) set.figures.push_back(fig_pro3_arc_placement(climb));
  set.figures.push_back(fig_wheelbase(wb, study_result(results, "sim_stairs")));
  set.figures.push_back(fig_phase(wb));
  set.figures.push_back(fig_rod_theta(pro, study_result(results, "rim_mapping")));
  set.figures.push_back(fig_sleg(pro));
  set.figures.push_back(fig_tradeoff(study_result(results, "rim_compliance")));
  set.replays = make_replays(results, pro3, pro);
  for (auto& f : swhegpro_sim_figures(study_result(results, "swhegpro_sim"))) set.figures.push_back(std::move(f));
  for (auto& f : design::design_figures(results)) set.figures.push_back(std::move(f));
  std::error_code ec;
  if (!swheg_logs_dir.empty() && std::filesystem::is_directory(swheg_logs_dir, ec)) {
    for (auto& f : fig_swheg_logs(swheg_logs_dir)) set.figures.push_back(std::move(f));
  } else {
    set.notes.push_back("The SWheg J(t) figures are left out: the IMU logs folder `../shared/data/swheg-logs` is absent.");
  }
  return set;
}

void write_figures(const FigureSet& set, const std::string& dir) {
  io::ensure_directory(dir);
  for (const auto& f : set.figures) {
    io::write_file_atomic(dir + "/" + f.name + ".svg", f.svg);
    for (const auto& [name, content] : f.data) io::write_file_atomic(dir + "/" + name, content);
  }
}

void write_replay_data(const FigureSet& set, const std::string& dir) {
  io::ensure_directory(dir);
  for (const auto& section : set.replays)
    for (const auto& r : section.replays) io::write_file_atomic(dir + "/" + r.id + ".csv", io::replay_table_csv(r.table));
}

}  // namespace wheelleg
