#pragma once
// Shared by the MuJoCo tests: an InputError whose message names `fragment` (a flag, a key).
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "wheelleg/errors.hpp"

namespace wheelleg::test_support {

inline void expect_input_error(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace wheelleg::test_support
