#pragma once
/// Distilling a policy into a rule set (issue #38): imitation with the learner in the loop
/// (DAgger: the policy's own rollouts first, then the states each round's rule set visits, each
/// labelled by the policy), rules grown to a budget on the attribute grid (rule_tree.h), the
/// best round chosen on common validation layouts, then polish (polish.h). Every episode is
/// counted; the same seed gives the same text for any thread count.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/distill/rule_tree.h"
#include "core/learn/ga/settings.h"
#include "core/learn/measure/trials.h"
#include "core/reference/mlp_policy.h"

namespace samuel::core {

/// How to distil.
struct DistillSettings {
    RuleTreeSettings tree;       ///< the rule budget and how the trees grow
    long long episodes = 40000;  ///< every episode: rollouts, validation, polish, annotation
    int roundTrials = 300;       ///< rollouts per round
    int rounds = 12;             ///< rounds of DAgger (the first rolls the policy out)
    int validationTrials = 500;  ///< common layouts the rounds' best are compared on
    int finalists = 3;           ///< rounds compared on the validation layouts
    /// The states of a rollout's last `crashSteps` decisions before a collision weigh this
    /// much (the others 1): where a choice mattered, as VIPER weights by what a state risks.
    double crashWeight = 5;
    int crashSteps = 10;
    bool polish = true;      ///< polish the chosen rule set with the episodes left
    std::uint64_t seed = 1;  ///< every layout and the polish's seed
};

/// What one round did, for progress.
struct DistillRound {
    int round = 0;
    int rounds = 0;
    int rules = 0;           ///< rules of the set this round's rollouts ran (0: the policy)
    double success = 0;      ///< success of those rollouts
    std::size_t states = 0;  ///< labelled states so far
    long long episodes = 0;  ///< episodes spent so far
    std::string stage;       ///< "rollouts", "validation", "polish" or "annotation"
};

/// The report as a line: "round 3/12: 98 rules, 84.3 % success on 300 rollouts; 61200 states,
/// 900 episodes".
std::string describe(const DistillRound& r);

/// What distilling gave.
struct DistillResult {
    std::string text;                  ///< the annotated rule set
    RuleSet rules;                     ///< the same, parsed
    std::vector<DistillRound> rounds;  ///< each round's rollouts
    int chosenRound = 0;               ///< the round whose trees were kept (1-based)
    /// The chosen set's success on the validation layouts; -1 when a cancel came first.
    double validation = 0;
    double polishedValidation = 0;  ///< the final set's (= validation when not polished)
    bool polishRan = false;         ///< polish ran (the budget left it enough episodes)
    bool polished = false;          ///< polish's result won its comparison
    long long episodes = 0;         ///< every episode spent
    bool cancelled = false;
};

/// Distils `policy` under experiment e's task and interpreter, training on `profiles` (trial t
/// of a round under profile t mod their count; polish on the first). Throws std::invalid_argument
/// when settings make no sense. With `cancel` raised it stops after the current stage and returns
/// the best set so far.
DistillResult distillPolicy(const MlpPolicy& policy, const Experiment& e,
                            const std::vector<Profile>& profiles, const DistillSettings& settings,
                            int threads = 0, const std::atomic<bool>* cancel = nullptr,
                            const std::function<void(const DistillRound&)>& progress = {});

/// The comment that opens a distilled file: the policy, the budget, the profiles, the seed,
/// each round's success and the validation figures.
std::string distillHeader(const MlpPolicy& policy, const std::vector<Profile>& profiles,
                          const DistillSettings& settings, const DistillResult& result);

/// Per rule of rs, on the states: the share of states where it sets its action, the policy's
/// mean value there and how often the policy is within one grid step of it, written as a
/// comment before the rule; then the
/// text opens with rs's name and origin and the header's lines.
std::string annotateRules(const RuleSet& rs, const std::vector<LabelledState>& states,
                          const std::string& header,
                          const AttributeTable& table = defaultAttributes());

}  // namespace samuel::core
