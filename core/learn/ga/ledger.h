#pragma once
/// The learner's instruments: what the rule operators, crossover and deletion did to the
/// population, the champion's lineage, and whether strengths sort rules by the payoffs of the
/// episodes they act in. Values only; written by the run directory, shown by the GUI.

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/learn/ga/population.h"

namespace samuel::core {

/// One row of the operator ledger: one operator in one generation.
struct LedgerRow {
    int generation = 0;
    std::string op;          ///< a rule operator, "crossover", "delete", "elite" or "unchanged"
    int children = 0;        ///< members of this generation the operator touched
    int rules = 0;           ///< rules it made (for delete: removed)
    int fired = -1;          ///< of the rules made, how many were ever active (-1: n/a)
    int survived = -1;       ///< of the rules made, how many exist 5 generations on (-1: not yet)
    int paired = 0;          ///< touched members measured against their parent
    double payoffGain = 0;   ///< mean paired change of mean payoff, member minus parent
    double successGain = 0;  ///< mean paired change of success rate, member minus parent
    int better = 0;          ///< paired members that beat their parent's payoff
};

/// One generation of the strength instrument.
struct StrengthRow {
    int generation = 0;
    int members = 0;            ///< rule sets with at least three active rules
    double correlation = 0;     ///< mean over them of corr(strength, payoff when active)
    double strengthSpread = 0;  ///< mean SD of strengths among active rules
    double payoffSpread = 0;    ///< mean SD of the rules' payoffs when active
};

/// One ancestor of a rule set: how it was made and what it scored.
struct LineageEntry {
    int generation = 0;
    std::string name;
    std::string parent;
    std::string mate;
    std::string ops;  ///< operators that added rules, separated by '+'
    int deleted = 0;
    double fitness = 0;
    int successes = 0;
    int trials = 0;
    bool paired = false;
    double payoffGain = 0;
    double successGain = 0;
};

/// Accumulates the instruments over a run. Deterministic; saved in checkpoints.
class Ledger {
public:
    /// Records generation g's evaluated population (after fitness, before breeding).
    void observe(int generation, const std::vector<Member>& population);

    /// The operator ledger so far, by generation then operator.
    std::vector<LedgerRow> rows() const;
    /// The strength instrument, one row per observed generation.
    const std::vector<StrengthRow>& strengths() const { return strengths_; }
    /// The ancestors of rule set `name`, oldest first, ending with it.
    std::vector<LineageEntry> lineage(const std::string& name) const;
    /// Totals per operator over the whole run (generation = -1).
    std::vector<LedgerRow> totals() const;

    nlohmann::json toJson() const;
    static Ledger fromJson(const nlohmann::json& j);

    /// CSV files of the run directory.
    static std::string rowsCsv(const std::vector<LedgerRow>& rows);
    static std::string strengthsCsv(const std::vector<StrengthRow>& rows);
    static std::string lineageCsv(const std::vector<LineageEntry>& rows);

private:
    struct Fate {
        std::string op;
        int born = 0;
        int lastSeen = 0;
        bool fired = false;
    };
    struct Tally {
        int children = 0, rules = 0, paired = 0;
        double payoffGain = 0, successGain = 0;
        int better = 0;
    };
    // The parts of observe(), one member at a time.
    void observeFates(int generation, const Member& m);
    void observeTallies(int generation, const Member& m);
    void observeLineage(int generation, const Member& m);
    // Adds m's strength-against-payoff figures to row; false when m has too few active rules.
    static bool observeStrengths(const Member& m, StrengthRow& row);

    std::map<int, Fate> fates_;                             // by rule id
    std::map<std::pair<int, std::string>, Tally> tallies_;  // by (generation, op)
    std::map<std::string, LineageEntry> lineage_;           // by rule-set name
    std::vector<StrengthRow> strengths_;
    int lastGeneration_ = -1;
};

}  // namespace samuel::core
