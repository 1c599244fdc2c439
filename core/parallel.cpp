// The parallel loop (oneTBB) the learner and tests share.
#include "core/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <thread>

namespace samuel::core {

int hardwareThreads() {
    const unsigned n = std::thread::hardware_concurrency();
    return n ? static_cast<int>(n) : 1;
}

void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& body) {
    if (threads == 1 || n <= 1) {
        for (std::size_t i = 0; i < n; ++i) body(i);
        return;
    }
    // oneTBB orders the caller's writes before every chunk and every chunk before the return,
    // but inside a library ThreadSanitizer cannot see; the same order said with atomics (a
    // release before and after, acquires where the other side continues) lets it check ours.
    std::atomic<std::size_t> handOff{0};
    handOff.store(0, std::memory_order_release);
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              (void)handOff.load(std::memory_order_acquire);
                              for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                              handOff.fetch_add(1, std::memory_order_release);
                          });
    });
    (void)handOff.load(std::memory_order_acquire);
}

}  // namespace samuel::core
