// Fuzz target: the IMU attitude-log CSV reader. Every accepted sample is finite; every
// rejection is an InputError naming the file and line.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wheelleg::fuzz::attitude_log(data, size);
}
