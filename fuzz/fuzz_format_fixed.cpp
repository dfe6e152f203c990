// Fuzz target: the table writers' number formatting. format_fixed() has a fast integer path
// and a std::to_chars path; for every double and digit count both must give the same bytes
// (the fast path is differential-checked against to_chars here), and the text must read
// back to within half a unit of the last digit.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wheelleg::fuzz::format_fixed(data, size);
}
