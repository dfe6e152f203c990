#pragma once
// Helpers shared by the hardening tests (test_hardening.cpp, test_bounds.cpp).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include <stdlib.h>

#include "wheelleg/errors.hpp"

namespace wheelleg::test_support {

/// The message of the InputError `f` throws, or "(no error)".
inline std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// A fresh empty folder, removed at the end of the test.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "wheelleg-test-XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// The path of `name` inside the folder.
  std::string at(const std::string& name) const { return (path / name).string(); }
  /// Files and folders below the folder, at any depth.
  std::size_t entries() const {
    std::size_t n = 0;
    for (auto it = std::filesystem::recursive_directory_iterator(path); it != std::filesystem::recursive_directory_iterator();
         ++it)
      ++n;
    return n;
  }
};

}  // namespace wheelleg::test_support
