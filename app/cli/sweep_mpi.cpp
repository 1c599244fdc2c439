// A sweep's runs handed out over MPI ranks as they free up (runs differ in length).
#include "app/cli/sweep_mpi.h"

#include <mpi.h>

#include <chrono>
#include <deque>
#include <thread>

#include "core/sweep/sweep_run.h"

namespace samuel::app::cli {

namespace {
constexpr int kTag = 7;
// Messages are one int. From a worker: kReady (first), a finished run's index, or
// kInterrupted. From rank 0: a run's index, or kStop.
constexpr int kReady = -1, kStop = -2, kInterrupted = -3;
}  // namespace

bool mpiSweep(const MpiSession& mpi, const core::SweepPlan& plan, const std::filesystem::path& out,
              int threads, const std::atomic<bool>* cancel, const SweepProgress& progress) {
    if (mpi.rank() != 0) {
        int message = kReady;
        MPI_Send(&message, 1, MPI_INT, 0, kTag, MPI_COMM_WORLD);
        for (;;) {
            int task = kStop;
            MPI_Recv(&task, 1, MPI_INT, 0, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (task == kStop) break;
            const core::SweepRun& run = plan.runs[std::size_t(task)];
            const bool done = core::runSweepItem(run, out / run.dirName, threads, cancel);
            message = done ? task : kInterrupted;
            MPI_Send(&message, 1, MPI_INT, 0, kTag, MPI_COMM_WORLD);
        }
        int ok = 0;
        MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
        return ok != 0;
    }
    std::deque<int> pending;
    int done = 0;
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        if (core::sweepRunFinished(out / plan.runs[i].dirName))
            ++done;
        else
            pending.push_back(int(i));
    }
    int running = 0, stopped = 0;
    bool interrupted = false;
    const int workers = mpi.size() - 1;
    if (progress) progress(done, running, int(pending.size()));
    while (stopped < workers) {
        // Polled, not blocking: a blocked MPI_Recv spins a core that a worker could use.
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, kTag, MPI_COMM_WORLD, &flag, &status);
        if (!flag) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            continue;
        }
        int message = 0;
        MPI_Recv(&message, 1, MPI_INT, status.MPI_SOURCE, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (message >= 0) ++done, --running;
        if (message == kInterrupted) interrupted = true, --running;
        const bool more = !pending.empty() && !interrupted && !(cancel && cancel->load());
        const int task = more ? pending.front() : kStop;
        if (more) {
            pending.pop_front();
            ++running;
        } else {
            ++stopped;
        }
        MPI_Send(&task, 1, MPI_INT, status.MPI_SOURCE, kTag, MPI_COMM_WORLD);
        if (progress && message != kReady) progress(done, running, int(pending.size()));
    }
    int ok = interrupted || !pending.empty() ? 0 : 1;  // every rank returns the same
    MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return ok != 0;
}

}  // namespace samuel::app::cli
