#include "wheelleg/io/attitude_log.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"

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

AttitudeLog read_attitude_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file for reading");
  AttitudeLog log;
  log.path = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file, expected a header row");
  auto header = split_csv_line(line);
  auto column = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    return std::nullopt;
  };
  auto yaw = column("yaw"), pitch = column("pitch"), roll = column("roll"), cost = column("cost");
  for (const char* need : {"yaw", "pitch", "roll"})
    if (!column(need)) throw InputError(path + ": line 1: missing column '" + need + "'");
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    auto cells = split_csv_line(line);
    auto num = [&](std::size_t idx, const char* name) {
      if (idx >= cells.size())
        throw InputError(path + ": line " + std::to_string(line_no) + ": column '" + name + "': missing");
      const std::string& s = cells[idx];
      char* end = nullptr;
      double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
        throw InputError(path + ": line " + std::to_string(line_no) + ": column '" + name +
                         "': expected a finite number, got \"" + s + "\"");
      return v;
    };
    log.samples.push_back({num(*roll, "roll"), num(*pitch, "pitch"), num(*yaw, "yaw")});
    if (cost) log.logged_cost.push_back(num(*cost, "cost"));
  }
  if (log.samples.empty()) throw InputError(path + ": no samples after the header row");
  return log;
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
