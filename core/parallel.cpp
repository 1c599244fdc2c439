// The parallel loop (oneTBB) the learner and tests share.
#include "core/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <stdexcept>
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

namespace {
ProcessGroup* group = nullptr;
std::thread::id groupThread;  // the thread that joined: the only one that may gather
}  // namespace

void joinProcessGroup(ProcessGroup* g) {
    group = g;
    groupThread = std::this_thread::get_id();
}

ProcessGroup* processGroup() {
    return group;
}

const char* ByteReader::take(std::size_t n) {
    if (n > rest_.size())
        throw std::runtime_error("a process sent fewer result bytes than its items need");
    const char* p = rest_.data();
    rest_.remove_prefix(n);
    return p;
}

void distributedFor(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                    const std::function<void(std::size_t, std::string&)>& pack,
                    const std::function<void(std::size_t, ByteReader&)>& unpack) {
    if (!group || group->size() <= 1) {
        parallelFor(n, threads, body);
        return;
    }
    // A loop started on a worker thread would gather in an order no other rank shares (and
    // call MPI off its thread): a bug to report, not a job to hang.
    if (std::this_thread::get_id() != groupThread)
        throw std::logic_error("a distributed loop started off the thread that joined the job");
    // Interleaved, not blocks: neighbouring items (one rule set's trials) differ in length
    // together, so every process gets a share of each.
    const auto size = static_cast<std::size_t>(group->size());
    const auto rank = static_cast<std::size_t>(group->rank());
    const std::size_t mine = n > rank ? (n - rank + size - 1) / size : 0;
    parallelFor(mine, threads, [&](std::size_t j) { body(rank + j * size); });
    std::string bytes;
    for (std::size_t i = rank; i < n; i += size) pack(i, bytes);
    const std::vector<std::string> all = group->allGather(bytes);
    for (std::size_t r = 0; r < size; ++r) {
        if (r == rank) continue;
        ByteReader in(all[r]);
        for (std::size_t i = r; i < n; i += size) unpack(i, in);
        if (!in.done()) throw std::runtime_error("a process sent more result bytes than asked");
    }
}

}  // namespace samuel::core
