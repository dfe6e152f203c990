// Fuzz target: the robot-file loader. Any input either parses into a Robot or throws
// InputError; anything else (a crash, a sanitizer report, another exception) is a finding.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wheelleg::fuzz::robot(data, size);
}
