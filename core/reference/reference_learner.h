#pragma once
/// The reference learner (issue #12): CMA-ES (pagmo2) over an MLP policy on the same task,
/// trials and Figure-2 protocol as SAMUEL, so the two curves share a chart. Synchronous and
/// deterministic: the same master seed gives the same records for any thread count and after
/// a resume. One owner at a time.

#include <atomic>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <vector>

#include "core/learn/ga/learner.h"
#include "core/learn/run/experiment.h"
#include "core/reference/mlp_policy.h"

namespace samuel::core {

/// The best policy measured so far (on the protocol's final trials).
struct PolicyChampion {
    MlpPolicy policy;
    int generation = -1;
    double successRate = -1;
};

/// Runs a `"learner": "cmaes-mlp"` experiment generation by generation. A generation is one
/// CMA-ES iteration: λ candidate policies, each on `reference.trials` training trials.
class ReferenceLearner {
public:
    /// Starts a run: the distribution's mean at the all-zero network, σ = reference.sigma0.
    explicit ReferenceLearner(Experiment experiment, int threads = 0);
    /// Resumes from a checkpoint written by checkpointJson().
    static ReferenceLearner fromCheckpoint(const nlohmann::json& checkpoint, int threads = 0);
    ReferenceLearner(ReferenceLearner&&) noexcept;
    ReferenceLearner& operator=(ReferenceLearner&&) noexcept;
    ~ReferenceLearner();

    /// Evaluates one generation, measures it when due, and updates the distribution. Returns
    /// nullopt, with the learner unchanged, when cancel became true.
    std::optional<GenerationRecord> step(const std::atomic<bool>* cancel = nullptr);
    bool finished() const { return generation_ > lastGeneration(); }
    /// The last generation: `reference.generations`, or fewer when `reference.episodes` pays
    /// for fewer (each generation costs λ × trials episodes).
    int lastGeneration() const;
    int generation() const { return generation_; }
    const Experiment& experiment() const { return experiment_; }
    const std::vector<GenerationRecord>& curve() const { return curve_; }
    const PolicyChampion& champion() const { return champion_; }
    /// The distribution's mean after the last generation, as a policy.
    MlpPolicy meanPolicy() const;
    /// λ, the candidates per generation.
    int populationSize() const;
    void setThreads(int threads) { threads_ = threads; }
    int threads() const { return threads_; }
    /// Everything needed to resume (the CMA-ES state as pagmo's archive text).
    nlohmann::json checkpointJson() const;
    /// Policy p on n trials of a test stream of the experiment.
    TrialSummary test(const MlpPolicy& p, Stream stream, int n,
                      const std::atomic<bool>* cancel = nullptr) const;

private:
    ReferenceLearner() = default;
    MlpPolicy policyOf(const std::vector<double>& x, const std::string& name) const;
    // Tests the candidates by the Figure-2 protocol into rec; the index of the one tested on
    // the final trials, or -1 when cancelled.
    int measureFigure2(const std::vector<MlpPolicy>& candidates, GenerationRecord& rec,
                       const std::atomic<bool>* cancel) const;

    struct State;  // pagmo's algorithm; kept out of this header
    Experiment experiment_;
    int threads_ = 0;
    int generation_ = 0;
    long long episodes_ = 0;
    std::vector<double> mean_;
    std::vector<GenerationRecord> curve_;
    PolicyChampion champion_;
    std::unique_ptr<State> state_;
};

}  // namespace samuel::core
