#include "learn/population.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "learn/operators.h"
#include "learn/selection.h"

namespace samuel::core {

namespace {
constexpr std::size_t kEvidencePerRule = 6;

// Paired parent trials and screening replay a child's parent; nothing else needs its copy.
bool needParentRules(const GaSettings& ga) {
    return ga.pairedParents || ga.screenTrials > 0;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
}  // namespace

void absorbTrials(Member& m, const std::vector<TrialRecord>& trials, const GaSettings& ga,
                  bool learn, Rng& rng) {
    RuleSet& rs = m.rules;
    const std::size_t n = rs.rules.size();
    m.trials = static_cast<int>(trials.size());
    m.successes = 0;
    m.log = EvaluationLog{};
    m.log.rules.assign(n, {});
    m.log.activePayoff.assign(n, 0.0);
    m.log.activeTrials.assign(n, 0);
    double sum = 0;
    std::vector<int> activeCount(n, 0);
    int best = -1;
    for (std::size_t t = 0; t < trials.size(); ++t) {
        const TrialRecord& tr = trials[t];
        sum += tr.result.payoff;
        m.successes += tr.result.outcome == Outcome::Success;
        m.log.payoffs.push_back(tr.result.payoff);
        if (best < 0 || tr.result.payoff > trials[best].result.payoff) best = static_cast<int>(t);
        CreditOptions credit = ga.credit;
        credit.learn = learn && ga.credit.learn;
        shareProfit(rs, tr.active, tr.result.payoff, credit);
        for (std::size_t r = 0; r < n; ++r) {
            rs.rules[r].matches += tr.matched[r] ? 1 : 0;
            if (tr.active[r]) {
                ++activeCount[r], ++rs.rules[r].fires;
                m.log.activePayoff[r] += tr.result.payoff;
                ++m.log.activeTrials[r];
            }
        }
        // Sample the readings at which each rule fired: the first few, then random
        // replacements that grow rarer as the rule keeps firing in this trial.
        std::vector<int> seen(n, 0);
        for (const Firing& f : tr.firings) {
            if (f.rule < 0) continue;
            auto& ev = m.log.rules[f.rule];
            const int k = ++seen[f.rule];
            Evidence e{f.sensors, tr.result.payoff, f.partial};
            if (ev.size() < kEvidencePerRule)
                ev.push_back(e);
            else if (rng.below(static_cast<std::uint64_t>(k)) < kEvidencePerRule / 2)
                ev[rng.below(ev.size())] = e;
        }
    }
    m.fitness = trials.empty() ? 0 : sum / trials.size();
    // An elite carried over keeps the trials it was judged on before (elite_memory).
    if (m.pastTrials > 0 && !trials.empty())
        m.fitness = (m.pastPayoff + sum) / double(m.pastTrials + trials.size());
    if (best >= 0)
        for (const Firing& f : trials[best].firings)
            if (f.rule >= 0 && (m.log.bestSequence.empty() || m.log.bestSequence.back() != f.rule))
                m.log.bestSequence.push_back(f.rule);
    // SAMUEL-97's activity level: how recently the rule fired. It decays every evaluation
    // and is pushed toward 1 when the rule was active at all, so a rarely needed but used
    // rule (an emergency pivot) stays alive while a never-used one fades below the threshold.
    for (std::size_t r = 0; r < n && !trials.empty() && learn; ++r) {
        double& act = rs.rules[r].activity;
        act *= ga.activityDecay;
        if (activeCount[r] > 0) act += ga.activityUpdate * (1 - act);
    }
}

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
    // Identical behaviours inherited from both parents: keep the stronger copy.
    for (RuleSet* c : {&childA, &childB}) {
        auto& rs = c->rules;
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
    // A child never ends up empty: it gets the other child's strongest rule.
    auto strongest = [](const RuleSet& rs) {
        return *std::max_element(
            rs.rules.begin(), rs.rules.end(),
            [](const Rule& x, const Rule& y) { return x.meanStrength() < y.meanStrength(); });
    };
    if (childA.rules.empty() && !childB.rules.empty()) childA.rules.push_back(strongest(childB));
    if (childB.rules.empty() && !childA.rules.empty()) childB.rules.push_back(strongest(childA));
}

void applyOperators(Member& m, const GaSettings& ga, const AttributeTable& table, int generation,
                    int count, Rng& rng) {
    auto& rules = m.rules.rules;
    const auto& log = m.log;
    const double rates[7] = {ga.mutateRate, ga.creepRate, ga.specializeRate, ga.generalizeRate,
                             ga.coverRate,  ga.avoidRate, ga.mergeRate};
    const double total = std::accumulate(std::begin(rates), std::end(rates), 0.0);
    if (total <= 0 || rules.empty()) return;
    const double meanPayoff =
        log.payoffs.empty()
            ? 0
            : std::accumulate(log.payoffs.begin(), log.payoffs.end(), 0.0) / log.payoffs.size();
    std::vector<double> strengths;
    for (const Rule& r : rules) strengths.push_back(r.meanStrength());
    const double medStrength = median(strengths);
    const std::size_t parents = rules.size();  // operators act on the rules evaluated
    std::vector<Rule> added;
    for (int k = 0; k < count; ++k) {
        double x = rng.uniform() * total;
        int op = 0;
        while (op < 6 && (x -= rates[op]) >= 0) ++op;
        // Candidate (rule, evidence) pairs for the evidence-driven operators.
        std::vector<std::pair<std::size_t, const Evidence*>> cand;
        auto collect = [&](auto&& want) {
            for (std::size_t r = 0; r < parents && r < log.rules.size(); ++r)
                for (const Evidence& e : log.rules[r])
                    if (want(r, e)) cand.push_back({r, &e});
        };
        std::optional<Rule> child;
        switch (op) {
            case 0:
                child = mutateRule(rules[rng.below(parents)], table, rng, ga.mutateAllAttributes);
                break;
            case 1:
                child = creepRule(rules[rng.below(parents)], table, rng);
                break;
            case 2:  // specialize a general, weak rule that fired in a good episode
                collect([&](std::size_t r, const Evidence& e) {
                    return e.payoff >= meanPayoff && strengths[r] <= medStrength;
                });
                if (!cand.empty()) {
                    auto [r, e] = cand[rng.below(cand.size())];
                    child = specializeRule(rules[r], e->sensors, table, rng,
                                           ga.specializeAllAttributes);
                }
                break;
            case 3:  // generalize a strong rule around where it fired
                collect([&](std::size_t r, const Evidence& e) {
                    return strengths[r] >= medStrength && e.payoff >= meanPayoff;
                });
                if (!cand.empty()) {
                    auto [r, e] = cand[rng.below(cand.size())];
                    child = generalizeRule(rules[r], e->sensors, table, ga.generalizeLevel);
                }
                break;
            case 4:  // cover a partial match
                collect([&](std::size_t, const Evidence& e) { return e.partial; });
                if (!cand.empty()) {
                    auto [r, e] = cand[rng.below(cand.size())];
                    child = coverRule(rules[r], e->sensors, table);
                }
                break;
            case 5:  // avoid what a low-payoff episode did
                collect([&](std::size_t, const Evidence& e) { return e.payoff < meanPayoff; });
                if (!cand.empty())
                    child = avoidRule(rules[cand[rng.below(cand.size())].first], table, rng);
                break;
            default: {  // merge two strong rules
                std::vector<std::pair<std::size_t, std::size_t>> pairs;
                for (std::size_t i = 0; i < parents; ++i)
                    for (std::size_t j = i + 1; j < parents; ++j)
                        if (strengths[i] >= medStrength && strengths[j] >= medStrength &&
                            mergeable(rules[i], rules[j]))
                            pairs.push_back({i, j});
                if (!pairs.empty()) {
                    auto [i, j] = pairs[rng.below(pairs.size())];
                    child = mergeRules(rules[i], rules[j], table);
                }
            }
        }
        if (!child) continue;
        child->born = generation;
        child->activity = ga.newRuleActivity;
        // The copy keeps its parent's statistics (SAMUEL-97); a small handicap makes it lose
        // ties with its parent, so it acts only where the parent does not, until it earns more.
        for (std::size_t a = 0; a < kActCount; ++a) {
            ActionStats& st = child->stats[a];
            st.mu -= ga.newRulePenalty;
            st.strength = st.mu - ga.credit.beta * std::sqrt(st.var);
        }
        const bool dup = std::any_of(rules.begin(), rules.end(),
                                     [&](const Rule& r) { return r.sameBehaviour(*child); }) ||
                         std::any_of(added.begin(), added.end(),
                                     [&](const Rule& r) { return r.sameBehaviour(*child); });
        if (!dup) {
            m.breeding.ops.push_back(child->op);
            added.push_back(std::move(*child));
        }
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
        if (generation - r.born <= ga.incubation) continue;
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
    while (kept.size() > static_cast<std::size_t>(ga.maxRules))
        kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(rng.below(kept.size())));
    rules = std::move(kept);
    return static_cast<int>(before - rules.size());
}

std::vector<Member> breed(const std::vector<Member>& pop, const GaSettings& ga,
                          const AttributeTable& table, int nextGeneration, double& baseline,
                          Rng& rng) {
    // The next generation has the configured size, also after one that had an added member.
    const int n = ga.populationSize;
    const int have = static_cast<int>(pop.size());
    std::vector<double> fitness;
    for (const Member& m : pop) fitness.push_back(m.fitness);
    const MeanSd ms = meanSd(fitness);
    baseline = nextBaseline(baseline, ms.mean, ms.sd, ga.baselineRate);
    const std::vector<double> w = ga.selection == Selection::Ranking
                                      ? rankingWeights(fitness, ga.rankingPressure)
                                      : baselineWeights(fitness, baseline);
    std::vector<Member> next;
    next.reserve(n);
    // Elitism (off by default): the best rule sets pass unchanged.
    std::vector<int> order(have);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return fitness[a] > fitness[b]; });
    for (int e = 0; e < ga.elitism && e < have && e < n; ++e) {
        Member m;
        m.rules = pop[order[e]].rules;
        m.born = pop[order[e]].born;
        m.rules.origin = "elite " + pop[order[e]].rules.name;
        m.breeding.parent = pop[order[e]].rules.name;
        m.breeding.ops = {"elite"};
        if (needParentRules(ga)) m.breeding.parentRules = pop[order[e]].rules;
        if (ga.eliteMemory) {
            const Member& src = pop[order[e]];
            m.pastTrials = src.pastTrials + src.trials;
            m.pastPayoff = src.fitness * (src.pastTrials + src.trials);
        }
        next.push_back(std::move(m));
    }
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
            // The operators read the evidence of the parent the child's rules came from.
            c->log = EvaluationLog{};
            c->log.payoffs = (c == &ca ? a : b).log.payoffs;
            c->log.rules.assign(c->rules.rules.size(), {});
            // Map evidence by behaviour: a child's rule takes its parent rule's evidence.
            for (std::size_t q = 0; q < c->rules.rules.size(); ++q)
                for (const Member* p : {&a, &b})
                    for (std::size_t r = 0; r < p->rules.rules.size() && r < p->log.rules.size();
                         ++r)
                        if (c->log.rules[q].empty() &&
                            p->rules.rules[r].sameBehaviour(c->rules.rules[q]))
                            c->log.rules[q] = p->log.rules[r];
            const Member& primary = c == &ca ? a : b;
            c->breeding.parent = primary.rules.name;
            if (crossed) c->breeding.mate = (c == &ca ? b : a).rules.name;
            // The parent's rules travel only to the options that run them again.
            if (needParentRules(ga)) c->breeding.parentRules = primary.rules;
            // A shared value moved everywhere it appears (shift_chance).
            if (ga.shiftChance > 0 && rng.chance(ga.shiftChance) &&
                shiftValue(c->rules, table, rng))
                c->breeding.ops.push_back("shift");
            // Most changes harm; operator_chance < 1 leaves some children without new rules.
            if (ga.operatorChance >= 1 || rng.chance(ga.operatorChance))
                applyOperators(*c, ga, table, nextGeneration, ga.newRulesPerGeneration, rng);
            c->breeding.deleted = deleteRules(c->rules, ga, table, nextGeneration, rng);
            c->born = nextGeneration;
            c->rules.name = "g" + std::to_string(nextGeneration) + "-" + std::to_string(serial++);
            c->log = EvaluationLog{};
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

}  // namespace samuel::core
