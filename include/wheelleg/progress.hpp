#pragma once
/// @file progress.hpp
/// Progress of long work (reproduce, rod tables with verdicts, wheelbase sweeps, rim trade-offs,
/// simulations, design optimisation), reported to a function object the caller supplies. The
/// library never prints: the CLI renders the bar (src/cli/progress_bar.hpp), only when stderr
/// is a terminal.
#include <algorithm>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace wheelleg {

/// Called with `done` of `total` work units finished (0 <= done <= total) and a short label
/// of the unit just started or finished ("" = none). Calls come one at a time (work on
/// several threads reports through a ProgressCounter), with `done` never decreasing; the last
/// call of a finished job has done == total. An empty function means no reporting.
using ProgressFn = std::function<void(std::size_t done, std::size_t total, const std::string& label)>;

/// Calls `fn` when it is set.
inline void report_progress(const ProgressFn& fn, std::size_t done, std::size_t total, const std::string& label = "") {
  if (fn) fn(done, total, label);
}

/// A count of finished units shared by worker threads: add() and reach() may be called from
/// any thread; they forward to the ProgressFn one call at a time, clamped to [0, total] and
/// never decreasing. With an empty function every call is a no-op (no lock taken).
class ProgressCounter {
 public:
  ProgressCounter(ProgressFn fn, std::size_t total) : fn_(std::move(fn)), total_(total) {}
  ProgressCounter(const ProgressCounter&) = delete;
  ProgressCounter& operator=(const ProgressCounter&) = delete;

  /// `n` more units are finished.
  void add(std::size_t n = 1, const std::string& label = "") {
    if (!fn_) return;
    std::lock_guard<std::mutex> lock(mu_);
    done_ = std::min(total_, done_ + n);
    fn_(done_, total_, label);
  }
  /// At least `done` units are finished (a later stage's start, or the end with total()).
  void reach(std::size_t done, const std::string& label = "") {
    if (!fn_) return;
    std::lock_guard<std::mutex> lock(mu_);
    done_ = std::min(total_, std::max(done_, done));
    fn_(done_, total_, label);
  }
  std::size_t total() const { return total_; }

 private:
  ProgressFn fn_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mu_;
};

}  // namespace wheelleg
