#pragma once
/// One parallel loop for the whole project, over oneTBB. Work items must be independent;
/// results are written by index, so the outcome never depends on the thread count.

#include <cstddef>
#include <functional>

namespace samuel::core {

/// Calls body(i) for every i in [0, n) on up to `threads` threads (0 = all cores).
/// Exceptions thrown by body are re-thrown on the caller's thread.
void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& body);

/// Number of hardware threads.
int hardwareThreads();

}  // namespace samuel::core
