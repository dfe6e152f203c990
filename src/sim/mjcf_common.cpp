#include "wheelleg/sim/mjcf_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::sim {

namespace {
constexpr double kMmToM = 1e-3;
/// Samples per chain piece and per exact part when measuring the deviation.
constexpr int kDeviationSamples = 64;

double distance_to_pieces(planar::Vec2 p, const std::vector<planar::Segment>& pieces) {
  double best = INFINITY;
  for (const auto& s : pieces) best = std::min(best, planar::distance(p, s));
  return best;
}
}  // namespace

void check_stair(const StairScene& s, const std::string& tread_flag, const std::string& riser_flag,
                 const std::string& steps_flag) {
  auto range = [](double lo, double hi) {
    return "[" + io::format_number(lo) + ", " + io::format_number(hi) + "] mm";
  };
  if (!(s.tread_mm >= kMinStairTread_mm && s.tread_mm <= kMaxSceneTread_mm))
    throw InputError(tread_flag + ": expected a tread in " + range(kMinStairTread_mm, kMaxSceneTread_mm) + ", got " +
                     io::format_number(s.tread_mm) + " (" + kStairLimitsReason + ")");
  if (!(s.riser_mm >= kMinStairRiser_mm && s.riser_mm <= kMaxStairRiser_mm))
    throw InputError(riser_flag + ": expected a riser in " + range(kMinStairRiser_mm, kMaxStairRiser_mm) + ", got " +
                     io::format_number(s.riser_mm) + " (" + kStairLimitsReason + ")");
  if (s.steps < 0 || s.steps > kMaxStairSteps)
    throw InputError(steps_flag + ": expected 0 to " + std::to_string(kMaxStairSteps) + " steps, got " + std::to_string(s.steps));
}

std::string mjcf_num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v == 0 ? 0.0 : v);
  return buf;
}
std::string mjcf_m(double mm) { return mjcf_num(mm * kMmToM); }

double hull_perimeter_mm(std::vector<planar::Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](planar::Vec2 a, planar::Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return 0;
  std::vector<planar::Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && planar::cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && planar::cross(h[k - 1] - h[k - 2], pts[i - 1] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  double per = 0;
  for (std::size_t i = 0; i < h.size(); ++i) per += planar::norm(h[(i + 1) % h.size()] - h[i]);
  return per;
}

// Notes section 14 (SWhegPro3 spokes) and section 18 (SWhegPro half-rims): exact arcs as
// chords of bounded sagitta, links whole, every piece a capsule.
CapsuleChain capsule_chain(const std::vector<ChainPart>& parts, double capsule_radius_mm, double max_sagitta_mm) {
  if (!(capsule_radius_mm > 0) || !(max_sagitta_mm > 0))
    throw std::invalid_argument("capsule_chain: capsule radius and chord tolerance must be positive");
  CapsuleChain c;
  c.capsule_radius_mm = capsule_radius_mm;
  std::vector<int> chords(parts.size(), 0);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const ChainPart& part = parts[p];
    if (part.link) c.pieces.push_back(*part.link);
    if (!part.arc) continue;
    const planar::Arc& a = *part.arc;
    if (!(a.radius_mm > 0)) throw std::invalid_argument("capsule_chain: an arc needs a positive radius");
    // A chord of angle t has sagitta r (1 - cos(t / 2)).
    const double max_chord_angle = 2.0 * std::acos(std::max(-1.0, 1.0 - max_sagitta_mm / a.radius_mm));
    const int n = std::max(1, static_cast<int>(std::ceil(a.sweep_rad / max_chord_angle - 1e-12)));
    chords[p] = n;
    c.arc_chords = std::max(c.arc_chords, n);
    for (int i = 0; i < n; ++i) {
      const double a0 = a.start_rad + a.sweep_rad * i / n;
      const double a1 = a.start_rad + a.sweep_rad * (i + 1) / n;
      c.pieces.push_back({a.point_at(a0), a.point_at(a1)});
    }
  }
  // Deviation both ways: exact outline -> chain and chain -> exact outline, sampled.
  double dev = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (!parts[p].arc) continue;
    const planar::Arc& a = *parts[p].arc;
    const int n = kDeviationSamples * chords[p];
    for (int i = 0; i <= n; ++i) dev = std::max(dev, distance_to_pieces(a.point_at(a.start_rad + a.sweep_rad * i / n), c.pieces));
  }
  for (const auto& piece : c.pieces) {
    for (int i = 0; i <= kDeviationSamples; ++i) {
      const planar::Vec2 q = piece.a + (static_cast<double>(i) / kDeviationSamples) * (piece.b - piece.a);
      double best = INFINITY;
      for (const auto& part : parts) {
        if (part.arc) best = std::min(best, planar::distance(q, *part.arc));
        if (part.link) best = std::min(best, planar::distance(q, *part.link));
      }
      dev = std::max(dev, best);
    }
  }
  c.max_deviation_mm = dev;
  std::vector<planar::Vec2> pts;
  double lowest = 0, reach = 0;
  for (const auto& p : c.pieces) {
    for (planar::Vec2 v : {p.a, p.b}) {
      pts.push_back(v);
      lowest = std::min(lowest, v.y);
      reach = std::max(reach, planar::norm(v));
    }
  }
  // The capsules are the chain swept by a disc: the hull perimeter grows by 2 pi rho.
  c.hull_perimeter_mm = hull_perimeter_mm(pts) + 2.0 * kPi * c.capsule_radius_mm;
  c.max_radius_mm = reach + c.capsule_radius_mm;
  c.lowest_point_mm = -lowest + c.capsule_radius_mm;
  return c;
}

double chain_lowest_z_mm(const CapsuleChain& c, double angle_rad) {
  // A positive hinge angle about +y turns the planar outline clockwise (rolling forward).
  const double cs = std::cos(-angle_rad), sn = std::sin(-angle_rad);
  double low = INFINITY;
  for (const auto& p : c.pieces)
    for (planar::Vec2 v : {p.a, p.b}) low = std::min(low, planar::rotate_cs(v, cs, sn).y);
  return low - c.capsule_radius_mm;
}

std::string mjcf_head(const DynamicsParams& dyn, double friction) {
  std::ostringstream x;
  x << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  x << "  <option timestep=\"" << mjcf_num(dyn.timestep_s) << "\" gravity=\"0 0 " << mjcf_num(-kGravity_m_s2)
    << "\" integrator=\"Euler\" cone=\"pyramidal\"/>\n";
  x << "  <size njmax=\"600\" nconmax=\"150\"/>\n";
  x << "  <default>\n    <geom condim=\"3\" friction=\"" << mjcf_num(friction) << " 0 0\" solref=\""
    << mjcf_num(dyn.contact_time_constant_s) << ' ' << mjcf_num(dyn.contact_damping_ratio) << "\" solimp=\""
    << mjcf_num(dyn.contact_impedance_min) << ' ' << mjcf_num(dyn.contact_impedance_max) << ' '
    << mjcf_m(dyn.contact_impedance_width_mm) << "\"/>\n  </default>\n";
  return x.str();
}

std::string mjcf_capsule(const std::string& name, const planar::Segment& s, double radius_mm, const std::string& indent) {
  std::ostringstream x;
  x << indent << "<geom name=\"" << name << "\" type=\"capsule\" contype=\"1\" conaffinity=\"0\" size=\"" << mjcf_m(radius_mm)
    << "\" fromto=\"" << mjcf_m(s.a.x) << " 0 " << mjcf_m(s.a.y) << ' ' << mjcf_m(s.b.x) << " 0 " << mjcf_m(s.b.y) << "\"/>\n";
  return x.str();
}

std::string box_diaginertia(double mass_kg, double length_mm, double width_mm, double height_mm) {
  const double l = length_mm * kMmToM, w = width_mm * kMmToM, h = height_mm * kMmToM;
  return mjcf_num(mass_kg / 12 * (w * w + h * h)) + ' ' + mjcf_num(mass_kg / 12 * (l * l + h * h)) + ' ' +
         mjcf_num(mass_kg / 12 * (l * l + w * w));
}

std::string stair_strips_xml(const StairScene& s, double first_riser_x_mm, double landing_mm, double track_mm,
                             double lane_half_mm, const std::string& extra, std::vector<double>& riser_x_mm) {
  // Each step is a slab (riser high, from (k-1) H to k H; the hollow below is enclosed by
  // the lower slabs) cut along y into strips: one under each wheel plane and one between
  // them under the body, each in its own static body. Same surface as one wide box, but
  // MuJoCo's body-level broadphase then skips the strips far from a wheel (notes section 14).
  const double inner_half_y = 0.5 * track_mm - lane_half_mm;
  struct Strip { const char* name; double y_mm, half_y_mm; int conaffinity; };
  std::vector<Strip> strips = {{"left", 0.5 * track_mm, lane_half_mm, 1}, {"right", -0.5 * track_mm, lane_half_mm, 1}};
  if (inner_half_y > 0) strips.push_back({"middle", 0.0, inner_half_y, 2});
  std::ostringstream x;
  for (int k = 1; k <= s.steps; ++k) {
    const double x0 = first_riser_x_mm + (k - 1) * s.tread_mm;
    const double len = k < s.steps ? s.tread_mm : landing_mm;
    const double top = k * s.riser_mm;
    riser_x_mm.push_back(x0);
    for (const Strip& st : strips) {
      x << "    <body name=\"step_" << k << '_' << st.name << "\" pos=\"" << mjcf_m(x0 + len / 2) << ' ' << mjcf_m(st.y_mm) << ' '
        << mjcf_m(top - s.riser_mm / 2) << "\">\n      <geom name=\"step_" << k << '_' << st.name
        << "\" type=\"box\" contype=\"0\" conaffinity=\"" << st.conaffinity << "\" size=\"" << mjcf_m(len / 2) << ' '
        << mjcf_m(st.half_y_mm) << ' ' << mjcf_m(s.riser_mm / 2) << "\"" << extra << "/>\n    </body>\n";
    }
  }
  return x.str();
}

}  // namespace wheelleg::sim
