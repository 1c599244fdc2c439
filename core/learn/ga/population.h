#pragma once
/// Members of the population and what their evaluation taught about their rules.

#include <cstdint>
#include <vector>

#include "core/learn/ga/settings.h"
#include "core/learn/measure/trials.h"
#include "core/rules/rule_set.h"

namespace samuel::core {

/// A sensor reading at which a rule fired, and the payoff of that episode.
struct Evidence {
    SensorState sensors{};
    double payoff = 0;
    bool partial = false;
};

/// What one evaluation taught about a rule set, for the operators of the next generation.
struct EvaluationLog {
    std::vector<double> payoffs;               ///< per trial
    std::vector<std::vector<Evidence>> rules;  ///< per rule: sampled firings
    std::vector<int> bestSequence;             ///< rules fired in step order, best episode
    std::vector<double> activePayoff;          ///< per rule: summed payoff of its active trials
    std::vector<int> activeTrials;             ///< per rule: trials in which it was active
};

/// How a member was made from the generation before (read by the instruments, ledger.h).
struct Breeding {
    std::string parent;            ///< the primary parent's name (empty in generation 0)
    std::string mate;              ///< the crossover partner (empty when copied)
    std::vector<std::string> ops;  ///< operators that added a rule, in order ("elite" for one)
    int deleted = 0;               ///< rules the delete step removed
    RuleSet parentRules;           ///< the primary parent as evaluated, for paired trials
};

/// The primary parent's score on the member's own trials (when measured).
struct PairedScore {
    bool measured = false;
    double payoff = 0;  ///< the parent's mean payoff on the member's trials
    int successes = 0;  ///< the parent's successes there
};

/// One individual.
struct Member {
    RuleSet rules;
    int born = 0;           ///< generation it was created
    double fitness = 0;     ///< mean payoff of its last evaluation (with elite_memory: of all)
    double pastPayoff = 0;  ///< summed payoffs of its earlier evaluations (an elite's)
    int pastTrials = 0;     ///< trials of its earlier evaluations
    int successes = 0;      ///< successes in its last evaluation
    int trials = 0;
    EvaluationLog log;
    Breeding breeding;
    PairedScore paired;
};

/// Folds the trials of one rule set into its member: fitness, profit sharing in trial order,
/// rule counters and activity, and the evidence the operators use.
void absorbTrials(Member& m, const std::vector<TrialRecord>& trials, const GaSettings& ga,
                  bool learn, Rng& rng);

/// Builds the next generation from an evaluated population.
/// `baseline` is updated (spec §6.1) and used for selection.
std::vector<Member> breed(const std::vector<Member>& population, const GaSettings& ga,
                          const AttributeTable& table, int nextGeneration, double& baseline,
                          Rng& rng);

/// Applies `count` randomly drawn rule operators to m (spec §6.3), using its log.
void applyOperators(Member& m, const GaSettings& ga, const AttributeTable& table, int generation,
                    int count, Rng& rng);

/// Deletes weak, inactive and subsumed rules, then randomly down to the maximum (spec §6.4).
/// Returns how many rules it removed.
int deleteRules(RuleSet& rs, const GaSettings& ga, const AttributeTable& table, int generation,
                Rng& rng);

/// Crossover of whole rules with clusters from each parent's best episode (spec §6.2).
/// With pairHomologs, a rule held by both parents sends one copy to each child; with
/// pairVariants too, so do two rules that differ in one gene (a bound or an action value).
void crossover(const Member& a, const Member& b, RuleSet& childA, RuleSet& childB, Rng& rng,
               bool pairHomologs = true, bool pairVariants = false);

/// How many variants each seed contributes to a generation 0 of `populationSize`: the seeds
/// take one place each, the rest is shared by weight (largest remainder, ties to the earlier
/// seed); no weights (or a wrong number of them): equal shares.
std::vector<int> variantsPerSeed(std::size_t seeds, int populationSize,
                                 const std::vector<double>& weights = {});
/// The heterogeneous initial population: each seed once, then variants of the seeds, made in
/// rounds over the seeds until each has its share (variantsPerSeed).
std::vector<Member> initialPopulation(const std::vector<RuleSet>& seeds, const GaSettings& ga,
                                      const AttributeTable& table, Rng& rng,
                                      const std::vector<double>& weights = {});

}  // namespace samuel::core
