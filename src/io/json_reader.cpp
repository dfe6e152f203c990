#include "wheelleg/io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "wheelleg/errors.hpp"

namespace wheelleg::io {

namespace {
std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}
}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& file) {
  // Nesting is bounded while parsing, so nothing downstream (destruction, dump, a reader)
  // ever walks an unbounded depth.
  std::size_t deepest = 0;
  auto depth_guard = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    deepest = std::max(deepest, static_cast<std::size_t>(depth));
    if (deepest > kMaxJsonDepth)
      throw InputError(file + ": nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), depth_guard);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file + ": malformed JSON at byte " + std::to_string(e.byte) + ": " +
                     e.what());
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range 406: a number such as 1e999 that no double holds (Infinity).
    throw InputError(file + ": malformed JSON: " + e.what());
  }
}

std::string read_text_file(const std::string& path) {
  // Only regular files: a FIFO, a device (/dev/zero) or a folder would block or never end.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw InputError(path + ": cannot open file for reading");
  if (!std::filesystem::is_regular_file(st)) throw InputError(path + ": not a regular file");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot open file for reading");
  if (bytes > kMaxInputFileBytes)
    throw InputError(path + ": " + std::to_string(bytes) + " bytes, more than the limit of " +
                     std::to_string(kMaxInputFileBytes) + " for an input file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file for reading");
  std::string out(static_cast<std::size_t>(bytes), '\0');
  in.read(out.data(), static_cast<std::streamsize>(out.size()));
  if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != bytes) throw InputError(path + ": read error");
  return out;
}

std::string describe_json(const nlohmann::json& value) {
  if (value.is_object()) return "an object";
  if (value.is_array()) return "an array of " + std::to_string(value.size());
  // Invalid UTF-8 cannot reach here (the parser rejects it); replace anyway, never throw.
  std::string s = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

JsonNode::JsonNode(const nlohmann::json& value, std::string file, std::string pointer)
    : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {}

void JsonNode::fail(const std::string& message) const {
  throw InputError(file_ + ": " + (pointer_.empty() ? std::string("/") : pointer_) + ": " +
                   message);
}

void JsonNode::fail_expected(const std::string& expected) const {
  fail("expected " + expected + ", got " + describe_json(*value_));
}

void JsonNode::require_object() const {
  if (!value_->is_object()) fail_expected("an object");
}

void JsonNode::require_array() const {
  if (!value_->is_array()) fail_expected("an array");
}

bool JsonNode::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::at(const std::string& key) const {
  require_object();
  auto it = value_->find(key);
  if (it == value_->end()) fail("missing required key \"" + key + "\"");
  return JsonNode(*it, file_, pointer_ + "/" + escape_pointer_token(key));
}

JsonNode JsonNode::at(std::size_t index) const {
  require_array();
  if (index >= value_->size()) fail("index " + std::to_string(index) + " out of range");
  return JsonNode((*value_)[index], file_, pointer_ + "/" + std::to_string(index));
}

std::size_t JsonNode::size() const {
  require_array();
  return value_->size();
}

void JsonNode::only_keys(std::initializer_list<std::string_view> allowed) const {
  require_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (auto a : allowed) known = known || (a == it.key());
    if (!known) {
      JsonNode(it.value(), file_, pointer_ + "/" + escape_pointer_token(it.key()))
          .fail("unknown key \"" + it.key() + "\"");
    }
  }
}

void JsonNode::require_keys(std::initializer_list<std::string_view> required) const {
  require_object();
  for (auto r : required) {
    if (!value_->contains(std::string(r))) fail("missing required key \"" + std::string(r) + "\"");
  }
}

std::vector<std::string> JsonNode::keys() const {
  require_object();
  std::vector<std::string> out;
  for (auto it = value_->begin(); it != value_->end(); ++it) out.push_back(it.key());
  return out;
}

JsonNode JsonNode::scalar() const {
  // A value may be written as {"value": v, "assumption": "why"} to mark it as an assumption
  // the paper does not state; readers see v.
  // One level only: a labelled assumption holds a plain value. Anything else that is an
  // object fails here, so the typed readers never recurse (a `{}` or {"value": {}} used to
  // recurse without end).
  if (value_->is_object()) {
    if (!value_->contains("value")) fail_expected("a value, or {\"value\": v, \"assumption\": \"reason\"}");
    only_keys({"value", "assumption"});
    at("assumption").string();
    JsonNode v = at("value");
    if (v.raw().is_object() || v.raw().is_array()) v.fail_expected("a plain value");
    return v;
  }
  return *this;
}

double JsonNode::number() const {
  if (value_->is_object()) return scalar().number();
  if (!value_->is_number()) fail_expected("a number");
  double v = value_->get<double>();
  if (!std::isfinite(v)) fail_expected("a finite number");
  return v;
}

double JsonNode::number_in(double lo, double hi) const {
  if (value_->is_object()) return scalar().number_in(lo, hi);  // the message names /value
  double v = number();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "a number in [" << lo << ", " << hi << "]";
    fail_expected(os.str());
  }
  return v;
}

double JsonNode::positive() const {
  if (value_->is_object()) return scalar().positive();
  if (!value_->is_number() || !std::isfinite(value_->get<double>()) || value_->get<double>() <= 0)
    fail_expected("a positive number");
  return value_->get<double>();
}

double JsonNode::non_negative() const {
  if (value_->is_object()) return scalar().non_negative();
  if (!value_->is_number() || !std::isfinite(value_->get<double>()) || value_->get<double>() < 0)
    fail_expected("a non-negative number");
  return value_->get<double>();
}

int JsonNode::integer_in(int lo, int hi) const {
  if (value_->is_object()) return scalar().integer_in(lo, hi);
  if (!value_->is_number_integer()) fail_expected("an integer");
  auto v = value_->get<long long>();
  if (v < lo || v > hi) {
    fail_expected("an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail_expected("a string");
  return value_->get<std::string>();
}

std::string JsonNode::string_of(std::initializer_list<std::string_view> choices) const {
  std::string s = string();
  std::string list;
  for (auto c : choices) {
    if (c == s) return s;
    list += (list.empty() ? "" : ", ") + ("\"" + std::string(c) + "\"");
  }
  fail_expected("one of " + list);
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail_expected("true or false");
  return value_->get<bool>();
}

std::vector<double> JsonNode::numbers(std::size_t count) const {
  if (!value_->is_array() || value_->size() != count)
    fail_expected("an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(at(i).number());
  return out;
}

}  // namespace wheelleg::io
