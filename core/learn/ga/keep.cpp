// The best kept: a pool of rule sets raced on common layouts, a champion replaced only on evidence.
#include "core/learn/ga/keep.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

#include "core/learn/ga/generation.h"
#include "core/learn/measure/trials.h"
#include "core/parallel.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

namespace {

int successesOf(const KeptEntry& k) {
    return int(std::count(k.outcomes.begin(), k.outcomes.end(), '1'));
}

std::string describeEntry(const KeptEntry& k) {
    char buf[64];
    const auto n = k.outcomes.size();
    std::snprintf(buf, sizeof buf, " %.1f %% of %zu", n ? 100.0 * successesOf(k) / double(n) : 0.0,
                  n);
    return k.rules.name + buf;
}

// The fittest members (best first) that are not kept yet: the generation's challengers; in the
// first race every hand-authored seed too, since a fitness on a few trials may rank a good
// seed below lucky variants.
std::vector<const Member*> challengersOf(const std::vector<Member>& pop,
                                         const std::vector<KeptEntry>& kept, int count,
                                         bool seeds) {
    std::vector<int> order(pop.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return pop[std::size_t(a)].fitness > pop[std::size_t(b)].fitness;
    });
    std::vector<const Member*> out;
    int fittest = 0;
    for (const int i : order) {
        const RuleSet& rs = pop[std::size_t(i)].rules;
        const bool seed =
            seeds && pop[std::size_t(i)].breeding.parent.empty() && rs.origin.starts_with("seed ");
        if (fittest >= count && !seed) continue;
        const bool known =
            std::any_of(kept.begin(), kept.end(),
                        [&](const KeptEntry& k) { return sameController(k.rules, rs); }) ||
            std::any_of(out.begin(), out.end(),
                        [&](const Member* m) { return sameController(m->rules, rs); });
        if (known) continue;
        out.push_back(&pop[std::size_t(i)]);
        fittest += seed ? 0 : 1;
    }
    return out;
}

// Plays every kept rule set on race layouts [s.raced, s.raced + n); false when cancelled.
bool race(const Experiment& e, LearnerState& s, int n, int threads,
          const std::atomic<bool>* cancel) {
    const std::size_t per = std::size_t(n);
    std::vector<char> outcome(s.kept.size() * per, '0');
    std::atomic<bool> cancelled{false};
    distributedFill(outcome, threads, [&](std::size_t k) {
        if (cancel && cancel->load()) cancelled = true;
        if (cancelled) return '0';
        const TrialSeeds seeds =
            trialSeeds(e.masterSeed, Stream::KeepRace, {std::uint64_t(s.raced) + k % per});
        const TrialRecord r =
            runTrial(s.kept[k / per].rules, e.task, e.trainingProfile, seeds, e.ga.interpreter);
        return r.result.outcome == Outcome::Success ? '1' : '0';
    });
    if (cancelled) return false;
    for (std::size_t i = 0; i < s.kept.size(); ++i)
        s.kept[i].outcomes.append(outcome.begin() + std::ptrdiff_t(i * per),
                                  outcome.begin() + std::ptrdiff_t((i + 1) * per));
    s.raced += n;
    s.episodes += static_cast<long long>(outcome.size());
    return true;
}

}  // namespace

PairedTable pairKept(const KeptEntry& a, const KeptEntry& b) {
    PairedTable t;
    const long long from = std::max(a.from, b.from);
    const long long to =
        std::min(a.from + (long long)a.outcomes.size(), b.from + (long long)b.outcomes.size());
    for (long long i = from; i < to; ++i) {
        const bool x = a.outcomes[std::size_t(i - a.from)] == '1';
        const bool y = b.outcomes[std::size_t(i - b.from)] == '1';
        (x ? (y ? t.both : t.firstOnly) : (y ? t.secondOnly : t.neither)) += 1;
    }
    return t;
}

bool beats(const KeptEntry& challenger, const KeptEntry& champion, double confidence) {
    const PairedTable t = pairKept(challenger, champion);
    // Two-sided exact McNemar halved: the one-sided p of "the challenger wins more often".
    return t.firstOnly > t.secondOnly &&
           mcnemarExact(t.firstOnly, t.secondOnly) / 2 < 1 - confidence;
}

bool sameController(const RuleSet& a, const RuleSet& b) {
    if (a.rules.size() != b.rules.size()) return false;
    for (std::size_t i = 0; i < a.rules.size(); ++i) {
        const Rule &x = a.rules[i], &y = b.rules[i];
        if (!x.sameBehaviour(y)) return false;
        for (std::size_t k = 0; k < x.stats.size(); ++k)
            if (x.stats[k].strength != y.stats[k].strength) return false;
    }
    return true;
}

std::optional<KeepStep> raceKept(const Experiment& e, LearnerState& s, int threads,
                                 const std::atomic<bool>* cancel) {
    const KeepSettings& k = e.keep;
    KeepStep step;
    if (k.pool <= 0) return step;
    const bool first = s.kept.empty();
    const std::size_t had = s.kept.size();
    for (const Member* m : challengersOf(
             s.population, s.kept, first ? std::max(k.pool, k.challengers) : k.challengers, first))
        s.kept.push_back({m->rules, m->born, s.raced, {}});
    step.entered = int(s.kept.size() - had);
    if (!race(e, s, first ? k.firstTrials : k.trials, threads, cancel)) return std::nullopt;
    if (first) {
        // No champion yet: the most successful of the first race (ties: the fitter).
        std::stable_sort(s.kept.begin(), s.kept.end(), [](const KeptEntry& a, const KeptEntry& b) {
            return successesOf(a) > successesOf(b);
        });
        step.newChampion = true;
    } else {
        // A challenger takes the champion's place only with the evidence; of several, the one
        // ahead by most.
        std::size_t best = 0;
        double ahead = 0;
        for (std::size_t i = 1; i < s.kept.size(); ++i) {
            const double d = pairKept(s.kept[i], s.kept[0]).difference();
            if (beats(s.kept[i], s.kept[0], k.confidence) && d > ahead) best = i, ahead = d;
        }
        if (best > 0) {
            std::rotate(s.kept.begin(), s.kept.begin() + std::ptrdiff_t(best),
                        s.kept.begin() + std::ptrdiff_t(best) + 1);
            step.newChampion = true;
        }
    }
    // Over its size, the pool drops the one that fares worst against the champion (ties: the
    // newest).
    while (int(s.kept.size()) > k.pool) {
        std::size_t worst = s.kept.size() - 1;
        double low = pairKept(s.kept[worst], s.kept[0]).difference();
        for (std::size_t i = s.kept.size() - 1; i-- > 1;) {
            const double d = pairKept(s.kept[i], s.kept[0]).difference();
            if (d < low) worst = i, low = d;
        }
        s.kept.erase(s.kept.begin() + std::ptrdiff_t(worst));
    }
    step.line = "kept: champion " + describeEntry(s.kept[0]) + " race layouts";
    if (step.newChampion) step.line += " (new)";
    for (std::size_t i = 1; i < s.kept.size(); ++i)
        step.line += (i == 1 ? "; also " : ", ") + describeEntry(s.kept[i]);
    return step;
}

void reinjectKept(const std::vector<KeptEntry>& kept, std::vector<Member>& next, int protect) {
    std::size_t slot = next.size();
    for (const KeptEntry& k : kept) {
        const bool there = std::any_of(next.begin(), next.end(), [&](const Member& m) {
            return sameController(m.rules, k.rules);
        });
        if (there || slot <= std::size_t(std::max(protect, 0))) continue;
        Member m;
        m.rules = k.rules;
        m.rules.origin = "kept " + k.rules.name;
        m.born = k.born;
        m.breeding.parent = k.rules.name;
        m.breeding.ops = {"elite"};
        next[--slot] = std::move(m);
    }
}

nlohmann::json keptToJson(const std::vector<KeptEntry>& kept, long long raced) {
    nlohmann::json pool = nlohmann::json::array();
    for (const KeptEntry& k : kept)
        pool.push_back({{"rules", printRuleSet(k.rules)},
                        {"born", k.born},
                        {"from", k.from},
                        {"outcomes", k.outcomes}});
    return {{"raced", raced}, {"pool", pool}};
}

std::vector<KeptEntry> keptFromJson(const nlohmann::json& j, long long& raced) {
    raced = j.at("raced");
    std::vector<KeptEntry> out;
    for (const auto& p : j.at("pool")) {
        ParseResult r = parseRuleSet(p.at("rules").get<std::string>());
        if (!r.ok())
            throw std::runtime_error("checkpoint: kept: " + r.diagnostics.front().format("rules"));
        KeptEntry k{std::move(r.ruleSet), p.at("born"), p.at("from"), p.at("outcomes")};
        if (k.outcomes.find_first_not_of("01") != std::string::npos ||
            k.from + (long long)k.outcomes.size() > raced)
            throw std::runtime_error("checkpoint: kept: a race record that does not fit");
        out.push_back(std::move(k));
    }
    return out;
}

}  // namespace samuel::core
