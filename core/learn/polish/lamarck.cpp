// SAMUEL's Lamarckian polish: a generation's polish of its fittest members.
#include "core/learn/polish/lamarck.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/learn/polish/polish.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

namespace {

// The path of a pick's layouts under Stream::LamarckianPolish, beside each polish's {g, member}.
constexpr std::uint64_t kPickPath = 1ULL << 32;

PolishSettings polishSettings(const Experiment& e, int generation, int member) {
    const LamarckSettings& l = e.polish;
    PolishSettings p;
    p.episodes = l.episodes;
    p.population = l.population;
    p.trialsPerCandidate = l.trials;
    p.sigma0 = l.sigma0;
    p.checkpoints = l.checkpoints;
    p.validationTrials = l.validationTrials;
    p.finalTrials = l.finalTrials;
    p.linking = l.linking;
    // Each polish its own seed: a resume or another thread count draws the same layouts.
    p.seed = deriveSeed(e.masterSeed, Stream::LamarckianPolish,
                        {std::uint64_t(generation), std::uint64_t(member)});
    return p;
}

// "polished in generation 10: 78.2 -> 81.0 % on 1000 trials"
std::string gainLine(const PolishResult& r, int generation) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "polished in generation %d: %.1f -> %.1f %% on %d trials",
                  generation, 100 * r.inputFresh.successRate(), 100 * r.searchedFresh.successRate(),
                  r.inputFresh.trials);
    return buf;
}

}  // namespace

bool polishDue(const Experiment& e, int generation) {
    const LamarckSettings& p = e.polish;
    const int from = p.from >= 0 ? p.from : p.every;
    return e.learner == LearnerKind::Samuel && p.every > 0 && generation >= from &&
           (generation - from) % p.every == 0;
}

std::vector<int> membersToPolish(const Experiment& e, LearnerState& s, int threads,
                                 const std::atomic<bool>* cancel) {
    std::vector<int> order(s.population.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return s.population[std::size_t(a)].fitness > s.population[std::size_t(b)].fitness;
    });
    const LamarckSettings& l = e.polish;
    const auto top = std::size_t(std::max(0, l.top));
    if (l.pick > l.top && order.size() > top) {
        order.resize(std::min(order.size(), std::size_t(l.pick)));
        // Every candidate on the same layouts of this generation.
        const auto g = std::uint64_t(s.generation);
        auto seeds = [&](std::size_t t) {
            return trialSeeds(e.masterSeed, Stream::LamarckianPolish, {g, kPickPath, t});
        };
        std::vector<int> wins(s.population.size(), 0);
        for (const int m : order) {
            const RuleSet& rs = s.population[std::size_t(m)].rules;
            wins[std::size_t(m)] = playTrials(rs, e.task, e.trainingProfile, e.ga.interpreter,
                                              l.pickTrials, threads, seeds, cancel)
                                       .successes;
            s.episodes += l.pickTrials;
        }
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return wins[std::size_t(a)] > wins[std::size_t(b)]; });
    }
    order.resize(std::min(order.size(), top));
    return order;
}

namespace {

// With the best kept, polish works on the kept champion: a win on polish's fresh trials makes
// the polished rule set the champion (the old one stays kept, and must beat it to return).
std::optional<PolishStep> polishKept(const Experiment& e, LearnerState& s, int threads,
                                     const std::atomic<bool>* cancel) {
    PolishStep step;
    const KeptEntry& champion = s.kept.front();
    const std::string input = printRuleSet(champion.rules);
    const PolishResult r =
        polishRuleText(input, e, polishSettings(e, s.generation, 0), threads, cancel);
    if (r.cancelled) return std::nullopt;
    step.polished = 1;
    s.episodes +=
        r.episodes + r.inputFresh.trials + (r.searched == input ? 0 : r.searchedFresh.trials);
    if (!r.improved) return step;
    ParseResult parsed = parseRuleSet(r.text);
    if (!parsed.ok()) return step;  // polish returns only texts that parse
    KeptEntry polished{std::move(parsed.ruleSet), s.generation, s.raced, {}};
    polished.rules.name = champion.rules.name + "-polished";
    polished.rules.origin = champion.rules.name + "; " + gainLine(r, s.generation);
    s.kept.insert(s.kept.begin(), std::move(polished));
    step.improved = 1;
    return step;
}

}  // namespace

std::optional<PolishStep> polishFittest(const Experiment& e, LearnerState& s, int threads,
                                        const std::atomic<bool>* cancel) {
    if (e.keep.pool > 0 && !s.kept.empty()) return polishKept(e, s, threads, cancel);
    const std::vector<int> order = membersToPolish(e, s, threads, cancel);
    if (cancel && cancel->load()) return std::nullopt;
    PolishStep step;
    for (int k = 0; k < int(order.size()); ++k) {
        Member& m = s.population[std::size_t(order[std::size_t(k)])];
        const std::string input = printRuleSet(m.rules);
        const PolishResult r =
            polishRuleText(input, e, polishSettings(e, s.generation, k), threads, cancel);
        if (r.cancelled) return std::nullopt;
        ++step.polished;
        // Its search, and its comparison: the input, and the searched point when it differs.
        s.episodes +=
            r.episodes + r.inputFresh.trials + (r.searched == input ? 0 : r.searchedFresh.trials);
        if (!r.improved) continue;
        ParseResult parsed = parseRuleSet(r.text);
        if (!parsed.ok()) continue;  // polish returns only texts that parse
        const std::string name = m.rules.name, origin = m.rules.origin;
        const std::string line = gainLine(r, s.generation);
        m.rules = std::move(parsed.ruleSet);
        m.rules.name = name;
        m.rules.origin = origin;
        if (!origin.empty()) m.rules.origin += "; ";
        m.rules.origin += line;
        m.fitness += r.searchedFresh.meanPayoff - r.inputFresh.meanPayoff;
        ++step.improved;
    }
    return step;
}

}  // namespace samuel::core
