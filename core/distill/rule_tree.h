#pragma once
/// Rules grown from labelled states (issue #38): one regression tree per action over the
/// virtual sensors, split only on the attribute grid, grown best first under one shared budget of
/// rules, each leaf a rule that sets its action to the grid value nearest its states' mean.
/// The leaves of a tree cover every state once, so exactly one rule per action matches and the
/// interpreter's conflict resolution runs what was fitted.

#include <array>
#include <vector>

#include "core/rules/rule_set.h"
#include "core/sim/episode.h"

namespace samuel::core {

/// One visited state and what the policy does there.
struct LabelledState {
    SensorState sensors{};
    Action label;
    double weight = 1;
};

/// How the trees grow.
struct RuleTreeSettings {
    int rules = 100;         ///< at most this many rules, both actions together
    double minWeight = 20;   ///< no leaf with less weight of states than this
    double speedWeight = 1;  ///< a speed error's cost against a turn error's (each in ranges)
    /// One tree whose leaves set both actions, instead of one tree per action.
    bool joint = false;
};

/// A box on the attribute grid: per attribute, grid bins [lo, hi) (bin k holds the values from
/// grid point k up to grid point k + 1).
struct GridBox {
    std::array<int, kAttrCount> lo{};
    std::array<int, kAttrCount> hi{};
    bool operator==(const GridBox&) const = default;
};

/// One grown rule: the actions it sets, their values, and its box.
struct GrownRule {
    std::array<bool, kActCount> sets{};
    std::array<double, kActCount> value{};
    GridBox box;
};

/// The number of grid bins of attribute a (a value's bin: the grid points at or below it).
int gridBins(const AttributeTable& table, Attr a);
/// The bin of value v of attribute a, clamped to the range.
int gridBin(const AttributeTable& table, Attr a, double v);

/// Grows the trees on the states and merges neighbouring leaves of one action that set the
/// same value and together form a box; growth stops where one more split would pass the rule
/// budget after merging. Rules come speed first, then turn, each in region order.
std::vector<GrownRule> growRules(const std::vector<LabelledState>& states,
                                 const RuleTreeSettings& settings,
                                 const AttributeTable& table = defaultAttributes());

/// The grown rules as a rule set (conditions only where a box narrows an attribute).
RuleSet rulesOf(const std::vector<GrownRule>& grown,
                const AttributeTable& table = defaultAttributes());

}  // namespace samuel::core
