// Fuzz target: the problem-file loader (`wheelleg run FILE`): schema, study type, robot and
// the study's parameters. Only studies that answer in milliseconds are run to the end (the
// optimisation and simulation studies take seconds per input, which starves the fuzzer);
// for the others the document is checked up to the study dispatch. Their parameter bounds
// are exercised by the bad-input suite (tests/badinput/).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wheelleg::fuzz::problem(data, size);
}
