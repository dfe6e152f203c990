// Precompiled for every GoogleTest unit (WHEELLEG_PCH). Third-party and standard headers only.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
