#pragma once
/// One parallel loop for the whole project, over oneTBB, and its spread over the processes of
/// a job (MPI ranks; core knows no MPI: the program that starts the ranks installs a
/// ProcessGroup). Work items must be independent; results are written by index, so the outcome
/// never depends on the thread or process count.

#include <cstddef>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace samuel::core {

/// Calls body(i) for every i in [0, n) on up to `threads` threads (0 = all cores).
/// Exceptions thrown by body are re-thrown on the caller's thread.
void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& body);

/// Number of hardware threads.
int hardwareThreads();

/// The processes of one job, all running the same program on the same input in step.
class ProcessGroup {
public:
    virtual ~ProcessGroup() = default;
    /// This process's place, 0 ≤ rank < size.
    virtual int rank() const = 0;
    /// Number of processes.
    virtual int size() const = 0;
    /// Every process's bytes on every process, in rank order; a collective (all must call).
    virtual std::vector<std::string> allGather(const std::string& mine) = 0;
};

/// Installs the job's processes (nullptr: this process alone); call before any loop runs, on
/// the thread that will start every distributed loop (a loop started on another throws).
void joinProcessGroup(ProcessGroup* group);
/// The installed group, or nullptr.
ProcessGroup* processGroup();

/// Reads back what a pack function appended; throws std::runtime_error when short.
class ByteReader {
public:
    explicit ByteReader(std::string_view bytes) : rest_(bytes) {}
    /// The next n bytes.
    const char* take(std::size_t n);
    /// The next value of a trivially copyable type.
    template <class T>
    T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        T v;
        std::memcpy(&v, take(sizeof v), sizeof v);
        return v;
    }
    /// True when everything was read.
    bool done() const { return rest_.empty(); }

private:
    std::string_view rest_;
};

/// Appends a trivially copyable value's bytes.
template <class T>
void putBytes(std::string& out, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

/// parallelFor across the installed group's processes: process r runs the items i with
/// i % size == r on its threads; then pack(i, out) appends item i's result where it ran and
/// unpack(i, in) reads it on every other process, so every process ends with every result.
/// Alone it is parallelFor. Every process must call it with the same n.
void distributedFor(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                    const std::function<void(std::size_t, std::string&)>& pack,
                    const std::function<void(std::size_t, ByteReader&)>& unpack);

/// A trivially copyable result's bytes; results of other types overload both beside their type.
template <class T>
void packResult(std::string& out, const T& v) {
    putBytes(out, v);
}
/// Reads what packResult() appended.
template <class T>
void unpackResult(ByteReader& in, T& v) {
    v = in.get<T>();
}

/// out[i] = fn(i) for every i < out.size(), spread as distributedFor spreads it.
template <class T, class Fn>
void distributedFill(std::vector<T>& out, int threads, Fn&& fn) {
    distributedFor(
        out.size(), threads, [&](std::size_t i) { out[i] = fn(i); },
        [&](std::size_t i, std::string& bytes) { packResult(bytes, out[i]); },
        [&](std::size_t i, ByteReader& in) { unpackResult(in, out[i]); });
}

}  // namespace samuel::core
