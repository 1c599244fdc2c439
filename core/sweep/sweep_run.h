#pragma once
/// One run of a sweep carried to its end in its own run directory (an ordinary one: `samuel
/// learn --resume`, the Studio and every tool read it), and the row the sweep's tables hold
/// for it, read back from that directory's files.
#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/sweep/sweep_plan.h"

namespace samuel::core {

/// What sweep.csv holds for one run.
struct SweepRow {
    std::string run;  ///< the run directory's name
    std::string configuration;
    std::string overrides;
    std::uint64_t masterSeed = 0;
    std::vector<std::pair<int, double>> points;  ///< (generation, Figure-2 success), in order
    int championGeneration = -1;
    double championTest = -1;      ///< on the final test trials
    double championFresh = -1;     ///< on the fresh re-test
    double championTransfer = -1;  ///< the fresh re-test under the transfer profile
    long long episodes = 0;
    double seconds = 0;  ///< run time, from run.log (timing)
    std::string host;    ///< where it ran last (timing)
};

/// Checks that every run directory of plan already under out holds the plan's experiment
/// for that run; throws std::runtime_error naming each that holds another (a changed plan
/// resumed into an old sweep) before anything runs.
void checkSweepRuns(const SweepPlan& plan, const std::filesystem::path& out);

/// Whether the run in dir has finished (its summary.json is written).
bool sweepRunFinished(const std::filesystem::path& dir);

/// Runs `run` in dir to its end: a new run, or the resume of an interrupted one from its
/// checkpoint; a finished one is left as it is. false when cancel became true (what is done
/// is saved, and the next call resumes it).
bool runSweepItem(const SweepRun& run, const std::filesystem::path& dir, int threads,
                  const std::atomic<bool>* cancel);

/// The row of a finished run, from dir's curve.csv, summary.json and run.log.
SweepRow readSweepRow(const SweepRun& run, const std::filesystem::path& dir);

}  // namespace samuel::core
