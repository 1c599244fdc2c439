#pragma once
/// SAMUEL's Lamarckian polish (issue #27, settings.h's LamarckSettings): the step a
/// generation takes when one is due.
#include <atomic>
#include <optional>
#include <vector>

#include "core/learn/ga/generation.h"

namespace samuel::core {

/// True when the evaluated generation g of experiment e is polished.
bool polishDue(const Experiment& e, int generation);

/// The members of the evaluated state s that polish works on: the `polish.top` fittest, or,
/// with `polish.pick` above `top`, the `top` of the `pick` fittest that succeed most often on
/// `pick_trials` common training layouts (ties: the fitter first); those episodes join
/// s.episodes. Indices into s.population, best first.
std::vector<int> membersToPolish(const Experiment& e, LearnerState& s, int threads,
                                 const std::atomic<bool>* cancel);

/// What one generation's polish did.
struct PolishStep {
    int polished = 0;  ///< members polished
    int improved = 0;  ///< of them, those that took polished numbers
};

/// Polishes membersToPolish() of the evaluated state s, or with the best kept (keep.h) the
/// kept champion, which a win replaces as champion. A member whose
/// polished numbers beat it on polish's fresh trials takes them, and its fitness moves by
/// the payoff gained there; its statistics, rule ids and name stay. The episodes spent join
/// s.episodes. nullopt when cancelled (s is then to be dropped).
std::optional<PolishStep> polishFittest(const Experiment& e, LearnerState& s, int threads,
                                        const std::atomic<bool>* cancel);

}  // namespace samuel::core
