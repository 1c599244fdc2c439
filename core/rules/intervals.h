#pragma once
/// Interval geometry on the attribute grid (spec §5): the operators widen, narrow and move
/// conditions with these, so cyclic attributes (bearing) and grid snapping are handled once.

#include "core/random.h"
#include "core/rules/attributes.h"
#include "core/rules/rule_set.h"

namespace samuel::core {

/// A condition in unwrapped coordinates: [lo, hi] with hi >= lo; for cyclic attributes hi may
/// exceed max, and a width of the whole circle means "anything".
struct Span {
    double lo, hi;
};

/// Condition c as a span (a wrapped cyclic interval gets hi beyond max).
Span unwrap(const Condition& c, const AttributeInfo& info);
/// v moved by whole periods into [lo, lo + period) (cyclic attributes; others unchanged).
double unwrapValue(double v, double lo, const AttributeInfo& info);
/// v moved by whole periods into [min, max].
double wrapValue(double v, const AttributeInfo& info);
/// Writes span s back into rule r's condition on attribute a, snapped outward to the grid;
/// drops the condition when it covers everything.
void storeSpan(Rule& r, Attr a, Span s, const AttributeTable& t);
/// A random grid value in [lo, hi].
double randomGrid(const AttributeInfo& info, Rng& rng, double lo, double hi);
/// v snapped to the attribute's grid, outward: down for a lower bound, up for an upper one.
double snapOutward(const AttributeInfo& info, double v, bool lower);

}  // namespace samuel::core
