// The attribute table: every sensor and action with its range, unit and grid.
#include "core/rules/attributes.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace samuel::core {

std::optional<Attr> AttributeTable::findAttr(std::string_view name) const {
    std::string n(name);
    if (n.rfind("front_", 0) == 0) n = "forward_" + n.substr(6);
    for (std::size_t i = 0; i < kAttrCount; ++i)
        if (attrs[i].name == n) return static_cast<Attr>(i);
    return std::nullopt;
}

std::optional<Act> AttributeTable::findAct(std::string_view name) const {
    for (std::size_t i = 0; i < kActCount; ++i)
        if (acts[i].name == name) return static_cast<Act>(i);
    return std::nullopt;
}

int AttributeTable::gridCount(const AttributeInfo& info) {
    const double n = (info.max - info.min) / info.step;
    const int whole = static_cast<int>(std::floor(n + 1e-9));
    return whole + 1 + (std::fabs(n - whole) > 1e-9 ? 1 : 0);
}

double AttributeTable::gridValue(const AttributeInfo& info, int k) {
    return std::min(info.max, info.min + k * info.step);
}

double AttributeTable::snapTo(const AttributeInfo& info, double v) {
    if (!(v >= info.min)) return info.min;  // also catches NaN
    if (v >= info.max) return info.max;
    const double k = std::round((v - info.min) / info.step);
    const double g = info.min + k * info.step;
    // The range's end is a grid point too, even when the step does not divide the range.
    if (info.max - v < std::fabs(g - v)) return info.max;
    return std::min(g, info.max);
}

const AttributeTable& defaultAttributes() {
    static const AttributeTable table;
    return table;
}

}  // namespace samuel::core
