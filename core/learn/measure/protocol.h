#pragma once
/// The measurement protocol (spec §7): rule sets, baselines and any controller on the test
/// trials of an experiment, and the Figure-2 point of a generation.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/ga/settings.h"
#include "core/learn/measure/trials.h"
#include "core/random.h"
#include "core/rules/rule_set.h"

namespace samuel::core {

/// A hand-coded reactive baseline measured on a run's test trials (docs/results.md).
struct BaselineScore {
    std::string name;
    TrialSummary summary;
};

/// The baselines "gap" (whole sonar ring) and "side-aware" (virtual sensors) on the final
/// test trials of experiment e, the layouts of every Figure-2 point: where a learned rule
/// set stands against known reactive behaviour. Deterministic for any thread count.
/// With `cancel` raised it returns early with partial scores, to be discarded.
std::vector<BaselineScore> measureBaselines(const Experiment& e, int threads = 0,
                                            const std::atomic<bool>* cancel = nullptr);

/// Any controller (a fresh one from make() per trial) on the first n trials of a test stream
/// of experiment e, on its test profile. Deterministic for any thread count.
TrialSummary testControllerOnTrials(const Experiment& e, Stream stream, int n, int threads,
                                    const std::atomic<bool>* cancel,
                                    const std::function<std::unique_ptr<Controller>()>& make);

/// Rule set rs on the first n trials of a test stream of experiment e under profile p
/// (strengths frozen): one result per trial, in trial order, for pairing across profiles.
std::vector<EpisodeResult> playTestTrials(const Experiment& e, const Profile& p, const RuleSet& rs,
                                          Stream stream, int n, int threads = 1,
                                          const std::atomic<bool>* cancel = nullptr);

/// Rule set rs on the first n trials of a test stream of experiment e (its test profile,
/// strengths frozen): what the Figure-2 protocol measures. Deterministic for any thread count.
TrialSummary testOnTrials(const Experiment& e, const RuleSet& rs, Stream stream, int n,
                          int threads = 1, const std::atomic<bool>* cancel = nullptr);

/// A Figure-2 point: the candidates (best first) each on the screening trials, the one with
/// the most successes on the final trials.
struct Figure2Point {
    int candidate = -1;       ///< index into the candidates of the one tested further
    int screenSuccesses = 0;  ///< its successes on the screening trials
    TrialSummary final;       ///< its result on the final trials
};
/// Measures the point for `candidates` (best first; protocol.candidates of them are used);
/// nullopt when cancelled.
std::optional<Figure2Point> measureFigure2(const Experiment& e,
                                           const std::vector<const RuleSet*>& candidates,
                                           int threads, const std::atomic<bool>* cancel);

}  // namespace samuel::core
