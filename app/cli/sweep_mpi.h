#pragma once
/// `samuel sweep` across MPI ranks (issue #28): rank 0 hands runs to the other ranks as they
/// free up and writes the tables; the runs are the same as without MPI. Built when CMake finds
/// MPI (SAMUEL_HAVE_MPI); MPI starts only when a launcher (mpirun, srun) started this process.
#include <atomic>
#include <filesystem>
#include <functional>

#include "core/sweep/sweep_plan.h"

namespace samuel::app::cli {

/// True when mpirun or srun started this process (its environment says so).
bool launchedByMpi();

/// MPI for the life of the object: MPI_Init and MPI_Finalize.
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0;
    int size_ = 1;
};

/// What the coordinator reports as runs end: (runs done, running, left).
using SweepProgress = std::function<void(int done, int running, int left)>;

/// Runs every unfinished run of plan under out across the session's ranks: rank 0
/// coordinates (it runs none), the others run one at a time with `threads` threads. Returns
/// false on every rank when a run was interrupted (its progress is saved).
bool mpiSweep(const MpiSession& mpi, const core::SweepPlan& plan, const std::filesystem::path& out,
              int threads, const std::atomic<bool>* cancel, const SweepProgress& progress);

}  // namespace samuel::app::cli
