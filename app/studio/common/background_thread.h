#pragma once
/// One cancellable worker thread owned by a GUI object: start() runs a job that polls a cancel
/// flag; stop() raises the flag and joins; the destructor stops. Jobs report back with queued
/// calls to their owner, which outlives them (the owner's destructor joins first).

#include <atomic>
#include <functional>
#include <thread>

namespace samuel::app {

/// Not copyable; GUI thread only (the job runs on its own thread).
class BackgroundThread {
public:
    BackgroundThread() = default;
    BackgroundThread(const BackgroundThread&) = delete;
    BackgroundThread& operator=(const BackgroundThread&) = delete;
    ~BackgroundThread() { stop(); }

    /// Stops a job under way, then runs `job(cancel)` on a new thread.
    void start(std::function<void(const std::atomic<bool>& cancel)> job) {
        stop();
        cancel_ = false;
        thread_ = std::thread([this, job = std::move(job)] { job(cancel_); });
    }
    /// Asks the job to end and waits for it.
    void stop() {
        cancel_ = true;
        if (thread_.joinable()) thread_.join();
    }

private:
    std::atomic<bool> cancel_{false};
    std::thread thread_;
};

}  // namespace samuel::app
