#pragma once
/// Running a rule set on trials: the one place where a (rule set, trial) pair becomes an
/// episode, shared by `samuel test`, the learner's evaluation and the Figure-2 protocol.

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/learn/ga/interpreter.h"
#include "core/parallel.h"
#include "core/random.h"
#include "core/sim/episode.h"

namespace samuel::core {

/// The seeds of one trial.
struct TrialSeeds {
    std::uint64_t layout = 0;    ///< as accepted by `samuel layout --seed`
    std::uint64_t noise = 0;     ///< the profile's random knobs
    std::uint64_t decision = 0;  ///< the interpreter's tie-breaks
};

/// Seeds of trial t of a stream family: layout from `layoutStream`, the rest alongside.
TrialSeeds trialSeeds(std::uint64_t master, Stream layoutStream,
                      std::initializer_list<std::uint64_t> path);

/// What one trial of a rule set produced.
struct TrialRecord {
    EpisodeResult result;
    std::vector<std::uint8_t> active;   ///< per rule, bit per action
    std::vector<std::uint8_t> matched;  ///< per rule
    std::vector<Firing> firings;        ///< when recorded
};

/// Appends a trial record's bytes, for the job's other processes (distributedFill).
void packResult(std::string& out, const TrialRecord& r);
/// Reads what packResult() appended.
void unpackResult(ByteReader& in, TrialRecord& r);

/// Runs any controller on one trial: the trial's layout, noise and decision seeds.
EpisodeResult runTrial(Controller& controller, const Task& task, const Profile& profile,
                       const TrialSeeds& seeds, Trace* trace = nullptr);

/// Runs rule set rs on one trial.
TrialRecord runTrial(const RuleSet& rs, const Task& task, const Profile& profile,
                     const TrialSeeds& seeds, const InterpreterOptions& options,
                     Trace* trace = nullptr);

/// Folds one trial of rs into it: profit sharing with credit (when credit.learn), then each
/// rule's match and fire counters (the fire count is what a credit prior and exploration read).
void learnFromTrial(RuleSet& rs, const TrialRecord& trial, const CreditOptions& credit);

/// Totals over several trials.
struct TrialSummary {
    int trials = 0;
    int successes = 0;
    int collisions = 0;
    int timeouts = 0;
    double meanPayoff = 0;
    double meanSteps = 0;
    /// Adds one result.
    void add(const EpisodeResult& r);
    /// Successes / trials.
    double successRate() const { return trials ? double(successes) / trials : 0.0; }
};

/// Rule set rs (strengths frozen) on trials seeds(t), t < n, under profile p, summed in trial
/// order so the summary does not depend on the thread count (or the job's ranks: the trials
/// are distributed). With `cancel` raised the remaining trials are skipped.
TrialSummary playTrials(const RuleSet& rs, const Task& task, const Profile& p,
                        const InterpreterOptions& options, int n, int threads,
                        const std::function<TrialSeeds(std::size_t)>& seeds,
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace samuel::core
