// Breeding a generation (selection, elitism, crossover, rule operators, deletion) and the
// heterogeneous initial population (spec §6).
#include "core/learn/ga/population.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/learn/ga/generation.h"
#include "core/learn/ga/operators.h"
#include "core/learn/ga/selection.h"

namespace samuel::core {

namespace {
// Paired parent trials and screening replay a child's parent; nothing else needs its copy.
bool needParentRules(const GaSettings& ga) {
    return ga.pairedParents || ga.screenTrials > 0;
}
}  // namespace

namespace {

// Elitism (off by default): the best rule sets pass unchanged.
void copyElites(const std::vector<Member>& pop, const std::vector<int>& order, const GaSettings& ga,
                std::vector<Member>& next) {
    const int have = static_cast<int>(pop.size());
    for (int e = 0; e < ga.elitism && e < have && e < ga.populationSize; ++e) {
        const Member& src = pop[order[e]];
        Member m;
        m.rules = src.rules;
        m.born = src.born;
        m.rules.origin = "elite " + src.rules.name;
        m.breeding.parent = src.rules.name;
        m.breeding.ops = {"elite"};
        if (needParentRules(ga)) m.breeding.parentRules = src.rules;
        if (ga.eliteMemory) {
            m.pastTrials = src.pastTrials + src.trials;
            m.pastPayoff = src.fitness * (src.pastTrials + src.trials);
        }
        next.push_back(std::move(m));
    }
}

// The operators read the evidence of the parent the child's rules came from, mapped by
// behaviour: a child's rule takes its parent rule's evidence.
void inheritEvidence(Member& c, const Member& primary, const Member& a, const Member& b) {
    c.log = EvaluationLog{};
    c.log.payoffs = primary.log.payoffs;
    c.log.rules.assign(c.rules.rules.size(), {});
    for (std::size_t q = 0; q < c.rules.rules.size(); ++q)
        for (const Member* p : {&a, &b})
            for (std::size_t r = 0; r < p->rules.rules.size() && r < p->log.rules.size(); ++r)
                if (c.log.rules[q].empty() && p->rules.rules[r].sameBehaviour(c.rules.rules[q]))
                    c.log.rules[q] = p->log.rules[r];
}

// A child of primary (crossed with mate, or a copy): shift, rule operators, deletion.
void varyChild(Member& c, const Member& primary, const Member* mate, const GaSettings& ga,
               const AttributeTable& table, int nextGeneration, Rng& rng) {
    c.breeding.parent = primary.rules.name;
    if (mate) c.breeding.mate = mate->rules.name;
    // The parent's rules travel only to the options that run them again.
    if (needParentRules(ga)) c.breeding.parentRules = primary.rules;
    // A shared value moved everywhere it appears (shift_chance).
    if (ga.shiftChance > 0 && rng.chance(ga.shiftChance) && shiftValue(c.rules, table, rng))
        c.breeding.ops.push_back("shift");
    // Most changes harm; operator_chance < 1 leaves some children without new rules.
    if (ga.operatorChance >= 1 || rng.chance(ga.operatorChance))
        applyOperators(c, ga, table, nextGeneration, ga.newRulesPerGeneration, rng);
    c.breeding.deleted = deleteRules(c.rules, ga, table, nextGeneration, rng);
    c.born = nextGeneration;
    c.log = EvaluationLog{};
}

}  // namespace

std::vector<Member> breed(const std::vector<Member>& pop, const GaSettings& ga,
                          const AttributeTable& table, int nextGeneration, double& baseline,
                          Rng& rng) {
    // The next generation has the configured size, also after one that had an added member.
    const int n = ga.populationSize;
    std::vector<double> fitness;
    fitness.reserve(pop.size());
    for (const Member& m : pop) fitness.push_back(m.fitness);
    const MeanSd ms = meanSd(fitness);
    baseline = nextBaseline(baseline, ms.mean, ms.sd, ga.baselineRate);
    const std::vector<double> w = ga.selection == Selection::Ranking
                                      ? rankingWeights(fitness, ga.rankingPressure)
                                      : baselineWeights(fitness, baseline);
    std::vector<Member> next;
    next.reserve(n);
    std::vector<int> order(pop.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return fitness[a] > fitness[b]; });
    copyElites(pop, order, ga, next);
    const int want = n - static_cast<int>(next.size());
    std::vector<int> parents = stochasticUniversalSampling(w, want + (want % 2), rng);
    // Shuffle so that mates are random (SUS returns pointer order).
    for (std::size_t i = parents.size(); i > 1; --i)
        std::swap(parents[i - 1], parents[rng.below(i)]);
    int serial = static_cast<int>(next.size());
    for (std::size_t k = 0; k + 1 < parents.size() && static_cast<int>(next.size()) < n; k += 2) {
        const Member& a = pop[parents[k]];
        const Member& b = pop[parents[k + 1]];
        Member ca, cb;
        const bool crossed = rng.chance(ga.crossoverRate) && parents[k] != parents[k + 1];
        if (crossed) {
            crossover(a, b, ca.rules, cb.rules, rng, ga.crossoverPairHomologs,
                      ga.crossoverPairVariants);
            ca.rules.origin = cb.rules.origin = "cross " + a.rules.name + " x " + b.rules.name;
        } else {
            ca.rules = a.rules;
            cb.rules = b.rules;
            ca.rules.origin = "copy " + a.rules.name;
            cb.rules.origin = "copy " + b.rules.name;
        }
        for (Member* c : {&ca, &cb}) {
            if (static_cast<int>(next.size()) >= n) break;
            const Member& primary = c == &ca ? a : b;
            const Member& other = c == &ca ? b : a;
            inheritEvidence(*c, primary, a, b);
            varyChild(*c, primary, crossed ? &other : nullptr, ga, table, nextGeneration, rng);
            c->rules.name = "g" + std::to_string(nextGeneration) + "-" + std::to_string(serial++);
            next.push_back(std::move(*c));
        }
    }
    return next;
}

std::vector<int> variantsPerSeed(std::size_t seeds, int populationSize,
                                 const std::vector<double>& weights) {
    std::vector<int> out(seeds, 0);
    const int variants = populationSize - static_cast<int>(seeds);
    if (seeds == 0 || variants <= 0) return out;
    std::vector<double> w = weights;
    double sum = 0;
    for (double x : w) sum += x;
    if (w.size() != seeds || !(sum > 0)) w.assign(seeds, 1.0), sum = double(seeds);
    std::vector<double> rest(seeds);
    int given = 0;
    for (std::size_t i = 0; i < seeds; ++i) {
        const double share = variants * w[i] / sum;
        out[i] = static_cast<int>(std::floor(share));
        rest[i] = share - out[i];
        given += out[i];
    }
    std::vector<std::size_t> order(seeds);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return rest[a] > rest[b]; });
    for (std::size_t k = 0; given < variants; ++k, ++given) ++out[order[k % seeds]];
    return out;
}

std::vector<Member> initialPopulation(const std::vector<RuleSet>& seeds, const GaSettings& ga,
                                      const AttributeTable& table, Rng& rng,
                                      const std::vector<double>& weights) {
    std::vector<Member> pop;
    for (std::size_t i = 0; i < seeds.size() && static_cast<int>(pop.size()) < ga.populationSize;
         ++i) {
        Member m;
        m.rules = seeds[i];
        m.rules.origin = "seed " + seeds[i].name;
        m.rules.name = "g0-" + std::to_string(pop.size());
        pop.push_back(std::move(m));
    }
    // In rounds over the seeds, each while it has variants left: with equal shares this is
    // plain round-robin.
    std::vector<int> left = variantsPerSeed(seeds.size(), ga.populationSize, weights);
    for (std::size_t k = 0; static_cast<int>(pop.size()) < ga.populationSize && !seeds.empty();
         ++k) {
        if (left[k % seeds.size()] == 0) continue;
        --left[k % seeds.size()];
        const RuleSet& seed = seeds[k % seeds.size()];
        Member m;
        m.rules = seed;
        m.rules.origin = "variant of " + seed.name;
        m.rules.name = "g0-" + std::to_string(pop.size());
        // A few in-place mutations and creeps make a variant.
        for (int j = 0; j < ga.seedVariantMutations && !m.rules.rules.empty(); ++j) {
            const std::size_t r = rng.below(m.rules.rules.size());
            auto changed = rng.chance(0.5) ? mutateRule(m.rules.rules[r], table, rng)
                                           : creepRule(m.rules.rules[r], table, rng);
            if (changed) {
                changed->op = "seed variant";
                m.rules.rules[r] = std::move(*changed);
            }
        }
        pop.push_back(std::move(m));
    }
    return pop;
}

void assignRuleIds(LearnerState& s) {
    for (Member& m : s.population)
        for (Rule& r : m.rules.rules)
            if (r.id == 0) r.id = s.nextRuleId++;
}

}  // namespace samuel::core
