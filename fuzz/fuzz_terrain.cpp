// Fuzz target: the --terrain parser (sim/terrain.hpp). An accepted spec is in range and
// spells back to itself; a rejection is an InputError naming the flag.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wheelleg::fuzz::terrain(data, size);
}
