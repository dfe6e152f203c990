#include "wheelleg/io/json_out.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace wheelleg::io {

std::string first_non_finite(const nlohmann::json& j) {
  // Iterative walk (documents from the reader are depth-bounded; ours are shallow anyway).
  std::vector<std::pair<const nlohmann::json*, std::string>> todo{{&j, ""}};
  while (!todo.empty()) {
    auto [v, ptr] = todo.back();
    todo.pop_back();
    if (v->is_number_float() && !std::isfinite(v->get<double>())) return ptr.empty() ? "/" : ptr;
    if (v->is_object()) {
      for (auto it = v->begin(); it != v->end(); ++it) todo.emplace_back(&it.value(), ptr + "/" + it.key());
    } else if (v->is_array()) {
      for (std::size_t i = 0; i < v->size(); ++i) todo.emplace_back(&(*v)[i], ptr + "/" + std::to_string(i));
    }
  }
  return "";
}

std::string dump_json(const nlohmann::json& j) {
  if (const std::string where = first_non_finite(j); !where.empty())
    throw std::logic_error("a non-finite number at " + where +
                           " would be written as null (a result must carry a status instead)");
  return j.dump(2) + "\n";
}

bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    unsigned cp = 0;
    if (c < 0x80) { ++i; continue; }
    if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1Fu;
    else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0Fu;
    else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07u;
    else return false;
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    // No overlong forms, no surrogates, nothing past U+10FFFF.
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
        (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
      return false;
    i += len;
  }
  return true;
}

std::string format_number(double v, int significant) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (v == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

}  // namespace wheelleg::io
