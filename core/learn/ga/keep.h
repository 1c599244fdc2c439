#pragma once
/// The best kept (issue #36, settings.h's KeepSettings): a pool of rule sets, frozen as they
/// entered, that race on one stream of common training layouts. Fitness on a few noisy trials
/// cannot tell an 85 % member from an 80 % one; the race can, because every kept rule set has
/// played every race layout since it entered, so any two are compared on the same layouts.
#include <atomic>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/measure/stats.h"
#include "core/rules/rule_set.h"

namespace samuel::core {

struct Experiment;
struct LearnerState;
struct Member;

/// One kept rule set and its race record.
struct KeptEntry {
    RuleSet rules;         ///< as it was when it entered (strengths frozen)
    int born = 0;          ///< its member's generation of birth
    long long from = 0;    ///< the race layout of its first outcome
    std::string outcomes;  ///< '1' success, '0' not, one per race layout from `from` on
    bool operator==(const KeptEntry&) const = default;
};

/// What a generation's race did, for run.log.
struct KeepStep {
    int entered = 0;           ///< new challengers
    bool newChampion = false;  ///< the champion changed this generation
    std::string line;          ///< "kept: champion NAME 87.5 % on 340 race layouts; …"
};

/// a against b on the race layouts both played: first is a, second b.
PairedTable pairKept(const KeptEntry& a, const KeptEntry& b);

/// True when `challenger` has beaten `champion` on their common layouts: more wins than losses
/// and a one-sided exact McNemar p below 1 − confidence.
bool beats(const KeptEntry& challenger, const KeptEntry& champion, double confidence);

/// Whether two rule sets act alike: the same rules (conditions, actions) and strengths.
bool sameController(const RuleSet& a, const RuleSet& b);

/// The race of the evaluated state s (when e.keep.pool > 0): the fittest members not yet kept
/// enter (in the first race also every seed of the initial population), every kept rule set plays
/// the generation's race layouts (their episodes join s.episodes), a challenger that beats the
/// champion takes its place, and the pool is cut to its size by dropping those that fare worst
/// against the champion. nullopt when cancelled.
std::optional<KeepStep> raceKept(const Experiment& e, LearnerState& s, int threads,
                                 const std::atomic<bool>* cancel);

/// Puts each kept rule set that `next` lacks into it, in place of its last members (not
/// before its first `protect`, the elites).
void reinjectKept(const std::vector<KeptEntry>& kept, std::vector<Member>& next, int protect);

/// The pool as a checkpoint holds it, and back (rule sets in the text format).
nlohmann::json keptToJson(const std::vector<KeptEntry>& kept, long long raced);
std::vector<KeptEntry> keptFromJson(const nlohmann::json& j, long long& raced);

}  // namespace samuel::core
