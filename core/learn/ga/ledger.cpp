// The learner's instruments: operator ledger, lineage and the strength check.
#include "core/learn/ga/ledger.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/rules/rule_text.h"

namespace samuel::core {

namespace {

constexpr int kSurvivalSpan = 5;

double sd(const std::vector<double>& v) {
    if (v.size() < 2) return 0;
    double m = 0;
    for (double x : v) m += x;
    m /= double(v.size());
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / double(v.size() - 1));
}

// Pearson correlation; nullopt-like NaN when either side is constant.
double correlation(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = double(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
    mx /= n, my /= n;
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (sxx <= 1e-12 || syy <= 1e-12) return std::nan("");
    return sxy / std::sqrt(sxx * syy);
}

std::string joinOps(const std::vector<std::string>& ops) {
    std::string s;
    for (const auto& o : ops) s += (s.empty() ? "" : "+") + o;
    return s;
}

}  // namespace

void Ledger::observeFates(int generation, const Member& m) {
    // Every rule alive now; a rule active in this evaluation has fired.
    for (std::size_t r = 0; r < m.rules.rules.size(); ++r) {
        const Rule& rule = m.rules.rules[r];
        if (rule.id == 0) continue;
        auto [it, fresh] = fates_.try_emplace(rule.id);
        if (fresh) it->second = {rule.op, rule.born, generation, false};
        it->second.lastSeen = generation;
        if (r < m.log.activeTrials.size() && m.log.activeTrials[r] > 0) it->second.fired = true;
    }
}

void Ledger::observeTallies(int generation, const Member& m) {
    // How this generation's members were made, paired against the parent.
    const Breeding& b = m.breeding;
    if (generation == 0 || b.parent.empty()) return;
    std::vector<std::string> touched(b.ops.begin(), b.ops.end());
    if (!b.mate.empty()) touched.push_back("crossover");
    if (b.deleted > 0) touched.push_back("delete");
    if (touched.empty()) touched.push_back("unchanged");
    const std::set<std::string> once(touched.begin(), touched.end());
    for (const std::string& op : once) {
        Tally& t = tallies_[{generation, op}];
        ++t.children;
        if (op == "delete") t.rules += b.deleted;
        if (!m.paired.measured || m.trials == 0) continue;
        ++t.paired;
        t.payoffGain += m.fitness - m.paired.payoff;
        t.successGain += double(m.successes - m.paired.successes) / m.trials;
        t.better += m.fitness > m.paired.payoff;
    }
}

void Ledger::observeLineage(int generation, const Member& m) {
    // A rule set is recorded when first evaluated (an elite keeps its entry).
    if (lineage_.count(m.rules.name)) return;
    const Breeding& b = m.breeding;
    LineageEntry e;
    e.generation = generation;
    e.name = m.rules.name;
    e.parent = b.parent == m.rules.name ? "" : b.parent;
    e.mate = b.mate;
    e.ops = joinOps(b.ops);
    e.deleted = b.deleted;
    e.fitness = m.fitness;
    e.successes = m.successes;
    e.trials = m.trials;
    if (m.paired.measured && m.trials > 0) {
        e.paired = true;
        e.payoffGain = m.fitness - m.paired.payoff;
        e.successGain = double(m.successes - m.paired.successes) / m.trials;
    }
    lineage_[m.rules.name] = e;
}

bool Ledger::observeStrengths(const Member& m, StrengthRow& row) {
    // Strengths against the payoffs of the episodes each rule was active in.
    std::vector<double> strength, payoff;
    for (std::size_t r = 0; r < m.rules.rules.size() && r < m.log.activeTrials.size(); ++r)
        if (m.log.activeTrials[r] > 0) {
            strength.push_back(m.rules.rules[r].meanStrength());
            payoff.push_back(m.log.activePayoff[r] / m.log.activeTrials[r]);
        }
    if (strength.size() < 3) return false;
    const double c = correlation(strength, payoff);
    row.strengthSpread += sd(strength);
    row.payoffSpread += sd(payoff);
    if (!std::isnan(c)) {
        row.correlation += c;
        ++row.members;
    }
    return true;
}

void Ledger::observe(int generation, const std::vector<Member>& population) {
    lastGeneration_ = generation;
    StrengthRow srow;
    srow.generation = generation;
    int spreadMembers = 0;  // rule sets with three active rules (some have no correlation)
    for (const Member& m : population) {
        observeFates(generation, m);
        observeTallies(generation, m);
        observeLineage(generation, m);
        spreadMembers += observeStrengths(m, srow);
    }
    if (srow.members > 0) srow.correlation /= srow.members;
    if (spreadMembers > 0) {
        srow.strengthSpread /= spreadMembers;
        srow.payoffSpread /= spreadMembers;
    }
    std::erase_if(strengths_, [&](const StrengthRow& s) { return s.generation == generation; });
    strengths_.push_back(srow);
    // Rules are made in the generation they are born in, from the operator's tally on.
    for (const auto& [id, f] : fates_)
        if (f.born == generation && generation > 0) tallies_[{generation, f.op}];
}

std::vector<LedgerRow> Ledger::rows() const {
    std::map<std::pair<int, std::string>, LedgerRow> out;
    for (const auto& [key, t] : tallies_) {
        LedgerRow& r = out[key];
        r.generation = key.first;
        r.op = key.second;
        r.children = t.children;
        r.rules = t.rules;
        r.paired = t.paired;
        r.payoffGain = t.paired ? t.payoffGain / t.paired : 0;
        r.successGain = t.paired ? t.successGain / t.paired : 0;
        r.better = t.better;
    }
    for (const auto& [id, f] : fates_) {
        auto it = out.find({f.born, f.op});
        if (it == out.end()) continue;
        LedgerRow& r = it->second;
        if (r.fired < 0) r.fired = 0;
        ++r.rules;
        r.fired += f.fired;
        if (lastGeneration_ >= f.born + kSurvivalSpan) {
            if (r.survived < 0) r.survived = 0;
            r.survived += f.lastSeen >= f.born + kSurvivalSpan;
        }
    }
    std::vector<LedgerRow> v;
    v.reserve(out.size());
    for (auto& [k, r] : out) v.push_back(r);
    return v;
}

std::vector<LedgerRow> Ledger::totals() const {
    std::map<std::string, LedgerRow> t;
    std::map<std::string, double> payoffSum, successSum;
    for (const LedgerRow& r : rows()) {
        LedgerRow& s = t[r.op];
        s.generation = -1;
        s.op = r.op;
        s.children += r.children;
        s.rules += r.rules;
        if (r.fired >= 0) s.fired = std::max(s.fired, 0) + r.fired;
        if (r.survived >= 0) s.survived = std::max(s.survived, 0) + r.survived;
        s.paired += r.paired;
        s.better += r.better;
        payoffSum[r.op] += r.payoffGain * r.paired;
        successSum[r.op] += r.successGain * r.paired;
    }
    std::vector<LedgerRow> v;
    for (auto& [op, r] : t) {
        if (r.paired) {
            r.payoffGain = payoffSum[op] / r.paired;
            r.successGain = successSum[op] / r.paired;
        }
        v.push_back(r);
    }
    return v;
}

std::vector<LineageEntry> Ledger::lineage(const std::string& name) const {
    std::vector<LineageEntry> line;
    std::set<std::string> seen;
    std::string at = name;
    while (!at.empty() && !seen.count(at)) {
        auto it = lineage_.find(at);
        if (it == lineage_.end()) break;
        seen.insert(at);
        line.push_back(it->second);
        at = it->second.parent;
    }
    std::reverse(line.begin(), line.end());
    return line;
}

std::string Ledger::rowsCsv(const std::vector<LedgerRow>& rows) {
    std::string out =
        "generation,operator,children,rules,fired,survived_5,paired,payoff_gain,success_gain,"
        "better\n";
    auto opt = [](int v) { return v < 0 ? std::string() : std::to_string(v); };
    for (const LedgerRow& r : rows)
        out += std::to_string(r.generation) + "," + r.op + "," + std::to_string(r.children) + "," +
               std::to_string(r.rules) + "," + opt(r.fired) + "," + opt(r.survived) + "," +
               std::to_string(r.paired) + "," + (r.paired ? formatNumber(r.payoffGain) : "") + "," +
               (r.paired ? formatNumber(r.successGain) : "") + "," + std::to_string(r.better) +
               "\n";
    return out;
}

std::string Ledger::strengthsCsv(const std::vector<StrengthRow>& rows) {
    std::string out =
        "generation,members,strength_payoff_correlation,strength_spread,payoff_spread\n";
    for (const StrengthRow& r : rows)
        out += std::to_string(r.generation) + "," + std::to_string(r.members) + "," +
               (r.members ? formatNumber(r.correlation) : "") + "," +
               formatNumber(r.strengthSpread) + "," + formatNumber(r.payoffSpread) + "\n";
    return out;
}

std::string Ledger::lineageCsv(const std::vector<LineageEntry>& rows) {
    std::string out =
        "generation,rule_set,parent,mate,operators,deleted,fitness,successes,trials,"
        "payoff_gain,success_gain\n";
    for (const LineageEntry& e : rows)
        out += std::to_string(e.generation) + "," + e.name + "," + e.parent + "," + e.mate + "," +
               e.ops + "," + std::to_string(e.deleted) + "," + formatNumber(e.fitness) + "," +
               std::to_string(e.successes) + "," + std::to_string(e.trials) + "," +
               (e.paired ? formatNumber(e.payoffGain) : "") + "," +
               (e.paired ? formatNumber(e.successGain) : "") + "\n";
    return out;
}

nlohmann::json Ledger::toJson() const {
    nlohmann::json fates = nlohmann::json::array();
    for (const auto& [id, f] : fates_) fates.push_back({id, f.op, f.born, f.lastSeen, f.fired});
    nlohmann::json tallies = nlohmann::json::array();
    for (const auto& [k, t] : tallies_)
        tallies.push_back({k.first, k.second, t.children, t.rules, t.paired, t.payoffGain,
                           t.successGain, t.better});
    nlohmann::json lineage = nlohmann::json::array();
    for (const auto& [n, e] : lineage_)
        lineage.push_back({e.generation, e.name, e.parent, e.mate, e.ops, e.deleted, e.fitness,
                           e.successes, e.trials, e.paired, e.payoffGain, e.successGain});
    nlohmann::json strengths = nlohmann::json::array();
    for (const auto& s : strengths_)
        strengths.push_back(
            {s.generation, s.members, s.correlation, s.strengthSpread, s.payoffSpread});
    return {{"fates", fates},
            {"tallies", tallies},
            {"lineage", lineage},
            {"strengths", strengths},
            {"last_generation", lastGeneration_}};
}

Ledger Ledger::fromJson(const nlohmann::json& j) {
    Ledger l;
    for (const auto& f : j.at("fates"))
        l.fates_[f.at(0).get<int>()] = {f.at(1), f.at(2), f.at(3), f.at(4)};
    for (const auto& t : j.at("tallies"))
        l.tallies_[{t.at(0).get<int>(), t.at(1).get<std::string>()}] = {t.at(2), t.at(3), t.at(4),
                                                                        t.at(5), t.at(6), t.at(7)};
    for (const auto& e : j.at("lineage")) {
        LineageEntry x{e.at(0), e.at(1), e.at(2), e.at(3), e.at(4),  e.at(5),
                       e.at(6), e.at(7), e.at(8), e.at(9), e.at(10), e.at(11)};
        l.lineage_[x.name] = x;
    }
    for (const auto& s : j.at("strengths"))
        l.strengths_.push_back({s.at(0), s.at(1), s.at(2), s.at(3), s.at(4)});
    l.lastGeneration_ = j.at("last_generation");
    return l;
}

}  // namespace samuel::core
