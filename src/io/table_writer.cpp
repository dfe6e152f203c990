#include "wheelleg/io/table_writer.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"

namespace wheelleg::io {

TableFormat parse_table_format(const std::string& flag, const std::string& text) {
  if (text == "csv") return TableFormat::Csv;
  if (text == "json") return TableFormat::Json;
  if (text == "c-header") return TableFormat::CHeader;
  if (text == "ros2-yaml") return TableFormat::Ros2Yaml;
  throw InputError(flag + ": unknown format \"" + text + "\" (expected csv, json, c-header or ros2-yaml)");
}

namespace {
// Fast path of format_fixed(): v * 10^decimals rounded to an integer and printed with the
// point inserted. Used only where that rounding provably equals the exact decimal rounding
// of std::to_chars (product below 2^40, so its error is below 2^-13, and not within 1e-3 of
// a half); returns 0 otherwise and the caller falls back to std::to_chars. Same bytes.
std::size_t format_fixed_fast(char* buf, double v, int decimals) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  static constexpr unsigned long long kPow10i[] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull,
                                                   1000000ull, 10000000ull, 100000000ull, 1000000000ull};
  if (decimals < 0 || decimals > 9) return 0;
  const double r = std::fabs(v) * kPow10[decimals];
  if (!(r < 1099511627776.0)) return 0;  // 2^40
  const double fl = std::floor(r);
  const double frac = r - fl;  // exact
  if (std::fabs(frac - 0.5) <= 1e-3) return 0;
  const unsigned long long n = static_cast<unsigned long long>(fl) + (frac > 0.5 ? 1u : 0u);
  const unsigned long long ip = n / kPow10i[decimals];
  unsigned long long fp = n % kPow10i[decimals];
  std::size_t len = 0;
  if (v < 0 && n != 0) buf[len++] = '-';  // "-0.000" is folded to "0.000"
  char tmp[24];
  std::size_t t = 0;
  unsigned long long x = ip;
  do {
    tmp[t++] = static_cast<char>('0' + x % 10);
    x /= 10;
  } while (x);
  while (t) buf[len++] = tmp[--t];
  if (decimals > 0) {
    buf[len++] = '.';
    for (int d = decimals - 1; d >= 0; --d) {
      buf[len + static_cast<std::size_t>(d)] = static_cast<char>('0' + fp % 10);
      fp /= 10;
    }
    len += static_cast<std::size_t>(decimals);
  }
  return len;
}
}  // namespace

std::size_t format_fixed(char* buf, double v, int decimals) {
  if (std::isfinite(v)) {
    if (std::size_t n = format_fixed_fast(buf, v, decimals)) return n;
  }
  if (!std::isfinite(v)) {
    const char* s = std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    std::size_t n = 0;
    while (s[n]) buf[n] = s[n], ++n;
    return n;
  }
  decimals = std::clamp(decimals, 0, 17);
  // Fixed notation of a huge value would not fit the 64-byte buffer: use scientific there.
  const auto fmt = std::fabs(v) >= 1e40 ? std::chars_format::scientific : std::chars_format::fixed;
  auto res = std::to_chars(buf, buf + 63, v, fmt, decimals);
  if (res.ec != std::errc()) throw std::logic_error("format_fixed: value does not fit the buffer");
  std::size_t n = static_cast<std::size_t>(res.ptr - buf);
  if (buf[0] == '-') {  // fold "-0.000" to "0.000"
    bool zero = true;
    for (std::size_t i = 1; i < n; ++i) zero = zero && (buf[i] == '0' || buf[i] == '.');
    if (zero) {
      for (std::size_t i = 1; i < n; ++i) buf[i - 1] = buf[i];
      --n;
    }
  }
  return n;
}

nlohmann::json table_meta_json(const TableMeta& meta, const std::vector<TableColumn>& columns) {
  nlohmann::json j;
  j["name"] = meta.name;
  j["title"] = meta.title;
  j["tool"] = "wheelleg " + meta.tool_version;
  j["robot"] = meta.robot_name;
  j["robot_sha256"] = meta.robot_sha256;
  j["command_line"] = meta.command_line;
  j["row_count"] = meta.row_count;
  j["axes"] = nlohmann::json::array();
  for (const auto& a : meta.axes)
    j["axes"].push_back({{"name", a.name}, {"origin", a.origin}, {"step", a.step}, {"count", a.count}});
  j["columns"] = nlohmann::json::array();
  for (const auto& c : columns) {
    nlohmann::json cj = {{"name", c.name}};
    if (c.type == TableColumn::Type::Label) cj["labels"] = c.labels;
    else cj["type"] = c.type == TableColumn::Type::Real ? "real" : "integer";
    j["columns"].push_back(cj);
  }
  for (const auto& [k, v] : meta.facts) j["facts"][k] = v;
  j["usage"] = meta.usage;
  return j;
}

namespace {

using Type = TableColumn::Type;

// Appends one cell's text (unquoted) to `line`.
void append_cell(std::string& line, const TableColumn& c, const TableCell& cell) {
  char buf[64];
  if (c.type == Type::Label) {
    line += c.labels.at(cell.label);
  } else {
    line.append(buf, format_fixed(buf, cell.number, c.type == Type::Integer ? 0 : c.decimals));
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += (ch == '"') ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string upper(const std::string& s) {
  std::string out;
  for (char ch : s) out += (ch >= 'a' && ch <= 'z') ? char(ch - 'a' + 'A') : (std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_');
  return out;
}

std::string c_ident(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "t_" + out;
  return out;
}

std::string c_comment_safe(std::string s) {
  for (std::size_t p = 0; (p = s.find("*/", p)) != std::string::npos; p += 3) s.replace(p, 2, "* /");
  return s;
}

// A float always reads back as a float: "0.0", "240.0", "1e-05" (never "0" or "240"), so a
// ROS 2 double parameter is not typed as an integer and a C macro is a double constant.
std::string json_scalar_text(const nlohmann::json& v) {
  if (v.is_number_float()) {
    char buf[64];
    auto r = std::to_chars(buf, buf + 60, v.get<double>());
    std::string s(buf, r.ptr);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // not for nan / inf
    return s;
  }
  return v.dump();
}

// RFC 4180: header line, then one record per row, CRLF line ends.
class CsvWriter : public TableWriter {
 public:
  CsvWriter(std::ostream& out, std::vector<TableColumn> cols) : out_(out), cols_(std::move(cols)) {
    std::string line;
    for (std::size_t i = 0; i < cols_.size(); ++i) line += (i ? "," : "") + csv_field(cols_[i].name);
    out_ << line << "\r\n";
  }
  void row(const std::vector<TableCell>& cells) override {
    line_.clear();
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      if (i) line_ += ',';
      if (cols_[i].type == Type::Label) line_ += csv_field(cols_[i].labels.at(cells[i].label));
      else append_cell(line_, cols_[i], cells[i]);
    }
    line_ += "\r\n";
    out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  }
  void finish() override { out_.flush(); }

 private:
  std::ostream& out_;
  std::vector<TableColumn> cols_;
  std::string line_;
};

class JsonWriter : public TableWriter {
 public:
  JsonWriter(std::ostream& out, const TableMeta& meta, std::vector<TableColumn> cols)
      : out_(out), cols_(std::move(cols)) {
    out_ << "{\n\"meta\": " << table_meta_json(meta, cols_).dump(2) << ",\n\"rows\": [";
  }
  void row(const std::vector<TableCell>& cells) override {
    line_.assign(first_ ? "\n  [" : ",\n  [");
    first_ = false;
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      if (i) line_ += ", ";
      if (cols_[i].type == Type::Label) line_ += nlohmann::json(cols_[i].labels.at(cells[i].label)).dump();
      else append_cell(line_, cols_[i], cells[i]);
    }
    line_ += ']';
    out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  }
  void finish() override { out_ << "\n]\n}\n" << std::flush; }

 private:
  std::ostream& out_;
  std::vector<TableColumn> cols_;
  std::string line_;
  bool first_ = true;
};

// C99: an array of row structs, streamed, with macros for the grid and the facts.
class CHeaderWriter : public TableWriter {
 public:
  CHeaderWriter(std::ostream& out, const TableMeta& meta, std::vector<TableColumn> cols)
      : out_(out), meta_(meta), cols_(std::move(cols)), id_(c_ident(meta.name)), up_(upper(id_)) {
    out_ << "/*\n * " << c_comment_safe(meta.title) << "\n *\n"
         << " * Generated by wheelleg " << meta.tool_version << ". Do not edit.\n"
         << " * Robot: " << c_comment_safe(meta.robot_name) << " (robot file sha256 "
         << meta.robot_sha256 << ")\n"
         << " * Command: " << c_comment_safe(meta.command_line) << "\n";
    for (const auto& [k, v] : meta.facts) out_ << " * " << k << ": " << c_comment_safe(json_scalar_text(v)) << "\n";
    out_ << " *\n * Usage:\n";
    std::string usage = c_comment_safe(meta.usage);
    std::size_t start = 0;
    while (start <= usage.size()) {
      auto end = usage.find('\n', start);
      out_ << " *   " << usage.substr(start, end == std::string::npos ? std::string::npos : end - start) << "\n";
      if (end == std::string::npos) break;
      start = end + 1;
    }
    out_ << " */\n#ifndef " << up_ << "_H\n#define " << up_ << "_H\n\n";
    out_ << "#define " << up_ << "_ROWS " << meta.row_count << "u\n";
    char buf[64];
    for (const auto& a : meta.axes) {
      std::string an = upper(c_ident(a.name));
      out_ << "#define " << up_ << "_" << an << "_ORIGIN " << std::string(buf, format_fixed(buf, a.origin, 9)) << "\n"
           << "#define " << up_ << "_" << an << "_STEP " << std::string(buf, format_fixed(buf, a.step, 9)) << "\n"
           << "#define " << up_ << "_" << an << "_COUNT " << a.count << "u\n";
    }
    for (const auto& [k, v] : meta.facts) {
      if (v.is_number()) out_ << "#define " << up_ << "_" << upper(c_ident(k)) << " " << json_scalar_text(v) << "\n";
    }
    out_ << "\n";
    for (const auto& c : cols_) {
      if (c.type != Type::Label) continue;
      std::string cn = upper(c_ident(c.name));
      for (std::size_t i = 0; i < c.labels.size(); ++i)
        out_ << "#define " << up_ << "_" << cn << "_" << upper(c_ident(c.labels[i])) << " " << i << "\n";
      out_ << "static const char* const " << id_ << "_" << c_ident(c.name) << "_labels[" << c.labels.size() << "] = {";
      for (std::size_t i = 0; i < c.labels.size(); ++i) out_ << (i ? ", " : "") << nlohmann::json(c.labels[i]).dump();
      out_ << "};\n";
    }
    out_ << "\nstruct " << id_ << "_row {\n";
    for (const auto& c : cols_) {
      const char* t = c.type == Type::Real ? "double" : (c.type == Type::Integer ? "long" : "unsigned char");
      out_ << "  " << t << " " << c_ident(c.name) << ";\n";
    }
    out_ << "};\n\nstatic const struct " << id_ << "_row " << id_ << "[" << up_ << "_ROWS] = {\n";
  }
  void row(const std::vector<TableCell>& cells) override {
    line_.assign("  {");
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      if (i) line_ += ", ";
      if (cols_[i].type == Type::Label) line_ += std::to_string(cells[i].label);
      else append_cell(line_, cols_[i], cells[i]);
    }
    line_ += "},\n";
    out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
    ++rows_;
  }
  void finish() override {
    if (rows_ != meta_.row_count) throw std::logic_error("C header: row count differs from meta.row_count");
    out_ << "};\n\n/* Accessors: they also keep compilers from warning about unused tables. */\n"
         << "static inline const struct " << id_ << "_row* " << id_ << "_rows(void) { return " << id_ << "; }\n";
    for (const auto& c : cols_) {
      if (c.type != Type::Label) continue;
      out_ << "static inline const char* " << id_ << "_" << c_ident(c.name) << "_label(unsigned i) { return i < "
           << c.labels.size() << "u ? " << id_ << "_" << c_ident(c.name) << "_labels[i] : \"?\"; }\n";
    }
    out_ << "\n#endif /* " << up_ << "_H */\n" << std::flush;
  }

 private:
  std::ostream& out_;
  TableMeta meta_;
  std::vector<TableColumn> cols_;
  std::string id_, up_, line_;
  std::size_t rows_ = 0;
};

// ROS 2 parameter file: one array parameter per column. Columns are spilled to temporary
// files while rows stream in, so memory stays flat.
class Ros2YamlWriter : public TableWriter {
 public:
  Ros2YamlWriter(std::ostream& out, const TableMeta& meta, std::vector<TableColumn> cols)
      : out_(out), cols_(std::move(cols)) {
    out_ << "# " << meta.title << "\n# Generated by wheelleg " << meta.tool_version
         << ". Load with: ros2 run <pkg> <node> --ros-args --params-file <this file>\n"
         << "# Command: " << meta.command_line << "\n";
    out_ << "# Usage: ";
    for (char ch : meta.usage) out_ << (ch == '\n' ? std::string("\n#   ") : std::string(1, ch));
    out_ << "\n/**:\n  ros__parameters:\n";
    out_ << "    table_name: " << nlohmann::json(meta.name).dump() << "\n"
         << "    title: " << nlohmann::json(meta.title).dump() << "\n"
         << "    tool: " << nlohmann::json("wheelleg " + meta.tool_version).dump() << "\n"
         << "    robot: " << nlohmann::json(meta.robot_name).dump() << "\n"
         << "    robot_sha256: " << nlohmann::json(meta.robot_sha256).dump() << "\n"
         << "    command_line: " << nlohmann::json(meta.command_line).dump() << "\n"
         << "    row_count: " << meta.row_count << "\n";
    for (const auto& [k, v] : meta.facts) {
      nlohmann::json vv = v;
      if (v.is_number_float()) out_ << "    " << k << ": " << json_scalar_text(v) << "\n";
      else out_ << "    " << k << ": " << vv.dump() << "\n";
    }
    if (!meta.axes.empty()) {
      out_ << "    axes:\n";
      for (const auto& a : meta.axes) {
        out_ << "      " << a.name << ":\n        origin: " << json_scalar_text(nlohmann::json(a.origin))
             << "\n        step: " << json_scalar_text(nlohmann::json(a.step)) << "\n        count: " << a.count << "\n";
      }
    }
    out_ << "    columns: [";
    for (std::size_t i = 0; i < cols_.size(); ++i) out_ << (i ? ", " : "") << nlohmann::json(cols_[i].name).dump();
    out_ << "]\n";
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      std::FILE* f = std::tmpfile();
      if (!f) throw std::runtime_error("ros2-yaml: cannot create a temporary file");
      spill_.emplace_back(f, &std::fclose);
    }
  }
  void row(const std::vector<TableCell>& cells) override {
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      line_.assign(first_ ? "" : ", ");
      if (cols_[i].type == Type::Label) line_ += nlohmann::json(cols_[i].labels.at(cells[i].label)).dump();
      else append_cell(line_, cols_[i], cells[i]);
      std::fwrite(line_.data(), 1, line_.size(), spill_[i].get());
    }
    first_ = false;
  }
  void finish() override {
    out_ << "    table:\n";
    char buf[1 << 16];
    for (std::size_t i = 0; i < cols_.size(); ++i) {
      out_ << "      " << cols_[i].name << ": [";
      std::FILE* f = spill_[i].get();
      std::rewind(f);
      std::size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out_.write(buf, static_cast<std::streamsize>(n));
      out_ << "]\n";
    }
    out_ << std::flush;
  }

 private:
  std::ostream& out_;
  std::vector<TableColumn> cols_;
  std::vector<std::unique_ptr<std::FILE, int (*)(std::FILE*)>> spill_;
  std::string line_;
  bool first_ = true;
};

}  // namespace

std::unique_ptr<TableWriter> make_table_writer(TableFormat format, std::ostream& out,
                                               const TableMeta& meta,
                                               std::vector<TableColumn> columns) {
  switch (format) {
    case TableFormat::Csv: return std::make_unique<CsvWriter>(out, std::move(columns));
    case TableFormat::Json: return std::make_unique<JsonWriter>(out, meta, std::move(columns));
    case TableFormat::CHeader: return std::make_unique<CHeaderWriter>(out, meta, std::move(columns));
    case TableFormat::Ros2Yaml: return std::make_unique<Ros2YamlWriter>(out, meta, std::move(columns));
  }
  throw std::logic_error("unknown table format");
}

void check_table_output(const std::string& path, TableFormat format) {
  if (path.empty()) return;
  const OutputTarget t = check_output_file(path);
  if (format == TableFormat::Csv && t.kind == OutputKind::Replace) (void)check_output_file(path + ".meta.json");
}

void write_table_output(const std::string& path, TableFormat format, const TableMeta& meta,
                        const std::vector<TableColumn>& columns,
                        const std::function<void(TableWriter&)>& rows, std::ostream& out,
                        std::ostream& diag) {
  auto emit = [&](std::ostream& os) {
    auto w = make_table_writer(format, os, meta, columns);
    rows(*w);
    w->finish();
  };
  // CSV where no sidecar can go: its facts on one line of `diag`.
  auto facts_to_diag = [&](const std::string& where) {
    if (format != TableFormat::Csv || meta.facts.empty()) return;
    std::string line = meta.name + ":";
    for (std::size_t i = 0; i < meta.facts.size(); ++i)
      line += (i ? ", " : " ") + meta.facts[i].first + " = " + json_scalar_text(meta.facts[i].second);
    diag << line << " (CSV " << where << " carries no metadata; -o FILE with a regular file writes a .meta.json sidecar)\n";
  };
  if (path.empty()) {
    emit(out);
    facts_to_diag("on stdout");
    return;
  }
  AtomicFile file(path);
  emit(file.stream());
  if (format != TableFormat::Csv || file.kind() != OutputKind::Replace) {
    file.commit();
    if (file.kind() != OutputKind::Replace) facts_to_diag("written to " + path);
    return;
  }
  AtomicFile sidecar(path + ".meta.json");
  sidecar.stream() << dump_json(table_meta_json(meta, columns));
  commit_together({&file, &sidecar});
}

}  // namespace wheelleg::io
