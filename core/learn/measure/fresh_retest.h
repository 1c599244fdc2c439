#pragma once
/// The end of a run's measurement (spec §7, issues #26 and #27): the champion on fresh
/// trials no checkpoint has seen, the same trials under the transfer profile, paired, and
/// the run's seed rule sets on them too, so a champion worse than its best seed is said.
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "core/learn/ga/settings.h"
#include "core/learn/measure/stats.h"
#include "core/learn/measure/trials.h"
#include "core/rules/rule_set.h"

namespace samuel::core {

/// The fresh re-test of a finished run.
struct FreshRetest {
    TrialSummary champion;                 ///< under the test profile
    std::optional<TrialSummary> transfer;  ///< the same trials under the transfer profile
    PairedTable paired;                    ///< first: test profile, second: transfer
    std::string bestSeed;                  ///< the seed rule set best on the same trials
    TrialSummary bestSeedFresh;
};

/// Plays the champion and every seed file of e on n fresh trials (Stream::FreshTest), the
/// champion also under e's transfer profile when it names one.
FreshRetest freshRetest(const Experiment& e, const RuleSet& champion, int n, int threads = 0);

/// The re-test as summary.json's `champion` keys: `fresh_*` (as before), `fresh_wilson95`,
/// `transfer` {profile, trials, success_rate, wilson95, collisions, timeouts, difference,
/// newcombe95, mcnemar_p} and `best_seed` {name, fresh_success_rate, beats_champion}.
nlohmann::json freshRetestJson(const Experiment& e, const FreshRetest& r);

}  // namespace samuel::core
