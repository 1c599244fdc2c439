// The interpreter: match, bid, resolve conflicts, and profit sharing.
#include "core/learn/ga/interpreter.h"

#include <algorithm>
#include <cmath>

namespace samuel::core {

namespace {
// Specificity raises a bid; dividing keeps that true for the rare negative strength.
double scaledBid(double strength, double scale) {
    return strength >= 0 ? strength * scale : strength / scale;
}
}  // namespace

Interpreter::Interpreter(const RuleSet& rs, InterpreterOptions options)
    : rs_(rs), options_(options) {
    begin_.reserve(rs.rules.size() + 1);
    for (const Rule& r : rs.rules) {
        begin_.push_back(static_cast<std::uint32_t>(conds_.size()));
        for (const Condition& c : r.conditions)
            conds_.push_back({static_cast<std::uint8_t>(c.attr), c.loOpen, c.hiOpen, c.lo, c.hi});
    }
    begin_.push_back(static_cast<std::uint32_t>(conds_.size()));
    bidScale_.assign(rs.rules.size(), 1.0);
    if (options_.specificityBid > 0)
        for (std::size_t r = 0; r < rs.rules.size(); ++r)
            bidScale_[r] = 1 + options_.specificityBid * specificity(rs.rules[r]);
    active_.assign(rs.rules.size(), 0);
    matched_.assign(rs.rules.size(), 0);
    count_.assign(rs.rules.size(), 0);
    matchSet_.reserve(rs.rules.size());
    isDefault_.assign(rs.rules.size(), 0);
    for (std::size_t r = 0; r < rs.rules.size(); ++r)
        isDefault_[r] = rs.rules[r].fixed == Fixed::Default;
}

void Interpreter::beginEpisode(std::uint64_t seed) {
    rng_.emplace(seed);
    std::fill(active_.begin(), active_.end(), 0);
    std::fill(matched_.begin(), matched_.end(), 0);
    firings_.clear();
    step_ = 0;
    if (options_.episodeTieBreak) {
        priority_.resize(rs_.rules.size());
        for (auto& p : priority_) p = rng_->next();
    }
    if (options_.sampleStrengths > 0) {
        // Thompson sampling: one draw per rule and action, kept for the whole episode.
        sampled_.resize(rs_.rules.size() * kActCount);
        for (std::size_t r = 0; r < rs_.rules.size(); ++r) {
            const Rule& rule = rs_.rules[r];
            const double n = 1.0 + std::max(rule.fires, 0);
            for (std::size_t a = 0; a < kActCount; ++a) {
                const ActionStats& st = rule.stats[a];
                const double sd = options_.sampleStrengths * std::sqrt(std::max(st.var, 0.0) / n);
                sampled_[r * kActCount + a] = rule.sets[a] ? st.strength + sd * rng_->normal() : 0;
            }
        }
    }
}

bool Interpreter::match(const SensorState& s) {
    const int n = static_cast<int>(rs_.rules.size());
    // Count satisfied conditions; full matches win (default rules only when no other rule
    // matches), else the best partial matches.
    matchSet_.clear();
    defaultSet_.clear();
    for (int r = 0; r < n; ++r) {
        int ok = 0;
        const std::uint32_t b = begin_[r], e = begin_[r + 1];
        for (std::uint32_t i = b; i < e; ++i) {
            const Flat& c = conds_[i];
            const double v = s[c.attr];
            const bool above = c.loOpen ? v > c.lo : v >= c.lo;
            const bool below = c.hiOpen ? v < c.hi : v <= c.hi;
            ok += c.lo <= c.hi ? (above && below) : (above || below);
        }
        count_[r] = static_cast<int>(e - b) - ok;  // violated conditions
        if (count_[r] == 0) (isDefault_[r] ? defaultSet_ : matchSet_).push_back(r);
    }
    if (matchSet_.empty()) matchSet_.swap(defaultSet_);
    const bool partial = matchSet_.empty() && n > 0;
    if (partial) {
        int best = -1;
        for (int r = 0; r < n; ++r)
            best = std::max(best, static_cast<int>(begin_[r + 1] - begin_[r]) - count_[r]);
        for (int r = 0; r < n; ++r)
            if (static_cast<int>(begin_[r + 1] - begin_[r]) - count_[r] == best)
                matchSet_.push_back(r);
    }
    for (int r : matchSet_) matched_[r] = 1;
    return partial;
}

void Interpreter::collectBids(std::size_t a, Bids& b) const {
    // Each distinct recommended value bids the highest strength among its rules.
    const bool byEpisode = options_.episodeTieBreak && !priority_.empty();
    for (int r : matchSet_) {
        const Rule& rule = rs_.rules[r];
        if (!rule.sets[a]) continue;
        const double v = rule.value[a];
        const double st = scaledBid(episodeStrength(r, a), bidScale_[r]);
        int k = 0;
        while (k < b.n && b.vals[k] != v) ++k;
        const std::uint64_t pr = byEpisode ? priority_[static_cast<std::size_t>(r)] : 0;
        if (k == b.n) {
            if (b.n == Bids::kMax) continue;
            b.vals[b.n] = v, b.bids[b.n] = st, b.prio[b.n] = pr, ++b.n;
        } else if (st > b.bids[k]) {
            b.bids[k] = st, b.prio[k] = pr;
        } else if (st == b.bids[k]) {
            b.prio[k] = std::max(b.prio[k], pr);
        }
    }
}

int Interpreter::chooseWinner(const Bids& b) {
    int win = 0;
    if (options_.rouletteBias > 0) {
        // Roulette on bid^k.
        double total = 0;
        for (int k = 0; k < b.n; ++k)
            total += std::pow(std::max(b.bids[k], 0.0), options_.rouletteBias);
        double x = rng_->uniform() * total;
        win = b.n - 1;
        for (int k = 0; k < b.n && total > 0; ++k) {
            x -= std::pow(std::max(b.bids[k], 0.0), options_.rouletteBias);
            if (x < 0) {
                win = k;
                break;
            }
        }
        if (total <= 0) win = static_cast<int>(rng_->below(static_cast<std::uint64_t>(b.n)));
    } else if (options_.episodeTieBreak && !priority_.empty()) {
        // Greedy, ties by this episode's rule order.
        for (int k = 1; k < b.n; ++k)
            if (b.bids[k] > b.bids[win] || (b.bids[k] == b.bids[win] && b.prio[k] > b.prio[win]))
                win = k;
    } else {
        // Greedy, ties at random (reservoir sampling over the tied values).
        int ties = 0;
        for (int k = 0; k < b.n; ++k) {
            if (b.bids[k] > b.bids[win])
                win = k, ties = 1;
            else if (b.bids[k] == b.bids[win] && ++ties > 1 &&
                     rng_->below(static_cast<std::uint64_t>(ties)) == 0)
                win = k;
        }
    }
    return win;
}

int Interpreter::markActive(std::size_t a, double chosen) {
    // Every match-set rule that recommended the chosen value is active; the strongest fired.
    int firedRule = -1;
    double firedStrength = 0;
    for (int r : matchSet_) {
        const Rule& rule = rs_.rules[r];
        if (!rule.sets[a] || rule.value[a] != chosen) continue;
        active_[r] |= static_cast<std::uint8_t>(1u << a);
        const double bid = scaledBid(episodeStrength(r, a), bidScale_[r]);
        if (firedRule < 0 || bid > firedStrength) firedRule = r, firedStrength = bid;
    }
    return firedRule;
}

Decision Interpreter::decide(const SensorState& s, const Action& previous) {
    const bool partial = match(s);
    Decision d;
    d.action = previous;
    d.match = matchSet_.empty() ? MatchKind::None : partial ? MatchKind::Partial : MatchKind::Full;
    for (std::size_t a = 0; a < kActCount; ++a) {
        Bids b;
        collectBids(a, b);
        if (b.n == 0) continue;  // no rule sets this action: it keeps its previous value
        const double chosen = b.vals[chooseWinner(b)];
        const int fired = markActive(a, chosen);
        if (a == static_cast<std::size_t>(Act::Speed)) {
            d.action.speed = chosen;
            d.speedRule = fired;
        } else {
            d.action.turn = chosen;
            d.turnRule = fired;
        }
    }
    if (options_.recordFirings) {
        const int rule = d.turnRule >= 0 ? d.turnRule : d.speedRule;
        firings_.push_back({step_, rule, partial, s});
    }
    ++step_;
    return d;
}

double specificity(const Rule& rule, const AttributeTable& table) {
    double excluded = 0;
    for (const Condition& c : rule.conditions) {
        const AttributeInfo& info = table.attrs[static_cast<std::size_t>(c.attr)];
        const double span = info.max - info.min;
        if (span <= 0) continue;
        const double width = c.lo <= c.hi ? c.hi - c.lo : (info.max - c.lo) + (c.hi - info.min);
        excluded += 1 - std::clamp(width / span, 0.0, 1.0);
    }
    return excluded / static_cast<double>(kAttrCount);
}

void updateStats(ActionStats& s, double payoff, double alpha, double beta) {
    const double old = s.mu;
    s.mu = (1 - alpha) * s.mu + alpha * payoff;
    s.var = (1 - alpha) * s.var + alpha * (old - payoff) * (old - payoff);
    s.strength = s.mu - beta * std::sqrt(s.var);
}

void shareProfit(RuleSet& rs, const std::vector<std::uint8_t>& active, double payoff,
                 const CreditOptions& options) {
    if (!options.learn) return;
    for (std::size_t r = 0; r < rs.rules.size() && r < active.size(); ++r) {
        Rule& rule = rs.rules[r];
        if (rule.fixed == Fixed::Frozen) continue;
        const double alpha =
            options.prior > 0
                ? std::max(options.alpha, 1.0 / (options.prior + std::max(rule.fires, 0) + 1))
                : options.alpha;
        for (std::size_t a = 0; a < kActCount; ++a)
            if (active[r] & (1u << a)) updateStats(rule.stats[a], payoff, alpha, options.beta);
    }
}

}  // namespace samuel::core
