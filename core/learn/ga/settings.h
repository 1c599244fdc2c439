#pragma once
/// The settings of a run as values (task, profiles, GA, protocol, master seed): what the
/// learner needs, apart from the file format that reads and writes them (experiment.h).

#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/ga/interpreter.h"
#include "core/reference/reference_settings.h"
#include "core/sim/profile.h"
#include "core/sim/task.h"

namespace samuel::core {

/// How parents are chosen (spec §6): SAMUEL's fitness-proportional stochastic universal
/// sampling above a moving baseline, or linear ranking.
enum class Selection { Proportional, Ranking };
/// The name an experiment file gives it: "proportional" or "ranking".
inline const char* selectionName(Selection s) {
    return s == Selection::Ranking ? "ranking" : "proportional";
}

/// What one generation runs: the paper's single 20-trial evaluation, or SAMUEL-97's four
/// phases (gather experience, re-evaluate, cluster, fitness with strengths frozen).
enum class GenerationMode { Single, FourPhase };
/// The name an experiment file gives it: "single" or "four_phase".
inline const char* generationModeName(GenerationMode m) {
    return m == GenerationMode::FourPhase ? "four_phase" : "single";
}

/// Genetic-algorithm settings (spec §6).
struct GaSettings {
    int populationSize = 50;
    int trialsPerEvaluation = 20;
    bool commonLayouts = false;  ///< all rule sets of a generation train on the same layouts
    int generations = 50;
    Selection selection = Selection::Proportional;
    double baselineRate = 0.1;     ///< moving baseline's rate
    double rankingPressure = 1.5;  ///< expected offspring of the best (ranking)
    int elitism = 0;               ///< rule sets copied unchanged (0 = SAMUEL)
    bool eliteMemory = false;  ///< an elite's fitness averages all its evaluations, not the last
    double crossoverRate = 1.0;
    bool crossoverPairHomologs = true;   ///< a rule both parents hold goes once to each child
    bool crossoverPairVariants = false;  ///< so do one-gene variants of a rule (needs homologs)
    int newRulesPerGeneration = 2;       ///< rule-operator applications per rule set
    double operatorChance = 1.0;         ///< chance that a child gets them at all
    double shiftChance = 0.0;            ///< chance that a child gets a shift (operators.h)
    /// Paired screening before fitness: each changed child and its parent play this many
    /// layouts of their own; a child that scores less becomes its parent again (0: off).
    int screenTrials = 0;
    double mutateRate = 1, creepRate = 1, specializeRate = 1, generalizeRate = 1, coverRate = 1,
           avoidRate = 1, mergeRate = 1;
    bool specializeAllAttributes = false;  ///< specialize narrows open attributes too (SAMUEL)
    bool mutateAllAttributes = false;      ///< mutate may bound an open attribute (SAMUEL)
    double generalizeLevel = 0.1;  ///< SAMUEL-97 gen_level: generalize's window, range fraction×2
    int incubation = 5;            ///< generations before a rule may be deleted
    double minActivity = 0.1;      ///< below this activity an old rule is deleted (act_threshold)
    double minStrength = 0.1;      ///< below this strength an old rule is deleted (str_threshold)
    double activityUpdate = 0.5;   ///< act += update·(1−act) in a generation the rule was active
    double activityDecay = 0.8;    ///< act ×= decay every generation (act_decay)
    double newRulePenalty = 0.0;   ///< subtracted from an operator-made rule's inherited mean
    double newRuleActivity = 0.5;  ///< activity of a rule made by an operator
    double deleteTrigger = 0.05;   ///< delete only in rule sets of ≥ trigger·max_rules rules
    double subsumeFactor = 1.0;    ///< a rule is subsumed by a more general one this much stronger
    int maxRules = 256;
    int seedVariantMutations = 3;  ///< mutations/creeps per automatically made seed variant
    GenerationMode generationMode = GenerationMode::Single;
    /// Trials of each of four_phase's two experience phases (0: trials_per_evaluation).
    int experienceTrials = 0;
    /// Instrument: also run each member's primary parent on the member's fitness trials, so
    /// the operator ledger and the lineage hold paired gains (costs up to one more
    /// evaluation per generation; with common layouts one per distinct parent).
    bool pairedParents = false;
    /// Thompson sampling of strengths in the episodes that learn (InterpreterOptions::
    /// sampleStrengths); fitness phases that do not learn, the protocol and tests stay greedy.
    double explore = 0.0;
    CreditOptions credit;
    InterpreterOptions interpreter;
};

/// The Figure-2 measurement protocol (spec §7).
struct ProtocolSettings {
    int every = 5;          ///< checkpoint period in generations
    int candidates = 5;     ///< best rule sets tested at a checkpoint
    int screenTrials = 50;  ///< trials for each candidate
    int finalTrials = 200;  ///< trials for the best candidate
};

/// Which numbers move as one gene.
enum class GeneLinking {
    Equal,   ///< equal numbers of one attribute (or action)
    Mirror,  ///< also mirror images: left_/right_ twins alike, bearing and turn up to sign
    None,    ///< one gene per number token
};

/// SAMUEL's Lamarckian polish (issue #27; beyond SAMUEL-97, off unless `every` > 0): at every
/// `every`-th generation the `top` fittest members (or the `top` best of a `pick`) are polished
/// (polish.h) once evaluated, and a member whose polished numbers won polish's fresh comparison
/// carries them on into the Figure-2 point and breeding. Its episodes count in the run's.
struct LamarckSettings {
    int every = 0;  ///< generations between polishes (0: never)
    int from = -1;  ///< the first generation polished (-1: `every`)
    int top = 1;    ///< fittest members polished each time
    /// `pick`: when above `top`, this many of the fittest first play `pick_trials` common
    /// training layouts, and the `top` with the most successes are polished (a fitness on 20
    /// trials often ranks a lucky member first).
    int pick = 1;
    int pickTrials = 100;                      ///< `pick_trials`: layouts of that screening
    int episodes = 10000;                      ///< training episodes of each polish
    int population = 30;                       ///< candidates per iteration
    int trials = 30;                           ///< common layouts per candidate
    double sigma0 = 1.0;                       ///< initial step, in grid steps
    int checkpoints = 10;                      ///< validations of the search's mean
    int validationTrials = 1000;               ///< trials of each validation
    int finalTrials = 1000;                    ///< trials of the polished-against-input comparison
    GeneLinking linking = GeneLinking::Equal;  ///< `link`: which numbers move as one
};

/// The best kept (issue #36; off unless `pool` > 0): a pool of rule sets raced on common
/// training layouts every generation (keep.h). A challenger takes the champion's place only
/// when it has beaten it on the same layouts with the evidence of a one-sided McNemar test at
/// `confidence`; the champion is the Figure-2 pick and polish's, and every kept rule set is
/// put back into the next population. Its episodes count in the run's.
struct KeepSettings {
    int pool = 0;              ///< rule sets kept (0: off, the paper's learner)
    int challengers = 2;       ///< fittest new members entered each generation
    int trials = 20;           ///< race layouts every kept rule set plays each generation
    int firstTrials = 100;     ///< `first_trials`: race layouts of generation 0
    double confidence = 0.95;  ///< of the test a challenger must pass
};

/// A whole experiment.
struct Experiment {
    std::string name = "experiment";
    std::uint64_t masterSeed = 1;
    Task task;
    std::string trainingProfileName = "paper";
    std::string testProfileName = "paper";
    Profile trainingProfile;
    Profile testProfile;
    GaSettings ga;
    ProtocolSettings protocol;
    /// Where each Figure-2 point is played again on the same layouts, to see transfer
    /// (`transfer_profile`: a file without the key reads `reality`; empty: not measured).
    std::string transferProfileName;
    Profile transferProfile;
    LamarckSettings polish;
    KeepSettings keep;
    std::vector<std::string> seedFiles;  ///< resolved paths of the seed rule sets
    /// How many of generation 0's automatically made variants each seed contributes, as
    /// shares (`seed_weights`, one per seed); empty: equal shares, in seed order.
    std::vector<double> seedWeights;
    /// `learner`: SAMUEL (default) or the reference learner with its `reference` settings.
    LearnerKind learner = LearnerKind::Samuel;
    ReferenceSettings reference;
};

}  // namespace samuel::core
