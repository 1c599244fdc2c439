#pragma once
/// Rules and rule sets (spec §5): stimulus-response rules over the virtual sensors.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rules/attributes.h"

namespace samuel::core {

/// An interval condition on one attribute. lo > hi means the interval wraps (cyclic only).
struct Condition {
    Attr attr = Attr::ForwardSonar;
    double lo = 0;
    double hi = 0;
    bool loOpen = false;  ///< lo itself excluded
    bool hiOpen = false;  ///< hi itself excluded

    /// True when value v satisfies the condition.
    bool matches(double v) const {
        const bool above = loOpen ? v > lo : v >= lo;
        const bool below = hiOpen ? v < hi : v <= hi;
        return lo <= hi ? (above && below) : (above || below);
    }
    /// True when the condition admits every value of its attribute.
    bool isFull(const AttributeTable& t) const {
        const auto& i = t[attr];
        return lo <= i.min && hi >= i.max && !loOpen && !hiOpen;
    }
    bool operator==(const Condition&) const = default;
};

/// SAMUEL's statistics for one action of a rule: mean payoff, variance, strength.
struct ActionStats {
    double mu = 0.5;
    double var = 0.0;
    double strength = 0.5;
    bool operator==(const ActionStats&) const = default;
};

/// SAMUEL-97's `Fixed` field (spec §5): how a rule is protected from the learner.
enum class Fixed : std::uint8_t {
    None = 0,     ///< an ordinary rule
    Kept = 1,     ///< never deleted (written `FIXED IF …`)
    Frozen = 2,   ///< never deleted, strength never updated (`FROZEN IF …`)
    Default = 3,  ///< never deleted; ignored whenever a non-default rule matches (`DEFAULT IF …`)
};

/// The protections a rule's text may name before IF, in the enum's order.
inline constexpr Fixed kProtections[] = {Fixed::Kept, Fixed::Frozen, Fixed::Default};

/// The word that names a protection in a rule's text (lower case; the parser ignores case), or
/// "" for an ordinary rule: one spelling for the parser, the printer and the editor.
constexpr const char* fixedWord(Fixed f) {
    switch (f) {
        case Fixed::Kept:
            return "fixed";
        case Fixed::Frozen:
            return "frozen";
        case Fixed::Default:
            return "default";
        case Fixed::None:
            break;
    }
    return "";
}

/// One stimulus-response rule.
struct Rule {
    std::vector<Condition> conditions;   ///< at most one per attribute, in attribute order
    std::array<bool, kActCount> sets{};  ///< which actions the rule sets
    std::array<double, kActCount> value{};
    std::array<ActionStats, kActCount> stats{};
    int matches = 0;          ///< episodes in which it matched
    int fires = 0;            ///< episodes in which it was active
    double activity = 1.0;    ///< smoothed fraction of episodes in which it was active
    int born = 0;             ///< generation of creation
    std::string op = "seed";  ///< the operator (or source) that made it
    int id = 0;  ///< identity within a run (0: none yet); copies share it, operators make new ones
    Fixed fixed = Fixed::None;  ///< protection; rules made by operators are ordinary

    bool setsAction(Act a) const { return sets[static_cast<std::size_t>(a)]; }
    double actionValue(Act a) const { return value[static_cast<std::size_t>(a)]; }
    /// Strength used in conflict resolution for action a.
    double strength(Act a) const { return stats[static_cast<std::size_t>(a)].strength; }
    /// Mean strength over the actions it sets.
    double meanStrength() const;
    /// The condition on attribute a, or nullptr.
    const Condition* find(Attr a) const;
    /// Adds or replaces the condition on c.attr, keeping attribute order.
    void setCondition(const Condition& c);
    /// Removes the condition on attribute a (the rule then ignores it).
    void removeCondition(Attr a);
    /// Same conditions and actions (statistics ignored).
    bool sameBehaviour(const Rule& other) const;
    bool operator==(const Rule&) const = default;
};

/// A rule set (SAMUEL's plan): the individual of the genetic algorithm.
struct RuleSet {
    std::string name;
    std::string origin;  ///< where it came from: a seed's name, or parents and operators
    std::vector<Rule> rules;
    bool operator==(const RuleSet&) const = default;
};

}  // namespace samuel::core
