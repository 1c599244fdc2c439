#pragma once
// Random rule sets on the attribute table's grid, shared by round-trip tests and the fuzzer's
// corpus generator.

#include "core/random.h"
#include "core/rules/rule_set.h"

namespace samuel::testing {

inline samuel::core::RuleSet randomRuleSet(
    samuel::core::Rng& rng,
    const samuel::core::AttributeTable& t = samuel::core::defaultAttributes()) {
    using namespace samuel::core;
    RuleSet rs;
    rs.name = rng.chance(0.5) ? "random \"set\" " + std::to_string(rng.below(1000)) : "";
    rs.origin = rng.chance(0.3) ? "cross g1-2 x g1-7" : "";
    const int n = rng.between(1, 12);
    for (int i = 0; i < n; ++i) {
        Rule r;
        for (std::size_t a = 0; a < kAttrCount; ++a) {
            if (!rng.chance(0.3)) continue;
            const AttributeInfo& info = t.attrs[a];
            const int g = AttributeTable::gridCount(info);
            double lo = AttributeTable::gridValue(info, rng.between(0, g - 1));
            double hi = AttributeTable::gridValue(info, rng.between(0, g - 1));
            if (lo > hi && !info.cyclic) std::swap(lo, hi);
            Condition c{static_cast<Attr>(a), lo, hi, rng.chance(0.2), rng.chance(0.2)};
            if (c.lo == c.hi) c.loOpen = c.hiOpen = false;
            if (!c.isFull(t)) r.setCondition(c);
        }
        for (std::size_t a = 0; a < kActCount; ++a) {
            r.sets[a] = rng.chance(0.7);
            if (!r.sets[a]) continue;
            const AttributeInfo& info = t.acts[a];
            r.value[a] = AttributeTable::gridValue(
                info, rng.between(0, AttributeTable::gridCount(info) - 1));
            if (rng.chance(0.5))
                r.stats[a] = {rng.uniform(), rng.uniform() * 0.1, rng.uniform(-0.2, 1.0)};
        }
        if (!r.sets[0] && !r.sets[1]) r.sets[1] = true, r.value[1] = 5;
        if (rng.chance(0.4)) {
            r.matches = rng.between(0, 500);
            r.fires = rng.between(0, 300);
            r.activity = rng.uniform();
            r.born = rng.between(0, 50);
            r.op = rng.chance(0.5) ? "creep" : "seed variant";
        }
        if (rng.chance(0.15)) r.fixed = static_cast<Fixed>(rng.between(1, 3));
        rs.rules.push_back(r);
    }
    return rs;
}

}  // namespace samuel::testing
