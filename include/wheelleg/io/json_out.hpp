#pragma once
/// @file json_out.hpp
/// Fixed, deterministic output formatting.
#include <cmath>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace wheelleg::io {

/// Pretty JSON with 2-space indent and a trailing newline. Numbers use nlohmann's
/// shortest round-trip form, so the same values give the same bytes on every run.
/// A NaN or infinity anywhere in `j` throws std::logic_error naming its JSON pointer: JSON
/// has no such numbers (nlohmann would write null), so a result that can be non-finite must
/// say why in a status field instead, and an input that makes it so is an input error.
std::string dump_json(const nlohmann::json& j);

/// JSON pointer of the first NaN or infinity in `j`, or "" when every number is finite.
std::string first_non_finite(const nlohmann::json& j);

/// True when `s` is well-formed UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF). File names and flag values must be, to be reported in JSON.
bool valid_utf8(std::string_view s);

/// A number for people: up to `significant` significant digits, no exponent for
/// ordinary magnitudes, "-0" folded to "0".
std::string format_number(double v, int significant = 6);

/// A finite number as itself, NaN or an infinity as null (a value the computation did not give).
inline nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace wheelleg::io
