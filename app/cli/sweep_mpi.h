#pragma once
/// `samuel sweep` across MPI ranks (issue #28): rank 0 hands runs to the other ranks as they
/// free up and writes the tables; the runs are the same as without MPI. Built when CMake finds
/// MPI (SAMUEL_HAVE_MPI); MPI starts only when a launcher (mpirun, srun) started this process.
#include <atomic>
#include <filesystem>
#include <functional>

#include "app/cli/mpi_job.h"
#include "core/sweep/sweep_plan.h"

namespace samuel::app::cli {

/// What the coordinator reports as runs end: (runs done, running, left).
using SweepProgress = std::function<void(int done, int running, int left)>;

/// Runs every unfinished run of plan under out across the session's ranks: rank 0
/// coordinates (it runs none), the others run one at a time with `threads` threads. Returns
/// false on every rank when a run was interrupted (its progress is saved).
bool mpiSweep(const MpiSession& mpi, const core::SweepPlan& plan, const std::filesystem::path& out,
              int threads, const std::atomic<bool>* cancel, const SweepProgress& progress);

}  // namespace samuel::app::cli
