#pragma once
/// @file parallel.hpp
/// Deterministic parallel map: f(i) for i in [0, n) on `threads` std::threads (0: up to two,
/// the reference machine's cores), each taking the next index when it is free (put the
/// longest tasks first). Results land in index order, so the output does not depend on the
/// scheduling or the thread count. f must not share mutable state between calls. An
/// exception thrown by f is rethrown in the caller after every thread has finished (the one
/// of the lowest index). The one thread pool of the studies, the climb tables and the design
/// evaluation.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace wheelleg {

template <typename R, typename F>
std::vector<R> parallel_map(std::size_t n, F&& f, unsigned threads = 0) {
  std::vector<R> out(n);
  std::vector<std::exception_ptr> error(n);
  const unsigned nth = threads > 0 ? threads : std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < nth; ++w)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < n; i = next++) {
        try {
          out[i] = f(i);
        } catch (...) {
          error[i] = std::current_exception();
        }
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& e : error)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace wheelleg
