#pragma once
/// @file json_reader.hpp
/// Validating, path-tracking view of a JSON document, used by every file reader.
///
/// Every failure throws wheelleg::InputError with the message
///   `<file>: <json-pointer>: expected <what>, got <value>`
/// e.g. `robot.json: /wheel/rim_radius_mm: expected a positive number, got -3`.
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace wheelleg::io {

/// Deepest nesting of arrays and objects a document may have (robot files use 4).
inline constexpr std::size_t kMaxJsonDepth = 32;

/// Parses JSON text; malformed text (including invalid UTF-8 in a string, a number no double
/// holds such as 1e999, and nesting deeper than kMaxJsonDepth) throws InputError naming
/// `file` and, where there is one, the byte offset.
nlohmann::json parse_json_text(std::string_view text, const std::string& file);

/// Largest input file (robot, problem, design, IMU log) any command reads: 256 MiB.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

/// Reads a whole file. An unreadable file, anything but a regular file (a folder, a FIFO, a
/// device such as /dev/zero) and a file over kMaxInputFileBytes throw InputError naming it.
std::string read_text_file(const std::string& path);

/// A node of a parsed document together with where it sits (file and JSON pointer).
class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string file, std::string pointer = "");

  const std::string& file() const { return file_; }
  /// JSON pointer of this node ("" is the root, shown as "/").
  const std::string& pointer() const { return pointer_; }
  const nlohmann::json& raw() const { return *value_; }

  /// Throws InputError "file: pointer: message".
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws InputError "file: pointer: expected <expected>, got <this value>".
  [[noreturn]] void fail_expected(const std::string& expected) const;

  // Structure
  void require_object() const;
  void require_array() const;
  bool has(const std::string& key) const;
  /// Child of an object; a missing key fails with "missing required key".
  JsonNode at(const std::string& key) const;
  /// Element of an array.
  JsonNode at(std::size_t index) const;
  std::size_t size() const;  ///< array length (requires an array)
  /// Fails on the first key of this object not in `allowed` ("unknown key").
  void only_keys(std::initializer_list<std::string_view> allowed) const;
  /// Fails when any of `required` is absent ("missing required key").
  void require_keys(std::initializer_list<std::string_view> required) const;
  std::vector<std::string> keys() const;

  // Scalars: each checks type, finiteness and range. A number may also be written as
  // {"value": v, "assumption": "reason"}, which marks a value the paper does not give.
  double number() const;                          ///< any finite number
  double number_in(double lo, double hi) const;   ///< finite, lo <= v <= hi
  double positive() const;                        ///< finite, v > 0
  double non_negative() const;                    ///< finite, v >= 0
  int integer_in(int lo, int hi) const;           ///< an integer in [lo, hi]
  std::string string() const;
  std::string string_of(std::initializer_list<std::string_view> choices) const;
  bool boolean() const;
  std::vector<double> numbers(std::size_t count) const;  ///< array of `count` finite numbers

 private:
  /// The node itself, or the "value" of an {"value", "assumption"} object.
  JsonNode scalar() const;

  const nlohmann::json* value_;
  std::string file_;
  std::string pointer_;
};

/// Short, single-line rendering of a JSON value for error messages.
std::string describe_json(const nlohmann::json& value);

}  // namespace wheelleg::io
