// The learner: a run's state, generation after generation, with interventions and a curve.
#include "core/learn/ga/learner.h"

#include <algorithm>
#include <stdexcept>

#include "core/rules/rule_text.h"

namespace samuel::core {

Learner::Learner(Experiment experiment, std::vector<RuleSet> seeds, int threads)
    : experiment_(std::move(experiment)), threads_(threads) {
    if (seeds.empty())
        for (const auto& f : experiment_.seedFiles) seeds.push_back(loadRuleSet(f));
    if (seeds.empty()) throw std::runtime_error("an experiment needs at least one seed rule set");
    for (auto& s : seeds)
        if (s.name.empty()) s.name = "seed";
    Rng rng(deriveSeed(experiment_.masterSeed, Stream::Initial));
    state_.population =
        initialPopulation(seeds, experiment_.ga, defaultAttributes(), rng, experiment_.seedWeights);
    assignRuleIds(state_);
}

TrialSummary Learner::test(const RuleSet& rs, Stream stream, int n,
                           const std::atomic<bool>* cancel) const {
    return testOnTrials(experiment_, rs, stream, n, threads_, cancel);
}

void Learner::planIntervention(Intervention iv) {
    const int g = state_.generation;
    if (iv.generation < g || (iv.generation == g && intervenedFor_ == g))
        throw std::invalid_argument("generation " + std::to_string(iv.generation) +
                                    " has begun; an intervention applies to a later one");
    // Stable by generation: interventions of one generation apply in the order made.
    auto at = std::upper_bound(
        interventions_.begin(), interventions_.end(), iv.generation,
        [](int from, const Intervention& other) { return from < other.generation; });
    interventions_.insert(at, std::move(iv));
}

void Learner::applyDueInterventions() {
    const int g = state_.generation;
    if (intervenedFor_ == g) return;
    // Before anything of this generation runs, so a replay applies them at the same point.
    bool applied = false;
    for (const Intervention& iv : interventions_)
        if (iv.generation == g) applyIntervention(state_.population, iv), applied = true;
    intervenedFor_ = g;
    if (applied) assignRuleIds(state_);
}

std::optional<GenerationRecord> Learner::step(const std::atomic<bool>* cancel) {
    if (finished()) return std::nullopt;
    applyDueInterventions();
    // The generation runs on its own copy of the state: cancelled, the learner is as it was.
    std::optional<Evolved> next = evolveGeneration(experiment_, state_, threads_, cancel);
    if (!next) return std::nullopt;
    state_ = std::move(next->state);
    curve_.push_back(next->record);
    return next->record;
}

}  // namespace samuel::core
