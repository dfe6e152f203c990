#pragma once
// Progress of long commands on stderr (issue 12): a bar with a count and an ETA, drawn only
// when stderr is a terminal, so logs, pipes and --json output are unchanged. The library
// reports through wheelleg::ProgressFn (wheelleg/progress.hpp); this is its only renderer.
// No Debian-packaged C++ progress-bar library exists, so the few lines are here.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

#include "wheelleg/progress.hpp"

namespace wheelleg::cli {

namespace detail {
class ProgressBar {
 public:
  explicit ProgressBar(std::string what) : what_(std::move(what)), start_(Clock::now()) {}
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  // A command that fails half-way must not leave its error message on the bar's line.
  ~ProgressBar() {
    if (drawn_ && !finished_) std::fputs("\n", stderr);
  }

  void update(std::size_t done, std::size_t total, const std::string& label) {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_ || total == 0) return;
    if (done > total) done = total;
    const auto now = Clock::now();
    const bool last = done == total;
    // At most ten redraws a second, but always the first and the last.
    if (drawn_ && !last && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    const double elapsed_s = std::chrono::duration<double>(now - start_).count();
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * static_cast<double>(done) / static_cast<double>(total));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '-');
    std::string tail;
    if (last) {
      tail = "done in " + clock_text(elapsed_s);
    } else if (done > 0) {
      tail = "ETA " + clock_text(elapsed_s / static_cast<double>(done) * static_cast<double>(total - done));
    } else {
      tail = "ETA --:--";
    }
    if (!last && !label.empty()) tail += "  " + (label.size() > 40 ? label.substr(0, 37) + "..." : label);
    std::fprintf(stderr, "\r%s [%s] %zu/%zu  %s\x1b[K%s", what_.c_str(), bar.c_str(), done, total, tail.c_str(),
                 last ? "\n" : "");
    std::fflush(stderr);
    drawn_ = true;
    finished_ = last;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static std::string clock_text(double s) {
    const long t = static_cast<long>(s + 0.5);
    char buf[32];
    if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    return buf;
  }
  std::string what_;
  Clock::time_point start_, last_draw_{};
  std::mutex mu_;
  bool drawn_ = false, finished_ = false;
};
}  // namespace detail

/// A ProgressFn drawing "<what> [####------] 5/14  ETA 0:42  <label>" on stderr when stderr is
/// a terminal, or an empty function (no output at all) when it is not.
inline ProgressFn stderr_progress(const std::string& what) {
  if (!::isatty(STDERR_FILENO)) return {};
  auto bar = std::make_shared<detail::ProgressBar>(what);
  return [bar](std::size_t done, std::size_t total, const std::string& label) { bar->update(done, total, label); };
}

}  // namespace wheelleg::cli
