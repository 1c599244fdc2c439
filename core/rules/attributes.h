#pragma once
/// The attribute table of spec §3: the virtual sensors rules condition on and the actions they
/// set, with ranges and step grids. Parser, operators, editor and views all read this table.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace samuel::core {

/// The virtual sensors, in table order.
enum class Attr : std::uint8_t {
    ForwardSonar,
    LeftSonar,
    RearSonar,
    RightSonar,
    ForwardIr,
    LeftIr,
    RearIr,
    RightIr,
    Time,
    Speed,
    Range,
    Bearing,
};
inline constexpr std::size_t kAttrCount = 12;

/// The two actions.
enum class Act : std::uint8_t { Speed, Turn };
inline constexpr std::size_t kActCount = 2;

/// Values of every virtual sensor at one decision, in the paper's units, indexed by Attr.
using SensorState = std::array<double, kAttrCount>;

/// Range and grid of one attribute or action.
struct AttributeInfo {
    std::string_view name;
    std::string_view unit;
    double min;
    double max;
    double step;
    bool cyclic;
};

/// The table: ranges and grids for every attribute and action (spec §3 defaults).
struct AttributeTable {
    std::array<AttributeInfo, kAttrCount> attrs{{
        {"forward_sonar", "in", 0, 240, 6, false},
        {"left_sonar", "in", 0, 240, 6, false},
        {"rear_sonar", "in", 0, 240, 6, false},
        {"right_sonar", "in", 0, 240, 6, false},
        {"forward_ir", "in", 0, 24, 1, false},
        {"left_ir", "in", 0, 24, 1, false},
        {"rear_ir", "in", 0, 24, 1, false},
        {"right_ir", "in", 0, 24, 1, false},
        {"time", "steps", 0, 79, 4, false},
        {"speed", "in/s", -1, 5, 1, false},
        {"range", "in", 0, 480, 12, false},
        {"bearing", "deg", -180, 180, 10, true},
    }};
    std::array<AttributeInfo, kActCount> acts{{
        {"speed", "in/s", -1, 5, 1, false},
        {"turn", "deg/s", -40, 40, 5, false},
    }};

    const AttributeInfo& operator[](Attr a) const { return attrs[static_cast<std::size_t>(a)]; }
    const AttributeInfo& operator[](Act a) const { return acts[static_cast<std::size_t>(a)]; }

    /// Looks up an attribute by name; `front_` is accepted for `forward_` (the paper's spelling).
    std::optional<Attr> findAttr(std::string_view name) const;
    /// Looks up an action by name.
    std::optional<Act> findAct(std::string_view name) const;

    /// Nearest grid value of attribute a to v, clamped to its range.
    double snap(Attr a, double v) const { return snapTo((*this)[a], v); }
    /// Nearest grid value of action a to v, clamped to its range.
    double snap(Act a, double v) const { return snapTo((*this)[a], v); }
    /// Nearest grid value of info to v, clamped to the range.
    static double snapTo(const AttributeInfo& info, double v);
    /// Number of grid points of info (the range's end counts even when off the grid).
    static int gridCount(const AttributeInfo& info);
    /// The k-th grid point of info.
    static double gridValue(const AttributeInfo& info, int k);
};

/// The default table, for code that has no experiment at hand.
const AttributeTable& defaultAttributes();

}  // namespace samuel::core
