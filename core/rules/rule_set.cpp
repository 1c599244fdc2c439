// Rules and rule sets: conditions, statistics, behaviour equality.
#include "core/rules/rule_set.h"

#include <algorithm>

namespace samuel::core {

double Rule::meanStrength() const {
    double sum = 0;
    int n = 0;
    for (std::size_t a = 0; a < kActCount; ++a)
        if (sets[a]) sum += stats[a].strength, ++n;
    return n ? sum / n : 0.0;
}

const Condition* Rule::find(Attr a) const {
    for (const auto& c : conditions)
        if (c.attr == a) return &c;
    return nullptr;
}

void Rule::setCondition(const Condition& cond) {
    Condition c = cond;
    // A one-point interval is closed: [v, v) would match nothing and not read back.
    if (c.lo == c.hi) c.loOpen = c.hiOpen = false;
    auto it = std::lower_bound(conditions.begin(), conditions.end(), c.attr,
                               [](const Condition& x, Attr a) { return x.attr < a; });
    if (it != conditions.end() && it->attr == c.attr)
        *it = c;
    else
        conditions.insert(it, c);
}

void Rule::removeCondition(Attr a) {
    std::erase_if(conditions, [a](const Condition& c) { return c.attr == a; });
}

bool Rule::sameBehaviour(const Rule& o) const {
    if (conditions != o.conditions || sets != o.sets) return false;
    for (std::size_t a = 0; a < kActCount; ++a)
        if (sets[a] && value[a] != o.value[a]) return false;
    return true;
}

}  // namespace samuel::core
