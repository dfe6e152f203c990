#pragma once
/// @file robot_io.hpp
/// Reading and writing robot files (schema "wheelleg.robot/1"; see data/robots/).
///
/// Validation is strict: an unknown key, a missing key, a wrong type, a non-finite or
/// out-of-range value throws InputError "<file>: <json-pointer>: expected ..., got ...".
#include <string>

#include <nlohmann/json.hpp>

#include "wheelleg/robot.hpp"

namespace wheelleg::io {

/// Loads a robot by built-in name ("swhegpro", "swhegpro3") or by file path.
/// A name that is neither a built-in nor a readable file throws InputError.
Robot load_robot(const std::string& name_or_path);

/// Parses the text of a robot file. `file` labels error messages; `source` is stored.
Robot parse_robot_text(std::string_view text, const std::string& file, const std::string& source);

/// Parses an already-parsed robot document.
Robot parse_robot(const nlohmann::json& doc, const std::string& file);

/// Serialises a robot back to the robot-file schema (assumption notes are not kept).
nlohmann::json robot_to_json(const Robot& robot);

/// Names of the built-in robots.
std::vector<std::string> builtin_robot_names();
bool is_builtin_robot(const std::string& name);

class JsonNode;
/// The robot a problem file names at `node` (a string): a built-in name as is, a relative
/// path against `base_dir` (the problem file's folder; "" = the working directory). A robot
/// that does not load fails at `node`, naming the problem file and its pointer.
/// `resolved` (optional) receives the name or path that was loaded.
Robot load_robot_named_at(const JsonNode& node, const std::string& base_dir, std::string* resolved = nullptr);

}  // namespace wheelleg::io
