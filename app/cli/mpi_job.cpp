// MPI's session and the world as a process group for the core's distributed loops.
#include "app/cli/mpi_job.h"

#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace samuel::app::cli {

bool launchedByMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
        if (std::getenv(v)) return true;
    return false;
}

MpiSession::MpiSession() {
    // Worker threads run trials, only this thread calls MPI.
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    MPI_Finalize();
}

void MpiSession::abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);  // MPI_Abort does not return; this says so to the compiler
}

namespace {

// Waits for a non-blocking collective, yielding the core between polls: a rank done with its
// share leaves the core to a rank still computing when there are more ranks than cores, and
// polls at once when there are not (a sleep would add its length to every gather's steps).
void await(MPI_Request& request) {
    for (;;) {
        int done = 0;
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return;
        std::this_thread::yield();
    }
}

class WorldGroup : public core::ProcessGroup {
public:
    explicit WorldGroup(const MpiSession& s) : rank_(s.rank()), size_(s.size()) {}
    int rank() const override { return rank_; }
    int size() const override { return size_; }

    std::vector<std::string> allGather(const std::string& mine) override {
        if (mine.size() > std::size_t(INT_MAX))
            throw std::runtime_error("a rank's results exceed 2 GB in one gather");
        const int length = static_cast<int>(mine.size());
        const auto n = static_cast<std::size_t>(size_);
        std::vector<int> lengths(n), offsets(n);
        MPI_Request request;
        MPI_Iallgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD, &request);
        await(request);
        long long total = 0;
        for (int r = 0; r < size_; ++r) {
            offsets[std::size_t(r)] = static_cast<int>(total);
            total += lengths[std::size_t(r)];
        }
        if (total > INT_MAX)
            throw std::runtime_error("the ranks' results exceed 2 GB in one gather");
        std::string all(std::size_t(total), '\0');
        MPI_Iallgatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(),
                        MPI_CHAR, MPI_COMM_WORLD, &request);
        await(request);
        std::vector<std::string> parts(n);
        for (int r = 0; r < size_; ++r)
            parts[std::size_t(r)] = all.substr(std::size_t(offsets[std::size_t(r)]),
                                               std::size_t(lengths[std::size_t(r)]));
        return parts;
    }

private:
    int rank_, size_;
};

}  // namespace

std::unique_ptr<core::ProcessGroup> worldGroup(const MpiSession& session) {
    return std::make_unique<WorldGroup>(session);
}

}  // namespace samuel::app::cli
