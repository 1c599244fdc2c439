#pragma once
/// SAMUEL's production-system interpreter (spec §5): matching, partial matching, per-action
/// conflict resolution, active rules, and the profit-sharing update.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/random.h"
#include "core/rules/rule_set.h"
#include "core/sim/episode.h"

namespace samuel::core {

/// Interpreter settings.
struct InterpreterOptions {
    /// 0: greedy on the highest bid with a random tie-break (SAMUEL-97's default);
    /// k > 0: roulette on bid^k.
    double rouletteBias = 0.0;
    /// SAMUEL-97's specificity_bid: a rule bids strength·(1 + w·specificity) (see
    /// specificity(); a negative strength is divided instead, so specificity always helps).
    /// 0 (the default) bids plain strength.
    double specificityBid = 0.0;
    bool recordFirings = false;  ///< keep a Firing per step (for the rule operators)
    /// Ties between equal bids broken once per episode (a random order of the rules drawn at
    /// its start) instead of at every step, so a rule and its tied variant take turns by
    /// episode and profit sharing can tell them apart. false: SAMUEL-97's per-step coin.
    bool episodeTieBreak = false;
    /// k > 0: at the start of each episode every rule's strength for each action is drawn once
    /// from a normal around it with deviation k·σ/√(1 + n), σ its payoff deviation and n the
    /// episodes it was active in (Thompson sampling). A new rule and the parent it ties with
    /// then take turns by episode, the unproven one more often, so profit sharing can tell them
    /// apart. 0: the strengths as they are (SAMUEL-97). The learner sets it only in episodes
    /// that learn (GaSettings::explore).
    double sampleStrengths = 0.0;
};

/// One decision of an episode, as the rule operators need it.
struct Firing {
    int step = 0;
    int rule = -1;  ///< the rule that set the first action decided this step
    bool partial = false;
    SensorState sensors{};
};

/// Runs one rule set as a Controller. Reads the rule set, never changes it, so many
/// interpreters can share one rule set across threads.
class Interpreter : public Controller {
public:
    Interpreter(const RuleSet& rs, InterpreterOptions options = {});

    void beginEpisode(std::uint64_t seed) override;
    Decision decide(const SensorState& sensors, const Action& previous) override;

    /// Per rule: bit a set when the rule was active for action a this episode.
    const std::vector<std::uint8_t>& active() const { return active_; }
    /// Per rule: true when the rule was in a match set this episode.
    const std::vector<std::uint8_t>& matched() const { return matched_; }
    /// The steps of this episode (when recordFirings).
    const std::vector<Firing>& firings() const { return firings_; }

private:
    struct Flat {
        std::uint8_t attr;
        bool loOpen, hiOpen;
        double lo, hi;
    };
    // Per action: each distinct recommended value and the highest bid among its rules.
    struct Bids {
        static constexpr int kMax = 64;
        double vals[kMax];
        double bids[kMax];
        std::uint64_t prio[kMax];
        int n = 0;
    };
    // The steps of decide(): match (true when the match set is partial), the bids for
    // action a, the winning value's index, and the rules that recommended it.
    bool match(const SensorState& s);
    void collectBids(std::size_t a, Bids& b) const;
    int chooseWinner(const Bids& b);
    int markActive(std::size_t a, double chosen);
    // The strength rule r bids for action a this episode (drawn when sampleStrengths > 0).
    double episodeStrength(int r, std::size_t a) const {
        return sampled_.empty() ? rs_.rules[static_cast<std::size_t>(r)].stats[a].strength
                                : sampled_[static_cast<std::size_t>(r) * kActCount + a];
    }

    const RuleSet& rs_;
    InterpreterOptions options_;
    std::vector<Flat> conds_;
    std::vector<std::uint32_t> begin_;  // rule r's conditions are conds_[begin_[r], begin_[r+1])
    std::vector<double> bidScale_;      // 1 + w·specificity per rule
    std::vector<std::uint8_t> active_;
    std::vector<std::uint8_t> matched_;
    std::vector<int> matchSet_;
    std::vector<int> defaultSet_;          // default rules that match, used when no other does
    std::vector<std::uint8_t> isDefault_;  // SAMUEL-97's Fixed 3, per rule
    std::vector<int> count_;
    std::vector<std::uint64_t> priority_;  // per rule, this episode's tie-break order
    std::vector<double> sampled_;          // per rule and action, this episode's drawn strength
    std::vector<Firing> firings_;
    std::optional<Rng> rng_;
    int step_ = 0;
};

/// Profit-sharing parameters (spec §5).
struct CreditOptions {
    double alpha = 0.01;
    double beta = 0.1;
    /// p > 0: a rule's first updates average its payoffs with the statistics it inherited as
    /// if those were p episodes, α_n = max(α, 1/(p + n + 1)) after n active episodes (the
    /// MAM rule of learning classifier systems), so a new rule's strength soon says what it
    /// does rather than what its parent did. 0: fixed α (SAMUEL-97).
    double prior = 0.0;
    bool learn = true;  ///< false freezes strengths
};

/// SAMUEL's profit-sharing update at the end of an episode with payoff r: every rule active
/// for action a has a's μ, σ² and strength updated once.
void shareProfit(RuleSet& rs, const std::vector<std::uint8_t>& active, double payoff,
                 const CreditOptions& options);

/// The fraction of each attribute's range a rule's conditions exclude, averaged over all
/// attributes (unconstrained ones count 0): 0 for a rule without conditions, 1 for one that
/// pins every attribute to a point.
double specificity(const Rule& rule, const AttributeTable& table = defaultAttributes());

/// One statistic update: μ ← (1−α)μ + αr, σ² ← (1−α)σ² + α(μ_old−r)², strength = μ − β·σ.
void updateStats(ActionStats& s, double payoff, double alpha, double beta);

}  // namespace samuel::core
