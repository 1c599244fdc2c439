#pragma once
/// MPI for the commands that run across ranks (issue #28): the session, and the process group
/// `samuel learn --mpi` gives the core's distributed loops. Built when CMake finds MPI
/// (SAMUEL_HAVE_MPI); MPI starts only when a launcher (mpirun, srun) started this process.
#include <memory>

#include "core/parallel.h"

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
    /// Ends the whole job with `code` (MPI_Abort): one rank's error must not leave the
    /// others waiting in a collective.
    [[noreturn]] void abort(int code) const;

private:
    int rank_ = 0;
    int size_ = 1;
};

/// MPI_COMM_WORLD as the core's ProcessGroup. Its gathers wait by polling and yielding, so a
/// rank that finished its share leaves the core to ranks still computing (ranks are often
/// more than cores).
std::unique_ptr<core::ProcessGroup> worldGroup(const MpiSession& session);

}  // namespace samuel::app::cli
