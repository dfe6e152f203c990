#include "wheelleg/io/replay_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/outline_writer.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::io {

// ---------------------------------------------------------------- table

ReplayColumn& ReplayTable::add_number(std::string name, std::string label, std::string unit, int decimals, bool readout) {
  if (decimals < 0 || decimals > 9) throw std::logic_error("replay: column " + name + ": decimals must be 0 to 9");
  ReplayColumn c;
  c.name = std::move(name);
  c.label = std::move(label);
  c.unit = std::move(unit);
  c.decimals = decimals;
  c.readout = readout;
  columns.push_back(std::move(c));
  return columns.back();
}

ReplayColumn& ReplayTable::add_label(std::string name, std::string label, bool readout) {
  ReplayColumn c;
  c.name = std::move(name);
  c.label = std::move(label);
  c.decimals = -1;
  c.readout = readout;
  columns.push_back(std::move(c));
  return columns.back();
}

const ReplayColumn& ReplayTable::column(const std::string& name) const {
  for (const auto& c : columns)
    if (c.name == name) return c;
  throw std::logic_error("replay: no column \"" + name + "\"");
}

bool ReplayTable::has(const std::string& name) const {
  return std::any_of(columns.begin(), columns.end(), [&](const ReplayColumn& c) { return c.name == name; });
}

namespace {
std::string cell_text(const ReplayColumn& c, std::size_t i) {
  if (c.is_label()) return c.labels[i];
  return c.numbers[i] ? fixed(*c.numbers[i], c.decimals) : std::string();
}
}  // namespace

std::string replay_table_csv(const ReplayTable& t) {
  std::string out;
  for (std::size_t k = 0; k < t.columns.size(); ++k) out += (k ? "," : "") + t.columns[k].name;
  out += "\n";
  const std::size_t n = t.rows();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      if (k) out += ',';
      out += cell_text(t.columns[k], i);
    }
    out += "\n";
  }
  return out;
}

// ---------------------------------------------------------------- shapes

ReplayShape2D ReplayShape2D::of(const Outline& o) {
  ReplayShape2D s;
  for (const auto& a : o.arcs) s.arcs.push_back(a.arc);
  for (const auto& g : o.segments) s.segments.push_back(g.segment);
  return s;
}

double ReplayShape2D::max_radius_mm() const {
  double r = 0;
  for (const auto& a : arcs) r = std::max(r, max_radius_from_origin(a));
  for (const auto& g : segments) r = std::max({r, planar::norm(g.a), planar::norm(g.b)});
  return r;
}

namespace {

struct Box {
  static constexpr double kBig = std::numeric_limits<double>::infinity();
  double x0 = kBig, y0 = kBig, x1 = -kBig, y1 = -kBig;
  void add(double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  void add(planar::Vec2 p) { add(p.x, p.y); }
  bool empty() const { return !(x1 >= x0); }
};

// Exact bounding box of a shape at the origin: segment ends, arc ends and the arc's axis
// extremes that lie on it.
void add_shape(Box& b, const ReplayShape2D& s) {
  for (const auto& g : s.segments) b.add(g.a), b.add(g.b);
  for (const auto& a : s.arcs) {
    b.add(a.start_point()), b.add(a.end_point());
    for (int q = 0; q < 4; ++q)
      if (a.contains_angle(q * kPi / 2)) b.add(a.point_at(q * kPi / 2));
  }
}

std::string shape_path(const ReplayShape2D& s) {
  std::string d;
  for (const auto& a : s.arcs) d += (d.empty() ? "" : " ") + svg_path_data(a);
  for (const auto& g : s.segments) d += (d.empty() ? "" : " ") + svg_path_data(g);
  return d;
}

/// A number rounded to `decimals` for the JSON (plain geometry, not table data).
double rounded(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  const double r = std::round(v * s) / s;
  return r == 0 ? 0.0 : r;  // no "-0.0"
}

// ---------------------------------------------------------------- encoding

constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;

/// The integer value * 10^decimals of the text io::fixed prints ("-12.250000" -> -12250000).
std::int64_t scaled_integer(double v, int decimals, const std::string& column) {
  if (!std::isfinite(v)) throw std::logic_error("replay: column " + column + ": a non-finite value");
  const std::string text = fixed(v, decimals);
  std::int64_t q = 0;
  bool negative = false;
  for (char ch : text) {
    if (ch == '-') negative = true;
    else if (ch >= '0' && ch <= '9') {
      q = q * 10 + (ch - '0');
      if (q > kMaxExactInteger) throw std::logic_error("replay: column " + column + ": " + text + " is too large to encode");
    }
  }
  return negative ? -q : q;
}

/// Delta coding of integer cells with runs of equal deltas as [count, delta]; null cells kept.
nlohmann::json delta_runs(const std::vector<std::optional<std::int64_t>>& cells) {
  nlohmann::json out = nlohmann::json::array();
  std::int64_t prev = 0;
  std::size_t i = 0;
  while (i < cells.size()) {
    if (!cells[i]) {
      out.push_back(nullptr);
      ++i;
      continue;
    }
    const std::int64_t d = *cells[i] - prev;
    std::size_t run = 1;
    std::int64_t last = *cells[i];
    while (i + run < cells.size() && cells[i + run] && *cells[i + run] - last == d) last = *cells[i + run], ++run;
    if (run >= 3) {
      out.push_back(nlohmann::json::array({run, d}));
    } else {
      out.push_back(d);
      run = 1;
      last = *cells[i];
    }
    prev = last;
    i += run;
  }
  return out;
}

nlohmann::json encode_column(const ReplayColumn& c) {
  nlohmann::json j = {{"name", c.name}, {"label", c.label}, {"unit", c.unit}, {"decimals", c.decimals}, {"readout", c.readout}};
  std::vector<std::optional<std::int64_t>> cells;
  cells.reserve(c.size());
  if (c.is_label()) {
    std::vector<std::string> labels;
    for (const auto& s : c.labels) {
      if (s.empty()) {
        cells.emplace_back();
        continue;
      }
      auto it = std::find(labels.begin(), labels.end(), s);
      if (it == labels.end()) it = labels.insert(labels.end(), s);
      cells.emplace_back(static_cast<std::int64_t>(it - labels.begin()));
    }
    j["labels"] = labels;
  } else {
    for (const auto& v : c.numbers)
      cells.push_back(v ? std::optional<std::int64_t>(scaled_integer(*v, c.decimals, c.name)) : std::nullopt);
  }
  j["d"] = delta_runs(cells);
  return j;
}

nlohmann::json encode_codes(const std::vector<int>& codes) {
  std::vector<std::optional<std::int64_t>> cells;
  cells.reserve(codes.size());
  for (int k : codes) cells.push_back(k < 0 ? std::nullopt : std::optional<std::int64_t>(k));
  return delta_runs(cells);
}

// ---------------------------------------------------------------- checks

void require(bool ok, const std::string& what) {
  if (!ok) throw std::logic_error("replay: " + what);
}

void require_column(const Replay& r, const std::string& name, const std::string& who) {
  if (!name.empty()) require(r.table.has(name), who + " refers to a missing column \"" + name + "\"");
}

bool valid_id(const std::string& id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_';
  });
}

void validate_2d(const Replay& r, const ReplayScene2D& s) {
  const std::size_t n = r.frames();
  for (const auto& l : s.layers) {
    require(l.shapes.size() == 1 || l.shapes.size() == n, "layer " + l.name + ": one shape, or one per frame");
    require(l.x_column.empty() == l.y_column.empty(), "layer " + l.name + ": x and y columns go together");
    for (const auto* c : {&l.x_column, &l.y_column, &l.angle_column}) require_column(r, *c, "layer " + l.name);
  }
  for (const auto& m : s.markers) {
    require(m.category.size() == n, "markers " + m.name + ": one category per frame");
    for (int k : m.category) require(k < static_cast<int>(m.categories.size()), "markers " + m.name + ": category out of range");
    require_column(r, m.x_column, "markers " + m.name);
    require_column(r, m.y_column, "markers " + m.name);
  }
  require_column(r, s.follow_x_column, "follow view");
  require_column(r, s.follow_y_column, "follow view");
}

void validate_3d(const Replay& r, const ReplayScene3D& s) {
  for (const auto& g : s.geoms)
    require(g.body >= -1 && g.body < static_cast<int>(s.bodies.size()), "a geom names body " + std::to_string(g.body));
  for (const auto& b : s.bodies)
    for (const auto& c : b.columns) {
      require(!c.empty(), "body " + b.name + ": seven pose columns");
      require_column(r, c, "body " + b.name);
    }
  require(s.follow_body >= -1 && s.follow_body < static_cast<int>(s.bodies.size()), "follow body out of range");
}

}  // namespace

void validate_replay(const Replay& r) {
  require(valid_id(r.id), "id \"" + r.id + "\" must be letters, digits, '-' and '_'");
  const std::size_t n = r.frames();
  require(n >= 1, r.id + ": no frames");
  require(n <= kMaxReplayFrames, r.id + ": " + std::to_string(n) + " frames, more than " + std::to_string(kMaxReplayFrames));
  for (const auto& c : r.table.columns) {
    require(c.size() == n, r.id + ": column " + c.name + " is not one cell per frame");
    require(!c.name.empty() && c.name.find_first_of(",\"\r\n") == std::string::npos, r.id + ": column name \"" + c.name + "\"");
    std::size_t same = 0;
    for (const auto& d : r.table.columns) same += d.name == c.name;
    require(same == 1, r.id + ": two columns named " + c.name);
  }
  require(r.scene2d.has_value() != r.scene3d.has_value(), r.id + ": exactly one scene, 2-D or 3-D");
  require(r.start_frame < n, r.id + ": start frame beyond the last frame");
  const ReplayColumn& clock = r.table.column(r.clock.column);
  require(!clock.is_label() && r.clock.per_second > 0, r.id + ": the clock is a number column advancing at > 0 per second");
  for (std::size_t i = 0; i < n; ++i) {
    require(clock.numbers[i].has_value(), r.id + ": the clock has an empty cell");
    require(i == 0 || *clock.numbers[i] >= *clock.numbers[i - 1], r.id + ": the clock decreases at frame " + std::to_string(i));
  }
  for (const auto& p : r.plots)
    for (const auto& s : p.series) require_column(r, s.column, "plot " + p.title);
  if (r.scene2d) validate_2d(r, *r.scene2d);
  if (r.scene3d) validate_3d(r, *r.scene3d);
}

// ---------------------------------------------------------------- decimation

std::size_t stride_for(std::size_t frames, std::size_t max_frames) {
  if (max_frames < 2) throw std::logic_error("replay: at least two frames must be kept");
  if (frames <= max_frames) return 1;
  // Frames kept: ceil((frames - 1) / stride) + 1 (the last is always kept).
  std::size_t stride = (frames - 1 + (max_frames - 1) - 1) / (max_frames - 1);
  while ((frames - 1 + stride - 1) / stride + 1 > max_frames) ++stride;
  return stride;
}

Replay every_nth_frame(const Replay& r, std::size_t stride) {
  if (stride == 0) throw std::logic_error("replay: stride 0");
  Replay out = r;
  if (stride == 1) return out;
  const std::size_t n = r.frames();
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n; i += stride) keep.push_back(i);
  if (keep.back() != n - 1) keep.push_back(n - 1);
  auto pick = [&](const auto& v) {
    std::decay_t<decltype(v)> o;
    o.reserve(keep.size());
    for (std::size_t i : keep) o.push_back(v[i]);
    return o;
  };
  for (auto& c : out.table.columns) {
    if (c.is_label()) c.labels = pick(c.labels);
    else c.numbers = pick(c.numbers);
  }
  if (out.scene2d) {
    for (auto& l : out.scene2d->layers)
      if (l.shapes.size() == n && n > 1) l.shapes = pick(l.shapes);
    for (auto& m : out.scene2d->markers) m.category = pick(m.category);
  }
  std::size_t start = 0;
  while (start + 1 < keep.size() && keep[start + 1] <= r.start_frame) ++start;
  out.start_frame = start;
  out.notes.push_back("Decimated for size: one frame in " + std::to_string(stride) + " of the " + std::to_string(n) +
                      " computed, and the last (" + std::to_string(keep.size()) + " frames).");
  return out;
}

Replay with_at_most_decimals(const Replay& r, int max_decimals) {
  if (max_decimals < 0) throw std::logic_error("replay: max_decimals < 0");
  Replay out = r;
  bool changed = false;
  for (auto& c : out.table.columns) {
    if (c.is_label() || c.decimals <= max_decimals) continue;
    c.decimals = max_decimals;
    for (auto& v : c.numbers)
      if (v) v = std::stod(fixed(*v, max_decimals));
    changed = true;
  }
  if (changed) out.notes.push_back("Rounded for size: numbers to at most " + std::to_string(max_decimals) + " decimals.");
  return out;
}

// ---------------------------------------------------------------- the data object

namespace {

nlohmann::json scene2d_json(const Replay& r, const ReplayScene2D& s) {
  const std::size_t n = r.frames();
  Box box;
  nlohmann::json layers = nlohmann::json::array();
  for (const auto& l : s.layers) {
    nlohmann::json shapes = nlohmann::json::array();
    double radius = 0;
    for (const auto& sh : l.shapes) {
      shapes.push_back(shape_path(sh));
      radius = std::max(radius, sh.max_radius_mm());
    }
    if (l.x_column.empty()) {
      for (const auto& sh : l.shapes) add_shape(box, sh);
    } else {
      const auto& xs = r.table.column(l.x_column).numbers;
      const auto& ys = r.table.column(l.y_column).numbers;
      for (std::size_t i = 0; i < n; ++i)
        if (xs[i] && ys[i]) box.add(*xs[i] - radius, *ys[i] - radius), box.add(*xs[i] + radius, *ys[i] + radius);
    }
    layers.push_back({{"name", l.name}, {"stroke", l.stroke}, {"width", rounded(l.width_px, 3)}, {"dash", l.dash},
                      {"shapes", shapes}, {"x", l.x_column}, {"y", l.y_column}, {"angle", l.angle_column},
                      {"angle_sign", rounded(l.angle_sign, 9)}, {"angle_offset_deg", rounded(l.angle_offset_deg, 9)},
                      {"dot", rounded(l.origin_dot_px, 3)}});
  }
  nlohmann::json markers = nlohmann::json::array();
  for (const auto& m : s.markers) {
    const auto& xs = r.table.column(m.x_column).numbers;
    const auto& ys = r.table.column(m.y_column).numbers;
    for (std::size_t i = 0; i < n; ++i)
      if (m.category[i] >= 0 && xs[i] && ys[i]) box.add(*xs[i], *ys[i]);
    nlohmann::json cats = nlohmann::json::array();
    for (const auto& [name, colour] : m.categories) cats.push_back({name, colour});
    markers.push_back({{"name", m.name}, {"x", m.x_column}, {"y", m.y_column}, {"categories", cats},
                       {"category", encode_codes(m.category)}, {"trail", m.trail}, {"trail_px", rounded(m.trail_px, 3)},
                       {"current", m.current}});
  }
  if (box.empty()) box.add(-1, -1), box.add(1, 1);
  const double margin = 0.04 * std::max(box.x1 - box.x0, box.y1 - box.y0) + 10;
  // SVG coordinates: y down, i.e. (x, -y).
  nlohmann::json bounds = {rounded(box.x0 - margin, 3), rounded(-box.y1 - margin, 3), rounded(box.x1 - box.x0 + 2 * margin, 3),
                           rounded(box.y1 - box.y0 + 2 * margin, 3)};
  nlohmann::json follow = nullptr;
  if (!s.follow_x_column.empty())
    follow = {{"x", s.follow_x_column}, {"y", s.follow_y_column}, {"dx", rounded(s.follow_dx_mm, 3)},
              {"dy", rounded(s.follow_dy_mm, 3)}, {"width", rounded(s.follow_width_mm, 3)}};
  return {{"layers", layers}, {"markers", markers}, {"bounds", bounds}, {"follow", follow}};
}

nlohmann::json triple(const std::array<double, 3>& v, int decimals) {
  return {rounded(v[0], decimals), rounded(v[1], decimals), rounded(v[2], decimals)};
}
nlohmann::json quad(const std::array<double, 4>& v, int decimals) {
  return {rounded(v[0], decimals), rounded(v[1], decimals), rounded(v[2], decimals), rounded(v[3], decimals)};
}

nlohmann::json scene3d_json(const ReplayScene3D& s) {
  nlohmann::json geoms = nlohmann::json::array();
  for (const auto& g : s.geoms)
    geoms.push_back({{"type", g.type}, {"size", triple(g.size_mm, 3)}, {"pos", triple(g.pos_mm, 3)}, {"quat", quad(g.quat, 7)},
                     {"rgba", quad(g.rgba, 3)}, {"body", g.body}});
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& b : s.bodies) bodies.push_back({{"name", b.name}, {"columns", b.columns}});
  nlohmann::json legend = nlohmann::json::array();
  for (const auto& [label, colour] : s.legend) legend.push_back({label, colour});
  return {{"geoms", geoms}, {"bodies", bodies}, {"follow", s.follow_body}, {"skipped_geoms", s.skipped_geoms}, {"legend", legend}};
}

nlohmann::json plots_json(const Replay& r) {
  nlohmann::json plots = nlohmann::json::array();
  for (const auto& p : r.plots) {
    nlohmann::json series = nlohmann::json::array();
    for (const auto& s : p.series) series.push_back({{"column", s.column}, {"label", s.label}, {"colour", s.colour}});
    plots.push_back({{"title", p.title}, {"y_label", p.y_label}, {"series", series},
                     {"band", p.band ? nlohmann::json({rounded(p.band->first, 9), rounded(p.band->second, 9)}) : nlohmann::json(nullptr)},
                     {"band_label", p.band_label}});
  }
  return plots;
}

/// JSON text safe inside a <script> element: '<' only as \u003c (so neither "</script" nor
/// "<!--" can occur; JSON allows '<' only inside strings, where the escape means the same).
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string asset(const char* path) {
  const std::string text(builtin_file_or_throw(path));
  if (text.find("</script") != std::string::npos || text.find("</style") != std::string::npos)
    throw std::logic_error(std::string("replay asset ") + path + " would close its element early");
  return text;
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string replay_data_json(const Replay& r) {
  validate_replay(r);
  nlohmann::json columns = nlohmann::json::array();
  for (const auto& c : r.table.columns) columns.push_back(encode_column(c));
  nlohmann::json j = {{"format", "wheelleg.replay/1"},
                      {"id", r.id},
                      {"kind", r.scene2d ? "2d" : "3d"},
                      {"title", r.title},
                      {"clock", {{"column", r.clock.column}, {"per_second", rounded(r.clock.per_second, 9)}, {"note", r.clock.note}}},
                      {"pingpong", r.pingpong},
                      {"start_frame", r.start_frame},
                      {"table", {{"rows", r.frames()}, {"columns", columns}}},
                      {"plots", plots_json(r)}};
  if (r.scene2d) j["scene2d"] = scene2d_json(r, *r.scene2d);
  if (r.scene3d) j["scene3d"] = scene3d_json(*r.scene3d);
  return j.dump();
}

std::string replay_csp_meta() {
  // Nothing may load: no fetch, image, font, frame or worker; only the inline script and style.
  return "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
         "style-src 'unsafe-inline'; img-src data:\">\n";
}

std::string replay_assets(bool two_d, bool three_d) {
  std::string s = "<style>\n" + asset("src/io/replay/replay.css") + "</style>\n<script>\n" + asset("src/io/replay/replay_core.js");
  if (two_d) s += asset("src/io/replay/replay_2d.js");
  if (three_d) s += asset("src/io/replay/replay_3d.js");
  s += "WLReplay.start();\n</script>\n";
  return s;
}

std::string replay_element(const Replay& r) {
  const std::string data = script_safe(replay_data_json(r));
  std::string h = "<div class=\"wl-replay\" id=\"" + r.id + "\" tabindex=\"0\" data-kind=\"" + (r.scene2d ? "2d" : "3d") +
                  "\" data-frames=\"" + std::to_string(r.frames()) + "\">\n<p class=\"wl-title\">" + html_escape(r.title) +
                  "</p>\n";
  if (!r.subtitle.empty()) h += "<p class=\"wl-sub\">" + html_escape(r.subtitle) + "</p>\n";
  h += "<script type=\"application/json\" class=\"wl-data\">" + data + "</script>\n";
  h += "<noscript><p class=\"wl-sub\">This replay needs JavaScript; its data is in the CSV beside the page.</p></noscript>\n";
  if (!r.notes.empty()) {
    h += "<ul class=\"wl-notes\">\n";
    for (const auto& n : r.notes) h += "<li>" + html_escape(n) + "</li>\n";
    h += "</ul>\n";
  }
  h += "</div>\n";
  return h;
}

std::string replay_page(const Replay& r, const std::string& heading) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n" + replay_csp_meta() +
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" + html_escape(heading + ": " + r.title) +
         "</title>\n</head>\n<body class=\"wl-page\">\n<h1>" + html_escape(heading) + "</h1>\n" + replay_element(r) +
         "<p class=\"wl-help\">Space plays and pauses, the arrow keys step one frame (with Shift ten), Home and End jump "
         "to the ends; once the replay is clicked the mouse wheel zooms the view. The URL hash <code>#frame=N</code> "
         "or <code>#t=VALUE</code> (in the clock's unit) opens the replay at a frame, <code>&amp;play</code> starts "
         "it.</p>\n" +
         replay_assets(r.scene2d.has_value(), r.scene3d.has_value()) + "</body>\n</html>\n";
}

}  // namespace wheelleg::io
