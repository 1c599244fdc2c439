#pragma once
/// Sweep plans (`*.sweep.json`, docs/sweeps.md, issue #28): configurations of experiments,
/// each with every combination of its `set` values, times every master seed. A plan is read
/// whole and checked before any run starts.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/learn/ga/settings.h"

namespace samuel::core {

/// One run of a sweep: its experiment resolved, its overrides and master seed applied.
struct SweepRun {
    std::string configuration;  ///< the configuration's name
    std::string overrides;      ///< "ga.alpha=0.002;ga.generations=6" ("" without `set`)
    std::uint64_t masterSeed = 1;
    std::string dirName;  ///< its run directory under the sweep's, e.g. "tuned-2-s3"
    Experiment experiment;
};

/// A plan, expanded: runs in plan order (configurations, combinations, then seeds).
struct SweepPlan {
    std::string name;
    std::vector<SweepRun> runs;
};

/// Reads and expands a plan file. Throws std::runtime_error naming the file and every bad
/// key (unknown keys, empty grids, seeds that are not numbers, experiments that do not
/// exist or do not read) before anything runs.
SweepPlan loadSweepPlan(const std::filesystem::path& path);

}  // namespace samuel::core
