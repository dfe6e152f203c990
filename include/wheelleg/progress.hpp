#pragma once
/// @file progress.hpp
/// Progress of long work (reproduce, rod tables with verdicts, wheelbase sweeps, simulations),
/// reported to a function object the caller supplies. The library never prints: the CLI
/// renders the bar (src/cli/progress_bar.*), only when stderr is a terminal.
#include <cstddef>
#include <functional>
#include <string>

namespace wheelleg {

/// Called with `done` of `total` work units finished (0 <= done <= total) and a short label
/// of the unit just started or finished ("" = none). Called from the thread that runs the
/// work, at most once per unit; an empty function means no reporting.
using ProgressFn = std::function<void(std::size_t done, std::size_t total, const std::string& label)>;

/// Calls `fn` when it is set.
inline void report_progress(const ProgressFn& fn, std::size_t done, std::size_t total, const std::string& label = "") {
  if (fn) fn(done, total, label);
}

}  // namespace wheelleg
