// Crossover of whole rules (spec §6.2): clusters from each parent's best episode go to one
// child together; rules both parents hold are paired like chromosomes.
#include <algorithm>
#include <numeric>

#include "core/learn/ga/population.h"

namespace samuel::core {

namespace {

// Rules differing in one gene (a mutate or creep copy): same attributes and actions set,
// and either identical conditions or identical action values.
bool variants(const Rule& x, const Rule& y) {
    if (x.sets != y.sets || x.conditions.size() != y.conditions.size()) return false;
    for (std::size_t c = 0; c < x.conditions.size(); ++c)
        if (x.conditions[c].attr != y.conditions[c].attr) return false;
    bool sameActs = true;
    for (std::size_t k = 0; k < kActCount; ++k)
        if (x.sets[k] && x.value[k] != y.value[k]) sameActs = false;
    return sameActs || x.conditions == y.conditions;
}

// homolog[r] = the rule of a paired with rule r of b, one to one: identical rules first,
// then one-gene variants.
std::vector<int> pairRules(const std::vector<Rule>& a, const std::vector<Rule>& b,
                           bool withVariants) {
    std::vector<int> homolog(b.size(), -1);
    std::vector<bool> used(a.size(), false);
    for (int pass = 0; pass < (withVariants ? 2 : 1); ++pass)
        for (std::size_t r = 0; r < b.size(); ++r) {
            if (homolog[r] >= 0) continue;
            for (std::size_t q = 0; q < a.size(); ++q)
                if (!used[q] && (pass == 0 ? a[q].sameBehaviour(b[r]) : variants(a[q], b[r]))) {
                    homolog[r] = static_cast<int>(q);
                    used[q] = true;
                    break;
                }
        }
    return homolog;
}

// Identical behaviours inherited from both parents: keep the stronger copy.
void keepStrongerOfIdentical(RuleSet& c) {
    auto& rs = c.rules;
    for (std::size_t i = 0; i < rs.size(); ++i)
        for (std::size_t j = i + 1; j < rs.size();) {
            if (rs[i].sameBehaviour(rs[j])) {
                if (rs[j].meanStrength() > rs[i].meanStrength()) rs[i] = rs[j];
                rs.erase(rs.begin() + static_cast<std::ptrdiff_t>(j));
            } else {
                ++j;
            }
        }
}

Rule strongest(const RuleSet& rs) {
    return *std::max_element(rs.rules.begin(), rs.rules.end(), [](const Rule& x, const Rule& y) {
        return x.meanStrength() < y.meanStrength();
    });
}

}  // namespace

void crossover(const Member& a, const Member& b, RuleSet& childA, RuleSet& childB, Rng& rng,
               bool pairHomologs, bool pairVariants) {
    childA.rules.clear();
    childB.rules.clear();
    const Member* parents[2] = {&a, &b};
    // side[p][r]: the child (0 = A, 1 = B) that receives rule r of parent p.
    std::vector<int> side[2];
    for (int p = 0; p < 2; ++p) {
        const auto& rules = parents[p]->rules.rules;
        const int n = static_cast<int>(rules.size());
        // Clusters: rules that fired one after another in the best episode stay together.
        std::vector<int> cluster(n);
        std::iota(cluster.begin(), cluster.end(), 0);
        auto root = [&](int x) {
            while (cluster[x] != x) x = cluster[x] = cluster[cluster[x]];
            return x;
        };
        const auto& seq = parents[p]->log.bestSequence;
        for (std::size_t k = 1; k < seq.size(); ++k)
            if (seq[k] < n && seq[k - 1] < n) cluster[root(seq[k])] = root(seq[k - 1]);
        std::vector<int> clusterSide(n, -1);
        side[p].assign(n, -1);
        std::vector<int> homolog(n, -1);
        if (p == 1 && pairHomologs) homolog = pairRules(a.rules.rules, rules, pairVariants);
        for (int r = 0; r < n; ++r) {
            if (homolog[r] >= 0) {
                // Homologous rules split like a chromosome pair: one to each child, so
                // crossing relatives neither drops a rule nor doubles it.
                side[p][r] = 1 - side[0][homolog[r]];
                continue;
            }
            const int c = root(r);
            if (clusterSide[c] < 0) clusterSide[c] = rng.chance(0.5) ? 0 : 1;
            side[p][r] = clusterSide[c];
        }
        for (int r = 0; r < n; ++r) (side[p][r] == 0 ? childA : childB).rules.push_back(rules[r]);
    }
    for (RuleSet* c : {&childA, &childB}) keepStrongerOfIdentical(*c);
    // A child never ends up empty: it gets the other child's strongest rule.
    if (childA.rules.empty() && !childB.rules.empty()) childA.rules.push_back(strongest(childB));
    if (childB.rules.empty() && !childA.rules.empty()) childB.rules.push_back(strongest(childA));
}

}  // namespace samuel::core
