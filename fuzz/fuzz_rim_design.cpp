// Fuzz target: the rim design loader (`rim evaluate --design FILE`): JSON text -> RimDesign,
// then the evaluation the command runs on it. Invalid input must throw InputError.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wheelleg::fuzz::rim_design(data, size);
}
