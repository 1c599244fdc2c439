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

#include "core/learn/ga/generation.h"
#include "core/learn/ga/ledger.h"
#include "core/learn/ga/population.h"
#include "core/learn/ga/settings.h"
#include "core/learn/measure/protocol.h"
#include "core/learn/run/intervention.h"

namespace samuel::core {

/// The curve as the checkpoints hold it, and back (rows missing newer fields read as 0).
nlohmann::json curveToJson(const std::vector<GenerationRecord>& curve);
std::vector<GenerationRecord> curveFromJson(const nlohmann::json& j);
/// The experiment a checkpoint of the given format holds; throws std::runtime_error with
/// `notThis` when the format differs, or with every bad key.
Experiment checkpointExperiment(const nlohmann::json& checkpoint, const std::string& format,
                                const std::string& notThis);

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
    bool finished() const { return state_.generation > experiment_.ga.generations; }

    /// The generation evaluated by the next step().
    int generation() const { return state_.generation; }
    const Experiment& experiment() const { return experiment_; }
    const std::vector<GenerationRecord>& curve() const { return curve_; }
    const Champion& champion() const { return state_.champion; }
    const std::vector<Member>& population() const { return state_.population; }
    /// Everything the next generation starts from (generation.h).
    const LearnerState& state() const { return state_; }
    /// Summaries of the population as last evaluated, best first.
    const std::vector<MemberSummary>& lastSummaries() const { return state_.summaries; }
    /// The instruments: operator ledger, lineages, strengths (ledger.h).
    const Ledger& ledger() const { return state_.ledger; }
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
    // Interventions due at this generation, applied once before it is evaluated.
    void applyDueInterventions();

    Experiment experiment_;
    int threads_ = 0;
    LearnerState state_;
    std::vector<GenerationRecord> curve_;
    std::vector<Intervention> interventions_;
    int intervenedFor_ = -1;  // the generation whose interventions are in the population
};

}  // namespace samuel::core
