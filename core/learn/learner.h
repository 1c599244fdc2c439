#pragma once
/// The learner: SAMUEL's generation loop with the Figure-2 protocol (spec §6-7).
/// Synchronous and deterministic: the same master seed gives the same records for any
/// thread count and after a resume from a checkpoint. Not thread-safe: one owner at a time
/// (the GUI's worker thread or the CLI's main thread).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/intervention.h"
#include "core/learn/ledger.h"
#include "core/learn/population.h"
#include "core/learn/protocol.h"
#include "core/learn/settings.h"

namespace samuel::core {

/// One row of the learning curve (values only, for files, charts and the CLI).
struct GenerationRecord {
    int generation = 0;
    double bestFitness = 0;
    double meanFitness = 0;
    double worstFitness = 0;
    double meanRules = 0;
    int minRules = 0;
    int maxRules = 0;
    double baseline = 0;            ///< the selection baseline after this generation
    int bestSuccesses = 0;          ///< training successes of the fittest rule set
    bool checkpoint = false;        ///< a Figure-2 point was measured
    int test50BestSuccesses = 0;    ///< most successes of the candidates, out of screenTrials
    double test200SuccessRate = 0;  ///< the Figure-2 point, fraction
    std::string testedRuleSet;      ///< name of the rule set behind the point
    long long episodes = 0;         ///< training episodes used up to and including this one
    bool operator==(const GenerationRecord&) const = default;
};

/// The curve as the checkpoints hold it, and back (rows missing newer fields read as 0).
nlohmann::json curveToJson(const std::vector<GenerationRecord>& curve);
std::vector<GenerationRecord> curveFromJson(const nlohmann::json& j);
/// The experiment a checkpoint of the given format holds; throws std::runtime_error with
/// `notThis` when the format differs, or with every bad key.
Experiment checkpointExperiment(const nlohmann::json& checkpoint, const std::string& format,
                                const std::string& notThis);

/// The best rule set measured so far.
struct Champion {
    RuleSet rules;
    int generation = -1;
    double successRate = -1;  ///< on the final trials
    bool operator==(const Champion&) const = default;
};

/// A snapshot of one member for views (value copy).
struct MemberSummary {
    std::string name;
    std::string origin;
    int born = 0;
    double meanRuleAge = 0;  ///< generations since its rules were made, averaged
    double fitness = 0;
    int successes = 0;
    int trials = 0;
    int rules = 0;
    RuleSet ruleSet;  ///< as evaluated (strengths after its evaluation)
};

/// Runs an experiment generation by generation.
class Learner {
public:
    /// Starts a run from seed rule sets (the experiment's, or those given).
    Learner(Experiment experiment, std::vector<RuleSet> seeds, int threads = 0);
    /// Resumes from a checkpoint written by checkpointJson().
    static Learner fromCheckpoint(const nlohmann::json& checkpoint, int threads = 0);

    /// Evaluates the current generation, measures it when due, and breeds the next.
    /// Returns its record. Stops early (returning nullopt) when cancel becomes true between
    /// episodes; the learner is then unchanged.
    std::optional<GenerationRecord> step(const std::atomic<bool>* cancel = nullptr);
    /// True when every generation has run.
    bool finished() const { return generation_ > experiment_.ga.generations; }

    /// The generation evaluated by the next step().
    int generation() const { return generation_; }
    const Experiment& experiment() const { return experiment_; }
    const std::vector<GenerationRecord>& curve() const { return curve_; }
    const Champion& champion() const { return champion_; }
    const std::vector<Member>& population() const { return population_; }
    /// Summaries of the population as last evaluated, best first.
    const std::vector<MemberSummary>& lastSummaries() const { return summaries_; }
    /// The instruments: operator ledger, lineages, strengths (ledger.h).
    const Ledger& ledger() const { return ledger_; }
    /// Plans an intervention (intervention.h); it is applied when the step of its generation
    /// begins. One for a generation already evaluated throws std::invalid_argument.
    void planIntervention(Intervention iv);
    /// Every intervention of the run, applied and planned, in the order they apply.
    const std::vector<Intervention>& interventions() const { return interventions_; }
    void setThreads(int threads) { threads_ = threads; }
    int threads() const { return threads_; }

    /// Everything needed to resume, as JSON (rule sets in the text format).
    nlohmann::json checkpointJson() const;

    /// Measures rule set rs on n test trials of the given stream (strengths frozen).
    TrialSummary test(const RuleSet& rs, Stream stream, int n,
                      const std::atomic<bool>* cancel = nullptr) const;

private:
    Learner() = default;
    bool evaluate(int phaseSeed, bool learn, bool record, const std::atomic<bool>* cancel);
    // The seeds of member i's trial t in a training phase (common layouts: one set for all).
    TrialSeeds trainingSeeds(std::uint64_t phase, int member, std::size_t trial) const;
    // ga.screen_trials: a changed child worse than its parent on paired screening trials
    // becomes its parent again, before the fitness evaluation.
    bool screenChildren(const std::atomic<bool>* cancel);
    // Runs each member's primary parent on the member's trials of `phase` (the instrument).
    bool evaluateParents(int phase, const std::atomic<bool>* cancel);
    // Gives every rule without an identity the next one.
    void assignRuleIds();
    // The steps of step(), in order; the evaluations return false when cancelled.
    void applyDueInterventions();
    bool evaluateGeneration(const std::atomic<bool>* cancel);
    // The record and the summaries of the evaluated generation; order: members best first.
    GenerationRecord summarize(std::vector<int>& order);
    // The Figure-2 point, when due, into rec (and the champion); false when cancelled.
    bool measurePoint(GenerationRecord& rec, const std::vector<int>& order,
                      const std::atomic<bool>* cancel);

    Experiment experiment_;
    int threads_ = 0;
    int generation_ = 0;
    double baseline_ = 0;
    std::vector<Member> population_;
    std::vector<GenerationRecord> curve_;
    Champion champion_;
    std::vector<MemberSummary> summaries_;
    Ledger ledger_;
    int nextRuleId_ = 1;
    std::vector<Intervention> interventions_;
    int intervenedFor_ = -1;  // the generation whose interventions are in population_
    long long episodes_ = 0;  // training episodes so far
};

}  // namespace samuel::core
