#pragma once
// Helpers shared by the tests: the built-in robots (each loaded once), InputError checks and
// temporary folders.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <stdlib.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg::test_support {

/// The built-in SWhegPro3 (robot file's default spoke reading, pivoted_arc), loaded once.
inline const Robot& pro3_robot() {
  static const Robot r = io::load_robot("swhegpro3");
  return r;
}

/// The built-in SWhegPro3 under the chain-triangle spoke reading (centre_line) the older
/// findings were worked out with (docs/paper-notes.md sections 12 and 15), loaded once.
inline const Robot& pro3_chain_robot() {
  static const Robot r = [] {
    Robot c = io::load_robot("swhegpro3");
    select_spoke_reading(*c.pro3, "centre_line");
    return c;
  }();
  return r;
}

/// The built-in SWhegPro, loaded once.
inline const Robot& pro_robot() {
  static const Robot r = io::load_robot("swhegpro");
  return r;
}

/// Expects `f` to throw an InputError whose message names `fragment` (a flag, a key).
inline void expect_input_error(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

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
