#pragma once
/// SAMUEL's rule operators (spec §6.3) on the attribute table's step grid. Each returns the
/// changed copy of a rule (the creative operators keep the parent), or nothing when it does
/// not apply.

#include <optional>
#include <vector>

#include "core/random.h"
#include "core/rules/intervals.h"
#include "core/rules/rule_set.h"

namespace samuel::core {

/// mutate: one condition bound or action value set to a random legal grid value. With
/// allAttributes (SAMUEL's rules hold a condition on every attribute), a bound of an attribute
/// the rule leaves open may be drawn too, which adds a one-sided condition on it.
std::optional<Rule> mutateRule(const Rule& r, const AttributeTable& t, Rng& rng,
                               bool allAttributes = false);
/// creep: one bound or action moved by one grid step (half the time widening, half narrowing).
std::optional<Rule> creepRule(const Rule& r, const AttributeTable& t, Rng& rng);
/// specialize: every condition narrowed halfway toward the reading at which the rule fired.
/// With allAttributes (SAMUEL's rules span every attribute), attributes the rule leaves open
/// are narrowed the same way and gain a condition; otherwise a rule without conditions gains
/// one on a random attribute.
std::optional<Rule> specializeRule(const Rule& r, const SensorState& reading,
                                   const AttributeTable& t, Rng& rng, bool allAttributes = false);
/// generalize: every condition widened to cover a window of level/2 of its attribute's range
/// centred on the reading (SAMUEL-97's gen_level; at least one grid step); conditions that
/// then cover their whole range are dropped.
std::optional<Rule> generalizeRule(const Rule& r, const SensorState& reading,
                                   const AttributeTable& t, double level = 0.1);
/// cover: each violated bound moved to the reading (outward to the grid).
std::optional<Rule> coverRule(const Rule& r, const SensorState& reading, const AttributeTable& t);
/// avoid: a copy with a different random value for one of its actions.
std::optional<Rule> avoidRule(const Rule& r, const AttributeTable& t, Rng& rng);
/// merge: the hull of two rules with the same actions whose shared conditions overlap.
std::optional<Rule> mergeRules(const Rule& a, const Rule& b, const AttributeTable& t);
/// True when rules a and b may merge: same actions and overlapping shared conditions.
bool mergeable(const Rule& a, const Rule& b);

/// shift: one value of the rule set — a condition bound or an action value — moved by one
/// grid step in every rule that holds it, so a threshold or a turn rate shared by several
/// rules moves as one. Changes rs in place; returns false when nothing moved.
bool shiftValue(RuleSet& rs, const AttributeTable& t, Rng& rng);

/// True when general's conditions contain specific's on every attribute.
bool subsumes(const Rule& general, const Rule& specific, const AttributeTable& t);

}  // namespace samuel::core
