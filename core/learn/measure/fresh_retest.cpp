// A finished run's fresh re-test: the champion, its transfer, and the seeds it started from.
#include "core/learn/measure/fresh_retest.h"

#include <nlohmann/json.hpp>

#include "core/learn/measure/protocol.h"
#include "core/learn/measure/transfer.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

namespace {

TrialSummary summaryOf(const std::vector<EpisodeResult>& results) {
    TrialSummary s;
    for (const EpisodeResult& r : results) s.add(r);
    return s;
}

}  // namespace

FreshRetest freshRetest(const Experiment& e, const RuleSet& champion, int n, int threads) {
    FreshRetest out;
    const auto here = playTestTrials(e, e.testProfile, champion, Stream::FreshTest, n, threads);
    out.champion = summaryOf(here);
    if (!e.transferProfileName.empty()) {
        const auto there =
            playTestTrials(e, e.transferProfile, champion, Stream::FreshTest, n, threads);
        out.transfer = summaryOf(there);
        out.paired = pairedTable(here, there);
    }
    // The seeds are read first and played after: a play's error is not a missing seed, and
    // the ranks of a job (which all read the same files) enter the same loops.
    std::vector<RuleSet> seeds;
    for (const std::string& file : e.seedFiles) {
        try {
            seeds.push_back(loadRuleSet(file));
            if (seeds.back().name.empty()) seeds.back().name = file;
        } catch (const std::exception&) {
            // A seed file moved since the run began: the champion's figures stand alone.
        }
    }
    for (const RuleSet& seed : seeds) {
        const TrialSummary s =
            summaryOf(playTestTrials(e, e.testProfile, seed, Stream::FreshTest, n, threads));
        if (out.bestSeed.empty() || s.successes > out.bestSeedFresh.successes)
            out.bestSeed = seed.name, out.bestSeedFresh = s;
    }
    return out;
}

nlohmann::json freshRetestJson(const Experiment& e, const FreshRetest& r) {
    const Interval w = wilson(r.champion.successes, r.champion.trials);
    nlohmann::json j = {{"fresh_trials", r.champion.trials},
                        {"fresh_success_rate", r.champion.successRate()},
                        {"fresh_wilson95", {w.lo, w.hi}},
                        {"fresh_collisions", r.champion.collisions},
                        {"fresh_timeouts", r.champion.timeouts}};
    if (r.transfer) {
        const Interval tw = wilson(r.transfer->successes, r.transfer->trials);
        const Interval d = newcombePaired(r.paired);
        j["transfer"] = {{"profile", e.transferProfileName},
                         {"trials", r.transfer->trials},
                         {"success_rate", r.transfer->successRate()},
                         {"wilson95", {tw.lo, tw.hi}},
                         {"collisions", r.transfer->collisions},
                         {"timeouts", r.transfer->timeouts},
                         {"difference", r.paired.difference()},
                         {"newcombe95", {d.lo, d.hi}},
                         {"mcnemar_p", mcnemarExact(r.paired.secondOnly, r.paired.firstOnly)}};
    }
    if (!r.bestSeed.empty())
        j["best_seed"] = {{"name", r.bestSeed},
                          {"fresh_success_rate", r.bestSeedFresh.successRate()},
                          {"beats_champion", r.bestSeedFresh.successes > r.champion.successes}};
    return j;
}

}  // namespace samuel::core
