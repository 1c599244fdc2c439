#pragma once
/// A settings struct's keys described once — name, range, where the value lives — so one
/// table drives reading (ConfigReader's checks and messages) and writing (JSON).

#include <cmath>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config_reader.h"

namespace samuel::core {

/// What a key holds, for values set after reading (a profile's per-episode draws).
enum class SlotKind : std::uint8_t { None, Number, Integer, Choice };

/// A key's value as a place to set: its kind, its allowed range or choices, and a setter.
template <class S>
struct Slot {
    SlotKind kind = SlotKind::None;
    double lo = 0, hi = 0;                                  ///< allowed range (Number, Integer)
    std::vector<std::string> choices;                       ///< allowed names (Choice)
    std::function<void(S&, double)> setNumber;              ///< Number, Integer (rounded)
    std::function<void(S&, const std::string&)> setChoice;  ///< Choice, by name
};

/// One key of struct S.
template <class S>
struct Key {
    const char* name;
    std::function<void(ConfigReader&, S&)> read;
    std::function<void(nlohmann::json&, S&)> write;  ///< on a copy: accessors are shared
    /// The slot at a dotted path below this key ("" for the key itself); kind None if none.
    std::function<Slot<S>(std::string_view rest)> slot;
};
template <class S>
using KeyTable = std::vector<Key<S>>;

/// The member a key reads and writes: `SAMUEL_FIELD(credit.alpha)`.
#define SAMUEL_FIELD(member) ([](auto& s) -> auto& { return (s.member); })

template <class S, class Get>
Key<S> numberKey(const char* name, Get get, double lo, double hi) {
    return {name, [=](ConfigReader& r, S& s) { r.number(name, get(s), lo, hi); },
            [=](nlohmann::json& j, S& s) { j[name] = get(s); },
            [=](std::string_view rest) {
                Slot<S> slot;
                if (!rest.empty()) return slot;
                slot.kind = SlotKind::Number, slot.lo = lo, slot.hi = hi;
                slot.setNumber = [=](S& s, double v) { get(s) = v; };
                return slot;
            }};
}
template <class S, class Get>
Key<S> integerKey(const char* name, Get get, int lo, int hi) {
    return {name, [=](ConfigReader& r, S& s) { r.integer(name, get(s), lo, hi); },
            [=](nlohmann::json& j, S& s) { j[name] = get(s); },
            [=](std::string_view rest) {
                Slot<S> slot;
                if (!rest.empty()) return slot;
                slot.kind = SlotKind::Integer, slot.lo = lo, slot.hi = hi;
                slot.setNumber = [=](S& s, double v) { get(s) = static_cast<int>(std::lround(v)); };
                return slot;
            }};
}
template <class S, class Get>
Key<S> booleanKey(const char* name, Get get) {
    return {name, [=](ConfigReader& r, S& s) { r.boolean(name, get(s)); },
            [=](nlohmann::json& j, S& s) { j[name] = get(s); },
            [](std::string_view) { return Slot<S>{}; }};
}
/// A value with a few named choices (an enum, or a bool read as two words).
template <class S, class Get, class V>
Key<S> choiceKey(const char* name, Get get, std::vector<std::pair<std::string, V>> choices) {
    auto nameOf = [choices](const V& v) {
        for (const auto& [n, c] : choices)
            if (c == v) return n;
        return choices.front().first;
    };
    std::vector<std::string> names;
    names.reserve(choices.size());
    for (const auto& c : choices) names.push_back(c.first);
    return {name,
            [=](ConfigReader& r, S& s) {
                std::string text = nameOf(get(s));
                r.choice(name, text, names);
                for (const auto& [n, c] : choices)
                    if (n == text) get(s) = c;
            },
            [=](nlohmann::json& j, S& s) { j[name] = nameOf(get(s)); },
            [=](std::string_view rest) {
                Slot<S> slot;
                if (!rest.empty()) return slot;
                slot.kind = SlotKind::Choice, slot.choices = names;
                slot.setChoice = [=](S& s, const std::string& text) {
                    for (const auto& [n, c] : choices)
                        if (n == text) get(s) = c;
                };
                return slot;
            }};
}

/// Reads every key of the table that is present (through r, which checks it).
template <class S>
void readKeys(ConfigReader& r, const KeyTable<S>& table, S& s) {
    for (const Key<S>& k : table) k.read(r, s);
}
/// Writes every key of the table.
template <class S>
nlohmann::json writeKeys(const KeyTable<S>& table, S s) {
    nlohmann::json j = nlohmann::json::object();
    for (const Key<S>& k : table) k.write(j, s);
    return j;
}
/// The slot at a dotted path ("sonar.noise_sd_in") of a table; kind None when no key is there.
template <class S>
Slot<S> findSlot(const KeyTable<S>& table, std::string_view path) {
    const auto dot = path.find('.');
    const std::string_view head = path.substr(0, dot);
    const std::string_view rest = dot == std::string_view::npos ? "" : path.substr(dot + 1);
    for (const Key<S>& k : table)
        if (head == k.name) return k.slot ? k.slot(rest) : Slot<S>{};
    return {};
}
/// A nested object of keys (e.g. "obstacles" inside "task"), at the member get returns.
template <class S, class Sub, class Get>
Key<S> objectKey(const char* name, const KeyTable<Sub>& sub, Get get) {
    return {name,
            [=, &sub](ConfigReader& r, S& s) {
                ConfigReader o(r.object(name), r.pathOf(name), r.errors());
                readKeys(o, sub, get(s));
            },
            [=, &sub](nlohmann::json& j, S& s) { j[name] = writeKeys(sub, get(s)); },
            [=, &sub](std::string_view rest) {
                Slot<S> slot;
                const Slot<Sub> inner = findSlot(sub, rest);
                slot.kind = inner.kind, slot.lo = inner.lo, slot.hi = inner.hi;
                slot.choices = inner.choices;
                if (inner.setNumber)
                    slot.setNumber = [=](S& s, double v) { inner.setNumber(get(s), v); };
                if (inner.setChoice)
                    slot.setChoice = [=](S& s, const std::string& v) {
                        inner.setChoice(get(s), v);
                    };
                return slot;
            }};
}

}  // namespace samuel::core
