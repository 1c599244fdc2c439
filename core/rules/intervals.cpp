// Interval geometry on the attribute grid: cyclic spans unwrapped and back, snapping to the
// grid, random grid values.
#include "core/rules/intervals.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace samuel::core {

Span unwrap(const Condition& c, const AttributeInfo& info) {
    if (c.lo <= c.hi) return {c.lo, c.hi};
    return {c.lo, c.hi + (info.max - info.min)};
}

double unwrapValue(double v, double lo, const AttributeInfo& info) {
    if (!info.cyclic) return v;
    const double period = info.max - info.min;
    while (v < lo) v += period;
    while (v >= lo + period) v -= period;
    return v;
}

double wrapValue(double v, const AttributeInfo& info) {
    const double period = info.max - info.min;
    while (v > info.max) v -= period;
    while (v < info.min) v += period;
    return v;
}

// Writes span s back into rule r's condition on attribute a; drops it when it covers all.
void storeSpan(Rule& r, Attr a, Span s, const AttributeTable& t) {
    const AttributeInfo& info = t[a];
    if (info.cyclic) {
        if (s.hi - s.lo >= info.max - info.min) return r.removeCondition(a);
        // Every bound an operator writes lies on the grid (outward, so readings stay inside).
        Condition c{a, snapOutward(info, wrapValue(s.lo, info), true),
                    snapOutward(info, wrapValue(s.hi, info), false)};
        if (c.lo == info.max && c.hi != info.max) c.lo = info.min;  // +180 == -180
        if (c.hi == info.min && c.lo != info.min) c.hi = info.max;
        if (c.lo == info.min && c.hi == info.max) return r.removeCondition(a);
        return r.setCondition(c);
    }
    s.lo = std::clamp(s.lo, info.min, info.max);
    s.hi = std::clamp(s.hi, info.min, info.max);
    if (s.lo > s.hi) std::swap(s.lo, s.hi);
    Condition c{a, snapOutward(info, s.lo, true), snapOutward(info, s.hi, false)};
    if (c.isFull(t)) return r.removeCondition(a);
    r.setCondition(c);
}

double randomGrid(const AttributeInfo& info, Rng& rng, double lo, double hi) {
    // A random grid value in [lo, hi].
    std::vector<double> v;
    const int n = AttributeTable::gridCount(info);
    for (int k = 0; k < n; ++k) {
        const double g = AttributeTable::gridValue(info, k);
        if (g >= lo && g <= hi) v.push_back(g);
    }
    if (v.empty()) return AttributeTable::snapTo(info, lo);
    return v[rng.below(v.size())];
}

double snapOutward(const AttributeInfo& info, double v, bool lower) {
    if (v <= info.min) return info.min;
    if (v >= info.max) return info.max;
    const double k = (v - info.min) / info.step;
    const double g = info.min + (lower ? std::floor(k + 1e-9) : std::ceil(k - 1e-9)) * info.step;
    return std::clamp(g, info.min, info.max);
}

}  // namespace samuel::core
