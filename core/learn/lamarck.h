#pragma once
/// SAMUEL's Lamarckian polish (issue #27, settings.h's LamarckSettings): the step a
/// generation takes when one is due.
#include <atomic>
#include <optional>

#include "core/learn/generation.h"

namespace samuel::core {

/// True when the evaluated generation g of experiment e is polished.
bool polishDue(const Experiment& e, int generation);

/// What one generation's polish did.
struct PolishStep {
    int polished = 0;  ///< members polished
    int improved = 0;  ///< of them, those that took polished numbers
};

/// Polishes the fittest `polish.top` members of the evaluated state s. A member whose
/// polished numbers beat it on polish's fresh trials takes them, and its fitness moves by
/// the payoff gained there; its statistics, rule ids and name stay. The episodes spent join
/// s.episodes. nullopt when cancelled (s is then to be dropped).
std::optional<PolishStep> polishFittest(const Experiment& e, LearnerState& s, int threads,
                                        const std::atomic<bool>* cancel);

}  // namespace samuel::core
