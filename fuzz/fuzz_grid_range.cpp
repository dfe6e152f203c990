// Fuzz target: the LO:HI:STEP range parser every range flag uses (src/cli/common.cpp).
// A parsed range must be finite, ordered, with a positive step and a count that matches it.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wheelleg::fuzz::grid_range(data, size);
}
