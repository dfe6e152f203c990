#include "wheelleg/io/attitude_log.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/json_reader.hpp"

namespace wheelleg::io {

namespace {
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') out.push_back(cur), cur.clear();
    else if (c != '\r') cur += c;
  }
  out.push_back(cur);
  return out;
}
}  // namespace

AttitudeLog parse_attitude_log(std::string_view text, const std::string& path) {
  AttitudeLog log;
  log.path = path;
  auto fail = [&](std::size_t line_no, const std::string& what) -> void {
    throw InputError(path + ": line " + std::to_string(line_no) + ": " + what);
  };
  std::size_t pos = 0, line_no = 0;
  auto next_line = [&](std::string& line) {
    if (pos >= text.size()) return false;
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    line.assign(text.substr(pos, nl - pos));
    pos = nl + 1;
    ++line_no;
    return true;
  };
  std::string line;
  if (!next_line(line)) throw InputError(path + ": empty file, expected a header row");
  auto header = split_csv_line(line);
  auto column = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    return std::nullopt;
  };
  auto yaw = column("yaw"), pitch = column("pitch"), roll = column("roll"), cost = column("cost");
  for (const char* need : {"yaw", "pitch", "roll"})
    if (!column(need)) fail(1, std::string("missing column '") + need + "'");
  while (next_line(line)) {
    if (line.empty() || line == "\r") continue;
    auto cells = split_csv_line(line);
    // A row with more cells than the header is most often a comma decimal ("0,5"): the
    // separator is a comma, so it would silently shift every column.
    if (cells.size() != header.size())
      fail(line_no, std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()) +
                        " (a comma used as a decimal point?)");
    auto num = [&](std::size_t idx, const char* name, double lo, double hi, const char* what) {
      const std::string& s = cells[idx];
      const std::string shown = s.size() > 40 ? s.substr(0, 37) + "..." : s;
      double v = 0;
      auto res = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(v))
        fail(line_no, std::string("column '") + name + "': expected a finite number, got \"" + shown + "\"");
      if (v < lo || v > hi)
        fail(line_no, std::string("column '") + name + "': " + shown + " is outside [" + format_number(lo, 6) + ", " +
                          format_number(hi, 6) + "] (" + what + ")");
      return v;
    };
    constexpr const char* kTilt = "an attitude angle in rad, at most one turn";
    if (log.samples.size() >= kMaxAttitudeSamples)
      fail(line_no, "more than " + std::to_string(kMaxAttitudeSamples) + " samples (the limit of a log)");
    log.samples.push_back({num(*roll, "roll", -kMaxTiltAngle_rad, kMaxTiltAngle_rad, kTilt),
                           num(*pitch, "pitch", -kMaxTiltAngle_rad, kMaxTiltAngle_rad, kTilt),
                           num(*yaw, "yaw", -kMaxYawAngle_rad, kMaxYawAngle_rad, "a heading in rad, at most 10,000 turns unwrapped")});
    if (cost) log.logged_cost.push_back(num(*cost, "cost", 0, kMaxLoggedCost, "1000 (pitch^2 + roll^2), angles in rad"));
  }
  if (log.samples.empty()) throw InputError(path + ": no samples after the header row");
  return log;
}

AttitudeLog read_attitude_log(const std::string& path) {
  return parse_attitude_log(read_text_file(path), path);
}

std::string attitude_log_csv(const std::vector<AttitudeSample>& samples) {
  std::string out = "cost,yaw,pitch,roll\n";
  out.reserve(samples.size() * 80 + out.size());
  auto num = [](double v) { return nlohmann::json(v).dump(); };  // shortest round-trip form
  for (const auto& s : samples)
    out += num(swheg_logged_cost(s)) + ',' + num(s.yaw_rad) + ',' + num(s.pitch_rad) + ',' + num(s.roll_rad) + '\n';
  return out;
}

}  // namespace wheelleg::io
