// Variation of one child: the rule operators drawn by their rates (spec §6.3) and deletion
// (spec §6.4).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/learn/ga/operators.h"
#include "core/learn/ga/population.h"

namespace samuel::core {

namespace {
double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
}  // namespace

namespace {

/// The rule operators of spec §6.3, in the order of their rates.
enum class RuleOperator { Mutate, Creep, Specialize, Generalize, Cover, Avoid, Merge };
constexpr int kOperatorCount = 7;

/// What the operators read of the member: its rules as evaluated and their evidence.
struct OperatorContext {
    const std::vector<Rule>& rules;
    const EvaluationLog& log;
    std::size_t parents;  ///< operators act on the rules evaluated, not those just added
    std::vector<double> strengths;
    double medStrength = 0;
    double meanPayoff = 0;
};

// One operator's proposal (nothing when it finds no rule to act on).
std::optional<Rule> propose(RuleOperator op, const OperatorContext& c, const GaSettings& ga,
                            const AttributeTable& table, Rng& rng) {
    // Candidate (rule, evidence) pairs for the evidence-driven operators.
    std::vector<std::pair<std::size_t, const Evidence*>> cand;
    auto collect = [&](auto&& want) {
        for (std::size_t r = 0; r < c.parents && r < c.log.rules.size(); ++r)
            for (const Evidence& e : c.log.rules[r])
                if (want(r, e)) cand.push_back({r, &e});
        return !cand.empty();
    };
    auto pick = [&] { return cand[rng.below(cand.size())]; };
    const auto& rules = c.rules;
    switch (op) {
        case RuleOperator::Mutate:
            return mutateRule(rules[rng.below(c.parents)], table, rng, ga.mutateAllAttributes);
        case RuleOperator::Creep:
            return creepRule(rules[rng.below(c.parents)], table, rng);
        case RuleOperator::Specialize:  // a general, weak rule that fired in a good episode
            if (!collect([&](std::size_t r, const Evidence& e) {
                    return e.payoff >= c.meanPayoff && c.strengths[r] <= c.medStrength;
                }))
                return std::nullopt;
            {
                auto [r, e] = pick();
                return specializeRule(rules[r], e->sensors, table, rng, ga.specializeAllAttributes);
            }
        case RuleOperator::Generalize:  // a strong rule, around where it fired
            if (!collect([&](std::size_t r, const Evidence& e) {
                    return c.strengths[r] >= c.medStrength && e.payoff >= c.meanPayoff;
                }))
                return std::nullopt;
            {
                auto [r, e] = pick();
                return generalizeRule(rules[r], e->sensors, table, ga.generalizeLevel);
            }
        case RuleOperator::Cover:  // a partial match
            if (!collect([](std::size_t, const Evidence& e) { return e.partial; }))
                return std::nullopt;
            {
                auto [r, e] = pick();
                return coverRule(rules[r], e->sensors, table);
            }
        case RuleOperator::Avoid:  // what a low-payoff episode did
            if (!collect([&](std::size_t, const Evidence& e) { return e.payoff < c.meanPayoff; }))
                return std::nullopt;
            return avoidRule(rules[pick().first], table, rng);
        case RuleOperator::Merge: {  // two strong rules
            std::vector<std::pair<std::size_t, std::size_t>> pairs;
            for (std::size_t i = 0; i < c.parents; ++i)
                for (std::size_t j = i + 1; j < c.parents; ++j)
                    if (c.strengths[i] >= c.medStrength && c.strengths[j] >= c.medStrength &&
                        mergeable(rules[i], rules[j]))
                        pairs.push_back({i, j});
            if (pairs.empty()) return std::nullopt;
            auto [i, j] = pairs[rng.below(pairs.size())];
            return mergeRules(rules[i], rules[j], table);
        }
    }
    return std::nullopt;
}

// A new rule's start: born now, with its parent's statistics (SAMUEL-97) less a small
// handicap (new_rule_penalty), so it loses ties with its parent until it earns more.
void startNewRule(Rule& child, const GaSettings& ga, int generation) {
    child.born = generation;
    child.fixed = Fixed::None;  // a fixed parent's child is an ordinary rule
    child.activity = ga.newRuleActivity;
    for (std::size_t a = 0; a < kActCount; ++a) {
        ActionStats& st = child.stats[a];
        st.mu -= ga.newRulePenalty;
        st.strength = st.mu - ga.credit.beta * std::sqrt(st.var);
    }
}

}  // namespace

void applyOperators(Member& m, const GaSettings& ga, const AttributeTable& table, int generation,
                    int count, Rng& rng) {
    auto& rules = m.rules.rules;
    const double rates[kOperatorCount] = {ga.mutateRate,     ga.creepRate, ga.specializeRate,
                                          ga.generalizeRate, ga.coverRate, ga.avoidRate,
                                          ga.mergeRate};
    const double total = std::accumulate(std::begin(rates), std::end(rates), 0.0);
    if (total <= 0 || rules.empty()) return;
    OperatorContext c{rules, m.log, rules.size(), {}, 0, 0};
    const auto& payoffs = m.log.payoffs;
    if (!payoffs.empty())
        c.meanPayoff = std::accumulate(payoffs.begin(), payoffs.end(), 0.0) / payoffs.size();
    for (const Rule& r : rules) c.strengths.push_back(r.meanStrength());
    c.medStrength = median(c.strengths);
    std::vector<Rule> added;
    auto known = [&](const Rule& x) {
        auto same = [&](const Rule& r) { return r.sameBehaviour(x); };
        return std::any_of(rules.begin(), rules.end(), same) ||
               std::any_of(added.begin(), added.end(), same);
    };
    for (int k = 0; k < count; ++k) {
        // Drawn by rate: the first operator whose cumulative rate passes a uniform draw.
        double x = rng.uniform() * total;
        int op = 0;
        while (op < kOperatorCount - 1 && (x -= rates[op]) >= 0) ++op;
        std::optional<Rule> child = propose(RuleOperator(op), c, ga, table, rng);
        if (!child) continue;
        startNewRule(*child, ga, generation);
        if (known(*child)) continue;
        m.breeding.ops.push_back(child->op);
        added.push_back(std::move(*child));
    }
    for (auto& r : added) rules.push_back(std::move(r));
}

int deleteRules(RuleSet& rs, const GaSettings& ga, const AttributeTable& table, int generation,
                Rng& rng) {
    auto& rules = rs.rules;
    if (rules.size() <= 1) return 0;
    const std::size_t before = rules.size();
    std::vector<bool> drop(rules.size(), false);
    // SAMUEL-97 (del_trigger): small rule sets are left alone; every rule there may matter.
    const bool eligible = static_cast<double>(rules.size()) >= ga.deleteTrigger * ga.maxRules;
    auto maxStrength = [](const Rule& r) {
        double m = -1e300;
        for (std::size_t a = 0; a < kActCount; ++a)
            if (r.sets[a]) m = std::max(m, r.stats[a].strength);
        return m;
    };
    for (std::size_t i = 0; i < rules.size() && eligible; ++i) {
        const Rule& r = rules[i];
        // Incubation protects a rule from every criterion: it needs time to earn a strength.
        // Fixed rules (SAMUEL-97's Fixed 1-3) are never deleted.
        if (generation - r.born <= ga.incubation || r.fixed != Fixed::None) continue;
        if (r.activity < ga.minActivity || maxStrength(r) < ga.minStrength) {
            drop[i] = true;
            continue;
        }
        for (std::size_t j = 0; j < rules.size(); ++j) {
            if (i == j || drop[j]) continue;
            // A more general rule that is clearly stronger makes i redundant.
            if (maxStrength(rules[j]) > ga.subsumeFactor * maxStrength(r) &&
                subsumes(rules[j], r, table)) {
                drop[i] = true;
                break;
            }
        }
    }
    if (std::all_of(drop.begin(), drop.end(), [](bool d) { return d; })) {
        // Never empty a rule set: keep its strongest rule.
        std::size_t best = 0;
        for (std::size_t i = 1; i < rules.size(); ++i)
            if (rules[i].meanStrength() > rules[best].meanStrength()) best = i;
        drop[best] = false;
    }
    std::vector<Rule> kept;
    for (std::size_t i = 0; i < rules.size(); ++i)
        if (!drop[i]) kept.push_back(std::move(rules[i]));
    // Over the cap, random ordinary rules go; fixed ones stay even then.
    auto ordinary = [](const Rule& r) { return r.fixed == Fixed::None; };
    auto count = std::count_if(kept.begin(), kept.end(), ordinary);
    while (kept.size() > static_cast<std::size_t>(ga.maxRules) && count > 0) {
        auto k = static_cast<std::ptrdiff_t>(rng.below(static_cast<std::uint64_t>(count)));
        auto it = std::find_if(kept.begin(), kept.end(), ordinary);
        while (k-- > 0) it = std::find_if(std::next(it), kept.end(), ordinary);
        kept.erase(it);
        --count;
    }
    rules = std::move(kept);
    return static_cast<int>(before - rules.size());
}

}  // namespace samuel::core
