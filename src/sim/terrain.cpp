#include "wheelleg/sim/terrain.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"

namespace wheelleg::sim {

namespace {

/// A heightfield's base reaches this far below its lowest point (MuJoCo's prisms need one).
constexpr double kFieldBase_mm = 10.0;

std::vector<std::string> split_colons(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = text.find(':', start);
    parts.push_back(text.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) return parts;
    start = p + 1;
  }
}

/// A plain decimal number filling the whole field ("300", "17.5"; no spaces, no inf/nan).
bool parse_plain_number(const std::string& t, double& out) {
  if (t.empty() || t.find_first_not_of("0123456789.+-eE") != std::string::npos) return false;
  try {
    std::size_t used = 0;
    out = std::stod(t, &used);
    return used == t.size() && std::isfinite(out);
  } catch (const std::logic_error&) {
    return false;
  }
}

/// The shortest text that reads back to exactly `v` ("300", "17.5").
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string terrain_usage() {
  return "expected flat, grass, pebbles[:SEED], uneven[:SEED], stair:TREAD:RISER:STEPS (mm, mm, 1-" +
         std::to_string(kMaxStairSteps) + ") or step:HEIGHT (mm)";
}

std::string geom_contact(const char* condim, double friction, double torsion, double roll_mm, const std::string& solref) {
  return " priority=\"1\" condim=\"" + std::string(condim) + "\" friction=\"" + mjcf_num(friction) + ' ' + mjcf_num(torsion) +
         ' ' + mjcf_m(roll_mm) + "\"" + (solref.empty() ? "" : " solref=\"" + solref + "\"");
}

/// A seeded heightfield (notes section 18) from x0 to x0 + length, centred on y = 0: grid
/// points every cell_mm, heights from field_heights_mm (point k = i ny + j, i along x, j
/// across), triangulated between points by MuJoCo. The elevations go to a binary file in
/// MuJoCo's custom hfield format (int32 nrow, int32 ncol, float32 data[nrow ncol], row r along
/// +y, column c along +x) that the MJCF names; MuJoCo rescales them to [0, 1] and maps that
/// onto [0, size z], so the geom sits at the lowest height and spans the highest minus it.
std::string field_xml(const RoughField& f, std::uint64_t seed, double x0, const std::string& contact, int conaffinity,
                      const std::string& file, TerrainLayout& out) {
  const std::size_t nx = static_cast<std::size_t>(std::ceil(f.length_mm / f.cell_mm - 1e-9)) + 1;
  const std::size_t ny = static_cast<std::size_t>(std::ceil(f.width_mm / f.cell_mm - 1e-9)) + 1;
  const std::vector<double> h = field_heights_mm(seed, nx * ny, f.height_max_mm);
  const double length = static_cast<double>(nx - 1) * f.cell_mm, width = static_cast<double>(ny - 1) * f.cell_mm;
  out.field_x0_mm = x0;
  out.field_x1_mm = x0 + length;
  out.field_half_width_mm = 0.5 * width;
  out.cell_mm = f.cell_mm;
  out.height_max_mm = f.height_max_mm;
  out.cells = nx * ny;
  double sum = 0, sum2 = 0, lo = h.front(), hi = h.front();
  for (double v : h) sum += v, sum2 += v * v, lo = std::min(lo, v), hi = std::max(hi, v);
  const double n = static_cast<double>(h.size());
  out.height_mean_mm = sum / n;
  out.height_rms_mm = std::sqrt(std::max(0.0, sum2 / n - out.height_mean_mm * out.height_mean_mm));
  out.highest_mm = hi;
  out.lowest_mm = lo;
  // MuJoCo's custom hfield file; rows along y.
  const std::int32_t nrow = static_cast<std::int32_t>(ny), ncol = static_cast<std::int32_t>(nx);
  std::string bytes(8 + 4 * nx * ny, '\0');
  std::memcpy(&bytes[0], &nrow, 4);
  std::memcpy(&bytes[4], &ncol, 4);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const float v = static_cast<float>(h[i * ny + j]);
      std::memcpy(&bytes[8 + 4 * (j * nx + i)], &v, 4);
    }
  out.files.emplace_back(file, std::move(bytes));
  const double span = std::max(hi - lo, 1e-3);  // MuJoCo needs a positive size
  out.asset_xml = "    <hfield name=\"field\" file=\"" + file + "\" size=\"" + mjcf_m(0.5 * length) + ' ' + mjcf_m(0.5 * width) + ' ' +
                  mjcf_m(span) + ' ' + mjcf_m(kFieldBase_mm) + "\"/>\n";
  return "    <geom name=\"field\" type=\"hfield\" hfield=\"field\" contype=\"0\" conaffinity=\"" + std::to_string(conaffinity) +
         "\" pos=\"" + mjcf_m(x0 + 0.5 * length) + " 0 " + mjcf_m(lo) + "\"" + contact + "/>\n";
}

const TerrainParams& require_terrains(const DynamicsParams& dyn) {
  if (!dyn.terrains) throw InputError("--robot: the robot file has no dynamics/terrains section, which this --terrain needs");
  return *dyn.terrains;
}

}  // namespace

std::string terrain_kind_name(TerrainKind k) {
  switch (k) {
    case TerrainKind::Flat: return "flat";
    case TerrainKind::Grass: return "grass";
    case TerrainKind::Pebbles: return "pebbles";
    case TerrainKind::Uneven: return "uneven";
    case TerrainKind::Stair: return "stair";
    case TerrainKind::Step: return "step";
  }
  return "flat";
}

std::string terrain_text(const TerrainSpec& t) {
  switch (t.kind) {
    case TerrainKind::Pebbles:
    case TerrainKind::Uneven: return terrain_kind_name(t.kind) + ":" + std::to_string(t.seed);
    case TerrainKind::Stair:
      return "stair:" + shortest(t.stair.tread_mm) + ":" + shortest(t.stair.riser_mm) + ":" + std::to_string(t.stair.steps);
    case TerrainKind::Step: return "step:" + shortest(t.stair.riser_mm);
    default: return terrain_kind_name(t.kind);
  }
}

TerrainSpec parse_terrain(const std::string& text, const std::string& flag) {
  const std::vector<std::string> f = split_colons(text);
  auto fail = [&]() -> TerrainSpec { throw InputError(flag + ": " + terrain_usage() + ", got \"" + text + "\""); };
  TerrainSpec t;
  const std::string& kind = f[0];
  if ((kind == "flat" || kind == "grass") && f.size() == 1) {
    t.kind = kind == "flat" ? TerrainKind::Flat : TerrainKind::Grass;
    return t;
  }
  if (kind == "pebbles" || kind == "uneven") {
    t.kind = kind == "pebbles" ? TerrainKind::Pebbles : TerrainKind::Uneven;
    if (f.size() == 1) return t;
    if (f.size() != 2 || f[1].empty() || f[1].size() > 10 || f[1].find_first_not_of("0123456789") != std::string::npos) return fail();
    const unsigned long long seed = std::stoull(f[1]);
    if (seed > 0xffffffffULL) throw InputError(flag + ": a seed in [0, 4294967295], got " + f[1]);
    t.seed = seed;
    return t;
  }
  if (kind == "stair" && f.size() == 4) {
    t.kind = TerrainKind::Stair;
    double steps = 0;
    if (!parse_plain_number(f[1], t.stair.tread_mm) || !parse_plain_number(f[2], t.stair.riser_mm) ||
        !parse_plain_number(f[3], steps) || steps != std::floor(steps) || steps < 1 || steps > kMaxStairSteps)
      return fail();
    t.stair.steps = static_cast<int>(steps);
    check_stair(t.stair, flag, flag, flag);
    return t;
  }
  if (kind == "step" && f.size() == 2) {
    t.kind = TerrainKind::Step;
    t.stair.steps = 1;
    if (!parse_plain_number(f[1], t.stair.riser_mm)) return fail();
    check_stair(t.stair, flag, flag, flag);
    return t;
  }
  return fail();
}

std::vector<double> field_heights_mm(std::uint64_t seed, std::size_t count, double height_max_mm) {
  std::mt19937_64 rng(seed);
  std::vector<double> h(count);
  for (auto& v : h) v = static_cast<double>(rng() >> 11) * 0x1.0p-53 * height_max_mm;
  return h;
}

// Paper, "Work Scenario Definition" and "Motion Smoothness on Ground": flat ground, pebbles,
// grass and solid uneven ground, and the stair test; properties assumed (notes section 18).
std::string terrain_xml(const TerrainSpec& spec, const DynamicsParams& dyn, double flat_friction, const SceneFrame& frame,
                        TerrainLayout& out) {
  out = TerrainLayout{};
  out.spec = spec;
  out.friction_coefficient = flat_friction;
  out.contact_time_constant_s = dyn.contact_time_constant_s;
  std::string contact = geom_contact("3", flat_friction, 0, 0, "");
  std::ostringstream x;
  if (spec.kind == TerrainKind::Grass) {
    const TerrainParams& t = require_terrains(dyn);
    out.friction_coefficient = t.grass_friction_coefficient;
    out.rolling_resistance_mm = t.grass_rolling_resistance_mm;
    out.contact_time_constant_s = t.grass_contact_time_constant_s;
    contact = geom_contact("6", t.grass_friction_coefficient, 0, t.grass_rolling_resistance_mm,
                           mjcf_num(t.grass_contact_time_constant_s) + ' ' + mjcf_num(dyn.contact_damping_ratio));
  }
  // The plane meets the robot's edges (1) and its body (2).
  x << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"3\"" << contact << "/>\n";
  if (is_rough(spec)) {
    const TerrainParams& t = require_terrains(dyn);
    const bool pebbles = spec.kind == TerrainKind::Pebbles;
    const RoughField& f = pebbles ? t.pebbles : t.uneven;
    out.friction_coefficient = f.friction_coefficient;
    const std::string c = geom_contact("3", f.friction_coefficient, 0, 0, "");
    // Under the whole robot, its body included (the plane beside and beyond it).
    x << field_xml(f, spec.seed, frame.rear_x_mm - dyn.approach_gap_mm, c, 3, frame.field_file, out);
  }
  if (has_risers(spec)) {
    const StairScene& s = spec.stair;
    out.slope_rad = spec.kind == TerrainKind::Stair ? std::atan2(s.riser_mm, s.tread_mm) : 0.0;
    x << stair_strips_xml(s, frame.front_x_mm + dyn.approach_gap_mm, dyn.landing_length_mm, frame.track_mm, frame.lane_half_mm,
                          contact, out.riser_x_mm);
  }
  return x.str();
}

}  // namespace wheelleg::sim
