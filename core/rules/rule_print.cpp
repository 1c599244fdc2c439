// The rule language's printer: rule sets back to text that parses to the same rule set.
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "core/rules/rule_text.h"

namespace samuel::core {

std::string formatNumber(double v) {
    if (v == 0) return "0";  // no "-0"
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

namespace {

std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c == '\n' ? ' ' : c;
    }
    return out + "\"";
}

}  // namespace

std::string printCondition(const Condition& c, const AttributeTable& table) {
    const auto& info = table[c.attr];
    std::string n(info.name);
    const bool loEnd = c.lo <= info.min && !c.loOpen;
    const bool hiEnd = c.hi >= info.max && !c.hiOpen;
    if (c.lo <= c.hi) {
        if (c.lo == c.hi && !c.loOpen && !c.hiOpen) return n + " = " + formatNumber(c.lo);
        if (loEnd && !hiEnd) return n + (c.hiOpen ? " < " : " <= ") + formatNumber(c.hi);
        if (hiEnd && !loEnd) return n + (c.loOpen ? " > " : " >= ") + formatNumber(c.lo);
    }
    return n + " in " + (c.loOpen ? "(" : "[") + formatNumber(c.lo) + ", " + formatNumber(c.hi) +
           (c.hiOpen ? ")" : "]");
}

std::string printRule(const Rule& r, const AttributeTable& table, bool withStats) {
    std::string out;
    for (const char* c = fixedWord(r.fixed); *c; ++c)
        out += static_cast<char>(std::toupper(static_cast<unsigned char>(*c)));
    out += out.empty() ? "IF " : " IF ";
    if (r.conditions.empty()) out += "true";
    for (std::size_t i = 0; i < r.conditions.size(); ++i)
        out += (i ? " AND " : "") + printCondition(r.conditions[i], table);
    out += " THEN ";
    bool first = true;
    for (std::size_t a = 0; a < kActCount; ++a) {
        if (!r.sets[a]) continue;
        out += (first ? "" : " AND ") + std::string(table.acts[a].name) + " = " +
               formatNumber(r.value[a]);
        first = false;
    }
    if (!withStats) return out;
    const Rule fresh;
    std::string st;
    for (std::size_t a = 0; a < kActCount; ++a) {
        if (r.stats[a] == fresh.stats[a]) continue;
        st += " " + std::string(table.acts[a].name) + "(mu=" + formatNumber(r.stats[a].mu) +
              ", var=" + formatNumber(r.stats[a].var) +
              ", strength=" + formatNumber(r.stats[a].strength) + ")";
    }
    if (r.matches != fresh.matches) st += " matches=" + std::to_string(r.matches);
    if (r.fires != fresh.fires) st += " fires=" + std::to_string(r.fires);
    if (r.activity != fresh.activity) st += " activity=" + formatNumber(r.activity);
    if (r.born != fresh.born) st += " born=" + std::to_string(r.born);
    if (r.op != fresh.op) st += " op=" + quote(r.op);
    if (r.id != fresh.id) st += " id=" + std::to_string(r.id);
    if (!st.empty()) out += "\n    WITH" + st;
    return out;
}

std::string printRuleSet(const RuleSet& rs, const AttributeTable& table) {
    std::string out;
    if (!rs.name.empty()) out += "ruleset " + quote(rs.name) + "\n";
    if (!rs.origin.empty()) out += "origin " + quote(rs.origin) + "\n";
    if (!out.empty()) out += "\n";
    for (const auto& r : rs.rules) out += printRule(r, table) + "\n";
    return out;
}

}  // namespace samuel::core
