#pragma once
/// @file parallel.hpp
/// Deterministic parallel map for studies: f(i) for i in [0, n) on up to two threads (the
/// reference machine's cores), each taking the next index when it is free (put the longest
/// tasks first), results in index order, so the output does not depend on the scheduling. f must not share mutable state between calls. An exception thrown by f
/// is rethrown in the caller after every thread has finished (the one of the lowest index).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace wheelleg {

template <typename R, typename F>
std::vector<R> parallel_map(std::size_t n, F&& f) {
  std::vector<R> out(n);
  std::vector<std::exception_ptr> error(n);
  const unsigned nth = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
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
