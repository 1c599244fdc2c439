#pragma once
/// One generation of SAMUEL as a function (spec §6-7): the run's state in, the next state and
/// the generation's record out. Evaluation (one pass or SAMUEL-97's four phases, optional
/// screening and paired parent trials), the instruments' ledger, the Figure-2 point when due,
/// and breeding.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/ga/keep.h"
#include "core/learn/ga/ledger.h"
#include "core/learn/ga/population.h"
#include "core/learn/ga/settings.h"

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
    /// The Figure-2 point's rule set on the same final layouts under the experiment's
    /// transfer profile (`reality` by default), fraction; -1: not measured.
    double reality200SuccessRate = -1;
    int polished = 0;        ///< members the Lamarckian polish worked on (settings.h)
    int polishImproved = 0;  ///< of them, those that took polished numbers
    bool operator==(const GenerationRecord&) const = default;
};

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

/// Everything a generation changes: the population and what the run has learned so far.
struct LearnerState {
    int generation = 0;   ///< the generation the population is (to be evaluated next)
    double baseline = 0;  ///< the moving selection baseline
    std::vector<Member> population;
    Champion champion;
    std::vector<MemberSummary> summaries;  ///< the population as last evaluated, best first
    Ledger ledger;                         ///< the instruments (ledger.h)
    int nextRuleId = 1;
    long long episodes = 0;       ///< training episodes so far
    std::vector<KeptEntry> kept;  ///< the best kept, champion first (keep.h; empty when off)
    long long raced = 0;          ///< race layouts played so far
    std::string keptLine;         ///< what the last race did, for run.log (not checkpointed)
};

/// Gives every rule of s's population without an identity the next one.
void assignRuleIds(LearnerState& s);

/// A generation's outcome: the state to go on from and the generation's curve row.
struct Evolved {
    LearnerState state;
    GenerationRecord record;
};

/// Evaluates `state`'s generation, measures its Figure-2 point when due and breeds the next
/// (none after the last generation). nullopt when cancel becomes true between episodes; the
/// caller's state is untouched either way, since the function works on its own copy.
std::optional<Evolved> evolveGeneration(const Experiment& experiment, LearnerState state,
                                        int threads, const std::atomic<bool>* cancel = nullptr);

}  // namespace samuel::core
