#pragma once
/// A settings struct's keys described once — name, range, where the value lives — so one
/// table drives reading (ConfigReader's checks and messages) and writing (JSON).

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/config_reader.h"

namespace samuel::core {

/// One key of struct S.
template <class S>
struct Key {
    const char* name;
    std::function<void(ConfigReader&, S&)> read;
    std::function<void(nlohmann::json&, S&)> write;  ///< on a copy: accessors are shared
};
template <class S>
using KeyTable = std::vector<Key<S>>;

/// The member a key reads and writes: `SAMUEL_FIELD(credit.alpha)`.
#define SAMUEL_FIELD(member) ([](auto& s) -> auto& { return (s.member); })

template <class S, class Get>
Key<S> numberKey(const char* name, Get get, double lo, double hi) {
    return {name, [=](ConfigReader& r, S& s) { r.number(name, get(s), lo, hi); },
            [=](nlohmann::json& j, S& s) { j[name] = get(s); }};
}
template <class S, class Get>
Key<S> integerKey(const char* name, Get get, int lo, int hi) {
    return {name, [=](ConfigReader& r, S& s) { r.integer(name, get(s), lo, hi); },
            [=](nlohmann::json& j, S& s) { j[name] = get(s); }};
}
template <class S, class Get>
Key<S> booleanKey(const char* name, Get get) {
    return {name, [=](ConfigReader& r, S& s) { r.boolean(name, get(s)); },
            [=](nlohmann::json& j, S& s) { j[name] = get(s); }};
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
            [=](nlohmann::json& j, S& s) { j[name] = nameOf(get(s)); }};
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
/// A nested object of keys (e.g. "obstacles" inside "task"), at the member get returns.
template <class S, class Sub, class Get>
Key<S> objectKey(const char* name, const KeyTable<Sub>& sub, Get get) {
    return {name,
            [=, &sub](ConfigReader& r, S& s) {
                ConfigReader o(r.object(name), r.pathOf(name), r.errors());
                readKeys(o, sub, get(s));
            },
            [=, &sub](nlohmann::json& j, S& s) { j[name] = writeKeys(sub, get(s)); }};
}

}  // namespace samuel::core
