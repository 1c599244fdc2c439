// The rule operators of SAMUEL-97 (spec §6.3): each makes a changed copy of a rule.
#include "core/learn/ga/operators.h"

#include <algorithm>
#include <cmath>

namespace samuel::core {

namespace {

// A gene: a bound of a condition (index, lower?) or an action.
struct Gene {
    int cond = -1;  // -1: action
    bool lower = false;
    std::size_t act = 0;
};

std::vector<Gene> genes(const Rule& r) {
    std::vector<Gene> g;
    for (int i = 0; i < static_cast<int>(r.conditions.size()); ++i) {
        g.push_back({i, true, 0});
        g.push_back({i, false, 0});
    }
    for (std::size_t a = 0; a < kActCount; ++a)
        if (r.sets[a]) g.push_back({-1, false, a});
    return g;
}

Rule offspring(const Rule& parent, const char* op) {
    Rule child = parent;
    child.op = op;
    child.matches = child.fires = 0;
    child.activity = 1.0;
    child.id = 0;  // a new rule: the learner gives it an identity
    return child;
}

}  // namespace

std::optional<Rule> mutateRule(const Rule& r, const AttributeTable& t, Rng& rng,
                               bool allAttributes) {
    Rule c = offspring(r, "mutate");
    const auto gs = genes(r);
    std::vector<Attr> open;
    if (allAttributes)
        for (std::size_t i = 0; i < kAttrCount; ++i)
            if (!r.find(static_cast<Attr>(i))) open.push_back(static_cast<Attr>(i));
    const std::size_t total = gs.size() + 2 * open.size();
    if (total == 0) return std::nullopt;
    const std::size_t pick = rng.below(total);
    if (pick >= gs.size()) {
        // A bound of an open attribute: the full interval with that end moved.
        const Attr a = open[(pick - gs.size()) / 2];
        const bool lower = (pick - gs.size()) % 2 == 0;
        const AttributeInfo& info = t[a];
        Condition n{a, info.min, info.max};
        (lower ? n.lo : n.hi) = randomGrid(info, rng, info.min, info.max);
        if (!info.cyclic && n.lo > n.hi) std::swap(n.lo, n.hi);
        if (n.isFull(t) || (info.cyclic && n.lo == n.hi)) return std::nullopt;
        c.setCondition(n);
        return c;
    }
    const Gene g = gs[pick];
    if (g.cond < 0) {
        const AttributeInfo& info = t.acts[g.act];
        c.value[g.act] = randomGrid(info, rng, info.min, info.max);
    } else {
        const Condition& cond = r.conditions[g.cond];
        const AttributeInfo& info = t[cond.attr];
        Condition n = cond;
        if (info.cyclic) {
            (g.lower ? n.lo : n.hi) = randomGrid(info, rng, info.min, info.max);
        } else if (g.lower) {
            n.lo = randomGrid(info, rng, info.min, cond.hi);
        } else {
            n.hi = randomGrid(info, rng, cond.lo, info.max);
        }
        (g.lower ? n.loOpen : n.hiOpen) = false;
        if (n.isFull(t) || (info.cyclic && n.lo == n.hi && cond.lo != cond.hi))
            c.removeCondition(n.attr);
        else
            c.setCondition(n);
    }
    if (c.sameBehaviour(r)) return std::nullopt;
    return c;
}

std::optional<Rule> creepRule(const Rule& r, const AttributeTable& t, Rng& rng) {
    Rule c = offspring(r, "creep");
    const auto gs = genes(r);
    if (gs.empty()) return std::nullopt;
    const Gene g = gs[rng.below(gs.size())];
    const bool widen = rng.chance(0.5);
    if (g.cond < 0) {
        const AttributeInfo& info = t.acts[g.act];
        c.value[g.act] =
            std::clamp(r.value[g.act] + (widen ? info.step : -info.step), info.min, info.max);
    } else {
        const Condition& cond = r.conditions[g.cond];
        const AttributeInfo& info = t[cond.attr];
        Span s = unwrap(cond, info);
        const double d = info.step * (widen ? 1 : -1);
        if (g.lower)
            s.lo = std::min(s.lo - d, s.hi);
        else
            s.hi = std::max(s.hi + d, s.lo);
        if (!info.cyclic) {
            // Keep the moved bound on the grid (it may sit at an off-grid range end).
            if (g.lower)
                s.lo = AttributeTable::snapTo(info, s.lo);
            else
                s.hi = AttributeTable::snapTo(info, s.hi);
        }
        storeSpan(c, cond.attr, s, t);
        // An untouched open bound stays open, unless the interval shrank to one point.
        for (auto& nc : c.conditions)
            if (nc.attr == cond.attr) {
                if (g.lower)
                    nc.hiOpen = cond.hiOpen && nc.hi == cond.hi && nc.lo != nc.hi;
                else
                    nc.loOpen = cond.loOpen && nc.lo == cond.lo && nc.lo != nc.hi;
            }
    }
    if (c.sameBehaviour(r)) return std::nullopt;
    return c;
}

std::optional<Rule> specializeRule(const Rule& r, const SensorState& x, const AttributeTable& t,
                                   Rng& rng, bool allAttributes) {
    Rule c = offspring(r, "specialize");
    if (allAttributes) {
        for (std::size_t i = 0; i < kAttrCount; ++i) {
            const auto a = static_cast<Attr>(i);
            if (r.find(a)) continue;
            const AttributeInfo& info = t[a];
            if (info.cyclic) {
                // A cyclic attribute has no ends to move: half its circle, centred on v.
                const double v = wrapValue(x[i], info), quarter = (info.max - info.min) / 4;
                storeSpan(c, a, {v - quarter, v + quarter}, t);
                continue;
            }
            const double v = std::clamp(x[i], info.min, info.max);
            storeSpan(c, a,
                      {snapOutward(info, (info.min + v) / 2, true),
                       snapOutward(info, (info.max + v) / 2, false)},
                      t);
        }
    } else if (r.conditions.empty()) {
        // Nothing to narrow: condition on a random attribute, half the range around the reading.
        const auto a = static_cast<Attr>(rng.below(kAttrCount));
        const AttributeInfo& info = t[a];
        const double v = x[static_cast<std::size_t>(a)];
        const double half = (info.max - info.min) / 4;
        storeSpan(c, a, {snapOutward(info, v - half, true), snapOutward(info, v + half, false)}, t);
    }
    for (const Condition& cond : r.conditions) {
        const AttributeInfo& info = t[cond.attr];
        Span s = unwrap(cond, info);
        const double v = unwrapValue(x[static_cast<std::size_t>(cond.attr)], s.lo, info);
        if (v < s.lo || v > s.hi) continue;  // fired by partial match on this attribute
        s.lo = snapOutward(info, s.lo + (v - s.lo) / 2, true);
        s.hi =
            info.cyclic ? s.hi - (s.hi - v) / 2 : snapOutward(info, s.hi - (s.hi - v) / 2, false);
        if (info.cyclic) {
            s.lo = std::floor((s.lo - info.min) / info.step) * info.step + info.min;
            s.hi = std::ceil((s.hi - info.min) / info.step) * info.step + info.min;
        }
        storeSpan(c, cond.attr, s, t);
    }
    if (c.sameBehaviour(r)) return std::nullopt;
    return c;
}

std::optional<Rule> generalizeRule(const Rule& r, const SensorState& x, const AttributeTable& t,
                                   double level) {
    Rule c = offspring(r, "generalize");
    for (const Condition& cond : r.conditions) {
        const AttributeInfo& info = t[cond.attr];
        Span s = unwrap(cond, info);
        const double v = unwrapValue(x[static_cast<std::size_t>(cond.attr)], s.lo, info);
        // SAMUEL-97's gen_level: the hull of the interval and a window of level/2 of the
        // attribute's range centred on the reading (level 1: range 0-2000, [800,1400],
        // reading 1000 -> [500,1500]); at least one grid step so the rule does change.
        const double half = std::max(level * (info.max - info.min) / 4, info.step);
        s.lo = std::min(s.lo, v - half);
        s.hi = std::max(s.hi, v + half);
        if (!info.cyclic) {
            s.lo = snapOutward(info, s.lo, true);
            s.hi = snapOutward(info, s.hi, false);
        } else {
            s.lo = std::floor((s.lo - info.min) / info.step) * info.step + info.min;
            s.hi = std::ceil((s.hi - info.min) / info.step) * info.step + info.min;
        }
        storeSpan(c, cond.attr, s, t);
    }
    if (c.sameBehaviour(r)) return std::nullopt;
    return c;
}

std::optional<Rule> coverRule(const Rule& r, const SensorState& x, const AttributeTable& t) {
    Rule c = offspring(r, "cover");
    for (const Condition& cond : r.conditions) {
        const double v = x[static_cast<std::size_t>(cond.attr)];
        if (cond.matches(v)) continue;
        const AttributeInfo& info = t[cond.attr];
        Span s = unwrap(cond, info);
        if (info.cyclic) {
            // Move whichever bound is nearer around the circle.
            const double period = info.max - info.min;
            const double vu = unwrapValue(v, s.lo, info);
            const double up = vu - s.hi, down = s.lo + period - vu;
            if (up <= down)
                s.hi = std::ceil((vu - info.min) / info.step) * info.step + info.min;
            else
                s.lo = std::floor((vu - period - info.min) / info.step) * info.step + info.min;
        } else if (v < s.lo || (cond.loOpen && v == s.lo)) {
            s.lo = snapOutward(info, v, true);
            if (s.lo == v && cond.loOpen && v > info.min)
                s.lo = snapOutward(info, v - info.step, true);
        } else {
            s.hi = snapOutward(info, v, false);
            if (s.hi == v && cond.hiOpen && v < info.max)
                s.hi = snapOutward(info, v + info.step, false);
        }
        storeSpan(c, cond.attr, s, t);
    }
    if (c.sameBehaviour(r)) return std::nullopt;
    return c;
}

std::optional<Rule> avoidRule(const Rule& r, const AttributeTable& t, Rng& rng) {
    std::vector<std::size_t> acts;
    for (std::size_t a = 0; a < kActCount; ++a)
        if (r.sets[a]) acts.push_back(a);
    if (acts.empty()) return std::nullopt;
    Rule c = offspring(r, "avoid");
    const std::size_t a = acts[rng.below(acts.size())];
    const AttributeInfo& info = t.acts[a];
    const int n = AttributeTable::gridCount(info);
    if (n < 2) return std::nullopt;
    double v = r.value[a];
    while (v == r.value[a]) v = AttributeTable::gridValue(info, static_cast<int>(rng.below(n)));
    c.value[a] = v;
    return c;
}

bool mergeable(const Rule& a, const Rule& b) {
    if (a.sets != b.sets) return false;
    for (std::size_t k = 0; k < kActCount; ++k)
        if (a.sets[k] && a.value[k] != b.value[k]) return false;
    int shared = 0;
    for (const Condition& ca : a.conditions) {
        const Condition* cb = b.find(ca.attr);
        if (!cb) continue;
        ++shared;
        if (ca.lo <= ca.hi && cb->lo <= cb->hi && (ca.hi < cb->lo || cb->hi < ca.lo)) return false;
    }
    // "Largely overlapping": they share most of their conditions.
    const auto most = std::max(a.conditions.size(), b.conditions.size());
    return 2 * static_cast<std::size_t>(shared) >= most;
}

std::optional<Rule> mergeRules(const Rule& a, const Rule& b, const AttributeTable& t) {
    if (!mergeable(a, b)) return std::nullopt;
    Rule c = offspring(a, "merge");
    c.conditions.clear();
    for (const Condition& ca : a.conditions) {
        const Condition* cb = b.find(ca.attr);
        if (!cb) continue;  // only one rule cares: the hull ignores the attribute
        const AttributeInfo& info = t[ca.attr];
        if (ca.lo > ca.hi || cb->lo > cb->hi) {
            Span sa = unwrap(ca, info), sb = unwrap(*cb, info);
            sb.lo = unwrapValue(sb.lo, sa.lo, info);
            sb.hi = sb.lo + (unwrap(*cb, info).hi - unwrap(*cb, info).lo);
            storeSpan(c, ca.attr, {std::min(sa.lo, sb.lo), std::max(sa.hi, sb.hi)}, t);
            continue;
        }
        Condition h{ca.attr, std::min(ca.lo, cb->lo), std::max(ca.hi, cb->hi)};
        h.loOpen = (ca.lo < cb->lo   ? ca.loOpen
                    : ca.lo > cb->lo ? cb->loOpen
                                     : ca.loOpen && cb->loOpen);
        h.hiOpen = (ca.hi > cb->hi   ? ca.hiOpen
                    : ca.hi < cb->hi ? cb->hiOpen
                                     : ca.hiOpen && cb->hiOpen);
        if (!h.isFull(t)) c.setCondition(h);
    }
    for (std::size_t k = 0; k < kActCount; ++k) {
        if (!c.sets[k]) continue;
        c.stats[k].mu = (a.stats[k].mu + b.stats[k].mu) / 2;
        c.stats[k].var = (a.stats[k].var + b.stats[k].var) / 2;
        c.stats[k].strength = (a.stats[k].strength + b.stats[k].strength) / 2;
    }
    if (c.sameBehaviour(a) || c.sameBehaviour(b)) return std::nullopt;
    return c;
}

bool shiftValue(RuleSet& rs, const AttributeTable& t, Rng& rng) {
    struct Pick {
        std::size_t rule;
        Gene gene;
    };
    std::vector<Pick> all;
    for (std::size_t r = 0; r < rs.rules.size(); ++r)
        for (const Gene& g : genes(rs.rules[r])) all.push_back({r, g});
    if (all.empty()) return false;
    const Pick p = all[rng.below(all.size())];
    const Rule& src = rs.rules[p.rule];
    const double d = rng.chance(0.5) ? 1 : -1;
    bool moved = false;
    if (p.gene.cond < 0) {
        const std::size_t a = p.gene.act;
        const AttributeInfo& info = t.acts[a];
        const double from = src.value[a];
        const double to = std::clamp(from + d * info.step, info.min, info.max);
        if (to == from) return false;
        for (Rule& r : rs.rules)
            if (r.sets[a] && r.value[a] == from) r.value[a] = to, moved = true;
        return moved;
    }
    const Condition c = src.conditions[static_cast<std::size_t>(p.gene.cond)];
    const AttributeInfo& info = t[c.attr];
    const double from = p.gene.lower ? c.lo : c.hi;
    const double to =
        std::clamp(AttributeTable::snapTo(info, from + d * info.step), info.min, info.max);
    if (to == from || info.cyclic) return false;
    for (Rule& r : rs.rules)
        for (Condition& k : r.conditions) {
            if (k.attr != c.attr) continue;
            // The same threshold, on either side: "x < 24" and "x >= 24" move together.
            if (k.lo == from && !(k.hi < to)) k.lo = to, moved = true;
            if (k.hi == from && !(k.lo > to)) k.hi = to, moved = true;
        }
    return moved;
}

bool subsumes(const Rule& g, const Rule& s, const AttributeTable& t) {
    if (g.sets != s.sets) return false;
    for (std::size_t k = 0; k < kActCount; ++k)
        if (g.sets[k] && g.value[k] != s.value[k]) return false;
    for (const Condition& cg : g.conditions) {
        const Condition* cs = s.find(cg.attr);
        if (!cs) return false;  // s ignores the attribute, g does not: g is not more general
        const AttributeInfo& info = t[cg.attr];
        const Span sg = unwrap(cg, info);
        Span ss = unwrap(*cs, info);
        const double w = ss.hi - ss.lo;
        ss.lo = unwrapValue(ss.lo, sg.lo, info);
        ss.hi = ss.lo + w;
        if (ss.lo < sg.lo || ss.hi > sg.hi) return false;
        if ((cg.loOpen && ss.lo == sg.lo && !cs->loOpen) ||
            (cg.hiOpen && ss.hi == sg.hi && !cs->hiOpen))
            return false;
    }
    return true;
}

}  // namespace samuel::core
