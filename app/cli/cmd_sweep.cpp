// samuel sweep: a plan's runs, each an ordinary run directory, on this machine's threads or
// across MPI ranks; then sweep.csv and summary.csv.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "core/resources.h"
#include "core/sweep/sweep_run.h"
#include "core/sweep/sweep_table.h"
#ifdef SAMUEL_HAVE_MPI
#include "app/cli/sweep_mpi.h"
#endif

namespace samuel::app::cli {

namespace {

struct Opts {
    std::string plan;
    std::string out;
    int threads = 0;
    int jobs = 0;
    bool json = false;
    bool quiet = false;
};

// "sweep: 3 done, 2 running, 5 left, about 0:40 left" on stderr, from this session's pace.
class Progress {
public:
    Progress(bool quiet, int workers) : quiet_(quiet), workers_(std::max(1, workers)) {}
    void operator()(int done, int running, int left) {
        std::lock_guard<std::mutex> lock(m_);
        if (first_ < 0) first_ = done;
        if (quiet_) return;
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
        const int here = done - first_;
        std::string eta = "";
        if (here > 0) {
            const int t = int(s / here * (left + running) / workers_ + 0.5);
            char buf[48];
            std::snprintf(buf, sizeof buf, ", about %d:%02d left", t / 60, t % 60);
            eta = buf;
        }
        std::cerr << "sweep: " << done << " done, " << running << " running, " << left << " left"
                  << eta << "\n";
    }

private:
    bool quiet_;
    int workers_;
    int first_ = -1;
    std::mutex m_;
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

// Several runs at once on this machine's threads, each with its share of them.
bool localSweep(const core::SweepPlan& plan, const std::filesystem::path& out, const Opts& o,
                std::atomic<bool>& interrupted) {
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < plan.runs.size(); ++i)
        if (!core::sweepRunFinished(out / plan.runs[i].dirName)) todo.push_back(i);
    const int cores =
        o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    const int jobs = std::clamp(o.jobs > 0 ? o.jobs : cores, 1, std::max(1, int(todo.size())));
    const int each = std::max(1, cores / jobs);
    std::atomic<std::size_t> next{0};
    std::atomic<int> done{int(plan.runs.size() - todo.size())}, running{0};
    std::atomic<bool> stopped{false};
    Progress progress(o.quiet, jobs);
    progress(done, 0, int(todo.size()));
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&] {
        for (std::size_t k; !interrupted && (k = next++) < todo.size();) {
            ++running;
            const core::SweepRun& run = plan.runs[todo[k]];
            try {
                if (core::runSweepItem(run, out / run.dirName, each, &interrupted))
                    ++done;
                else
                    stopped = true;
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::current_exception();
                interrupted = true;
            }
            --running;
            progress(done, running,
                     int(todo.size()) - std::min(int(todo.size()), int(next.load())));
        }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    return !stopped && !interrupted;
}

// sweep.csv and summary.csv from every finished run; the rows for --json.
std::vector<core::SweepRow> writeTables(const core::SweepPlan& plan,
                                        const std::filesystem::path& out) {
    std::vector<core::SweepRow> rows;
    for (const core::SweepRun& run : plan.runs)
        if (core::sweepRunFinished(out / run.dirName))
            rows.push_back(core::readSweepRow(run, out / run.dirName));
    core::writeFileAtomic(out / "sweep.csv", core::sweepCsv(rows));
    core::writeFileAtomic(out / "summary.csv", core::sweepSummaryCsv(rows));
    return rows;
}

int finishSweep(const core::SweepPlan& plan, const std::filesystem::path& out, const Opts& o,
                bool complete) {
    const auto rows = writeTables(plan, out);
    if (!complete) {
        std::cerr << "interrupted: " << rows.size() << " of " << plan.runs.size()
                  << " runs finished, the others saved; go on with the same command\n";
        return 130;
    }
    if (o.json) {
        nlohmann::json j = {{"plan", plan.name}, {"runs", rows.size()}, {"out", out.string()}};
        std::cout << j.dump(2) << "\n";
    } else {
        std::cout << "sweep '" << plan.name << "': " << rows.size() << " runs -> "
                  << (out / "sweep.csv").string() << ", " << (out / "summary.csv").string() << "\n";
    }
    return 0;
}

}  // namespace

Action addSweep(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "sweep",
        "Run a sweep plan (*.sweep.json): every run an ordinary run directory under "
        "--out, then sweep.csv and summary.csv; under mpirun or srun across the ranks");
    auto o = std::make_shared<Opts>();
    cmd->add_option("--plan", o->plan, "Sweep plan (*.sweep.json)")->required();
    cmd->add_option("--out", o->out, "Sweep directory (run directories, sweep.csv, summary.csv)")
        ->required();
    cmd->add_option("--threads", o->threads,
                    "Threads: on this machine in all (0 = all cores); under MPI per rank");
    cmd->add_option("--jobs", o->jobs, "Runs at once without MPI (0 = one per thread)");
    cmd->add_flag("--json", o->json, "Print one JSON object at the end");
    cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
    return [=]() {
        const core::SweepPlan plan = core::loadSweepPlan(o->plan);  // every error before a run
        const std::filesystem::path out(o->out);
        std::filesystem::create_directories(out);
        core::checkSweepRuns(plan, out);  // a changed plan never mixes with older runs
        std::atomic<bool>& interrupted = catchInterrupts();
#ifdef SAMUEL_HAVE_MPI
        if (launchedByMpi()) {
            MpiSession mpi;
            if (mpi.size() > 1) {
                Progress progress(o->quiet || mpi.rank() != 0, mpi.size() - 1);
                const bool complete =
                    mpiSweep(mpi, plan, out, std::max(1, o->threads), &interrupted,
                             [&](int d, int r, int l) { progress(d, r, l); });
                return mpi.rank() == 0 ? finishSweep(plan, out, *o, complete)
                                       : (complete ? 0 : 130);
            }
        }
#endif
        const bool complete = localSweep(plan, out, *o, interrupted);
        return finishSweep(plan, out, *o, complete);
    };
}

}  // namespace samuel::app::cli
