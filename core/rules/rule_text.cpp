// The rule language's parser: tokens to rules, with positioned diagnostics.
#include "core/rules/rule_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/rules/rule_lexer.h"

namespace samuel::core {

std::string Diagnostic::format(std::string_view file) const {
    std::string out(file);
    out += ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    if (warning) out += "warning: ";
    return out + message;
}

bool ParseResult::ok() const {
    return errorCount() == 0;
}

int ParseResult::errorCount() const {
    return static_cast<int>(std::count_if(diagnostics.begin(), diagnostics.end(),
                                          [](const Diagnostic& d) { return !d.warning; }));
}
namespace {

using namespace detail;

struct ParseError {};

class Parser {
public:
    Parser(std::vector<Token> toks, const AttributeTable& t, std::vector<Diagnostic>& d,
           std::vector<RuleSpan>& spans)
        : toks_(std::move(toks)), table_(t), diags_(d), spans_(spans) {}

    RuleSet run() {
        RuleSet rs;
        while (peek().kind != Tok::End) {
            try {
                if (keyword(peek(), "ruleset")) {
                    next();
                    rs.name = expectString("a rule-set name in quotes after 'ruleset'");
                } else if (keyword(peek(), "origin")) {
                    next();
                    rs.origin = expectString("an origin in quotes after 'origin'");
                } else if (startsRule(peek())) {
                    const Token& first = peek();
                    RuleSpan span{first.begin, first.end, first.line};
                    const Fixed fixed = protection();
                    if (!keyword(peek(), "if"))
                        error(peek(), "expected 'IF' after '" + first.text + "', found " +
                                          describe(peek()));
                    rs.rules.push_back(rule());
                    rs.rules.back().fixed = fixed;
                    span.end = toks_[pos_ - 1].end;
                    spans_.push_back(span);
                } else {
                    error(peek(),
                          "expected 'IF' (or FIXED, FROZEN, DEFAULT) to start a rule, found " +
                              describe(peek()));
                }
            } catch (const ParseError&) {
                // Recover at the next rule so later errors are reported too.
                if (peek().kind != Tok::End && startsRule(peek())) next();
                while (peek().kind != Tok::End && !startsRule(peek()) &&
                       !keyword(peek(), "ruleset"))
                    next();
            }
        }
        return rs;
    }

private:
    // A rule opens with IF, or with the word of its protection (SAMUEL-97's Fixed field).
    static std::optional<Fixed> protectionWord(const Token& t) {
        for (Fixed f : kProtections)
            if (keyword(t, fixedWord(f))) return f;
        return std::nullopt;
    }
    static bool startsRule(const Token& t) {
        return keyword(t, "if") || protectionWord(t).has_value();
    }
    Fixed protection() {
        const std::optional<Fixed> f = protectionWord(peek());
        if (!f) return Fixed::None;
        next();
        return *f;
    }

    const Token& peek() const { return toks_[pos_]; }
    const Token& next() { return toks_[pos_ < toks_.size() - 1 ? pos_++ : pos_]; }

    static std::string describe(const Token& t) {
        switch (t.kind) {
            case Tok::End:
                return "the end of the file";
            case Tok::String:
                return "string \"" + t.text + "\"";
            default:
                return "'" + t.text + "'";
        }
    }
    [[noreturn]] void error(const Token& t, const std::string& msg) {
        diags_.push_back({t.line, t.column, msg, false});
        throw ParseError{};
    }
    void warn(const Token& t, const std::string& msg) {
        diags_.push_back({t.line, t.column, msg, true});
    }
    std::string expectString(const std::string& what) {
        if (peek().kind != Tok::String)
            error(peek(), "expected " + what + ", found " + describe(peek()));
        return next().text;
    }
    bool isPunct(std::string_view p) const { return peek().kind == Tok::Punct && peek().text == p; }
    void expectPunct(std::string_view p, const std::string& context) {
        if (!isPunct(p))
            error(peek(),
                  "expected '" + std::string(p) + "' " + context + ", found " + describe(peek()));
        next();
    }
    double number(const std::string& context) {
        if (peek().kind != Tok::Number)
            error(peek(), "expected a number " + context + ", found " + describe(peek()));
        if (peek().bad) error(peek(), "'" + peek().text + "' is not a number");
        return next().number;
    }
    // A value for an attribute or action, clamped to the range and snapped to the grid.
    double gridValue(const AttributeInfo& info, const std::string& context) {
        const Token& t = peek();
        const double raw = number(context);
        if (raw < info.min || raw > info.max) {
            const double c = std::clamp(raw, info.min, info.max);
            warn(t, formatNumber(raw) + " is outside " + std::string(info.name) + "'s range [" +
                        formatNumber(info.min) + ", " + formatNumber(info.max) + "]; using " +
                        formatNumber(c));
            return c;
        }
        const double s = AttributeTable::snapTo(info, raw);
        if (s != raw)
            warn(t, formatNumber(raw) + " is not on " + std::string(info.name) + "'s grid of " +
                        formatNumber(info.step) + " " + std::string(info.unit) + "; using " +
                        formatNumber(s));
        return s;
    }

    Condition condition() {
        const Token& name = peek();
        if (name.kind != Tok::Ident) error(name, "expected a sensor name, found " + describe(name));
        auto attr = table_.findAttr(name.text);
        if (!attr) error(name, "unknown sensor '" + name.text + "'" + suggestAttrs());
        next();
        const AttributeInfo& info = table_[*attr];
        Condition c;
        c.attr = *attr;
        c.lo = info.min;
        c.hi = info.max;
        const std::string ctx = "for " + std::string(info.name);
        const Token& op = peek();
        if (op.kind == Tok::Punct && (op.text == "<" || op.text == "<=")) {
            next();
            c.hi = gridValue(info, "after '" + op.text + "'");
            c.hiOpen = op.text == "<";
        } else if (op.kind == Tok::Punct && (op.text == ">" || op.text == ">=")) {
            next();
            c.lo = gridValue(info, "after '" + op.text + "'");
            c.loOpen = op.text == ">";
        } else if (op.kind == Tok::Punct && op.text == "=") {
            next();
            c.lo = c.hi = gridValue(info, "after '='");
        } else if (keyword(op, "in")) {
            next();
            if (isPunct("("))
                c.loOpen = true;
            else if (!isPunct("["))
                error(peek(), "expected '[' or '(' after 'in', found " + describe(peek()));
            next();
            const Token& loTok = peek();
            c.lo = gridValue(info, "as the interval's lower bound");
            expectPunct(",", "between the interval's bounds");
            c.hi = gridValue(info, "as the interval's upper bound");
            if (isPunct(")"))
                c.hiOpen = true;
            else if (!isPunct("]"))
                error(peek(),
                      "expected ']' or ')' to close the interval, found " + describe(peek()));
            next();
            if (c.lo > c.hi && !info.cyclic)
                error(loTok, "empty interval: lower bound " + formatNumber(c.lo) +
                                 " is above upper bound " + formatNumber(c.hi) + " " + ctx);
        } else {
            error(op, "expected a comparison ('<', '<=', '>', '>=', '=' or 'in') after '" +
                          name.text + "', found " + describe(op));
        }
        if (c.lo == c.hi && (c.loOpen || c.hiOpen))
            error(op, "empty condition on " + std::string(info.name));
        return c;
    }

    std::string suggestAttrs() const {
        std::string s = "; sensors are ";
        for (std::size_t i = 0; i < kAttrCount; ++i)
            s += (i ? ", " : "") + std::string(table_.attrs[i].name);
        return s;
    }

    void action(Rule& r) {
        const Token& name = peek();
        if (name.kind != Tok::Ident)
            error(name, "expected an action ('speed' or 'turn'), found " + describe(name));
        auto act = table_.findAct(name.text);
        if (!act) error(name, "unknown action '" + name.text + "'; actions are speed and turn");
        next();
        const auto a = static_cast<std::size_t>(*act);
        if (r.sets[a]) error(name, "action '" + name.text + "' is set twice in one rule");
        expectPunct("=", "after action '" + name.text + "'");
        r.value[a] = gridValue(table_[*act], "after '" + name.text + " ='");
        r.sets[a] = true;
    }

    // WITH …: the statistics a printed rule carries, until the next rule.
    void stats(Rule& r) {
        for (;;) {
            const Token& t = peek();
            if (t.kind != Tok::Ident || startsRule(t) || keyword(t, "ruleset")) return;
            if (auto act = table_.findAct(t.text)) {
                next();
                actionStats(r.stats[static_cast<std::size_t>(*act)], t.text);
                continue;
            }
            next();
            expectPunct("=", "after '" + t.text + "'");
            if (t.text == "op")
                r.op = expectString("an operator name in quotes after 'op ='");
            else
                counter(r, t);
        }
    }

    // speed(mu=…, var=…, strength=…)
    void actionStats(ActionStats& st, const std::string& action) {
        expectPunct("(", "after '" + action + "' in statistics");
        for (;;) {
            const Token& k = peek();
            if (k.kind != Tok::Ident)
                error(k, "expected mu, var or strength, found " + describe(k));
            next();
            expectPunct("=", "after '" + k.text + "'");
            const double v = number("for '" + k.text + "'");
            if (k.text == "mu")
                st.mu = v;
            else if (k.text == "var") {
                if (v < 0) error(k, "var must not be negative");
                st.var = v;
            } else if (k.text == "strength")
                st.strength = v;
            else
                error(k, "unknown statistic '" + k.text + "'; expected mu, var or strength");
            if (isPunct(")")) break;
            expectPunct(",", "between statistics");
        }
        next();
    }

    // matches=…, fires=…, born=…, id=… (whole numbers) and activity=….
    void counter(Rule& r, const Token& t) {
        const Token& vt = peek();
        const double v = number("for '" + t.text + "'");
        auto whole = [&]() {
            if (v != std::floor(v) || v < 0 || v > 1e9)
                error(vt, "'" + t.text + "' must be a whole number >= 0");
            return static_cast<int>(v);
        };
        if (t.text == "matches")
            r.matches = whole();
        else if (t.text == "fires")
            r.fires = whole();
        else if (t.text == "born")
            r.born = whole();
        else if (t.text == "id")
            r.id = whole();
        else if (t.text == "activity")
            r.activity = v;
        else
            error(t, "unknown statistic '" + t.text +
                         "'; expected speed(...), turn(...), matches, fires, activity, born, id "
                         "or op");
    }

    Rule rule() {
        next();  // IF
        Rule r;
        if (keyword(peek(), "true")) {
            next();
        } else {
            for (;;) {
                const Token& at = peek();
                Condition c = condition();
                if (r.find(c.attr))
                    error(at, "sensor '" + std::string(table_[c.attr].name) +
                                  "' is tested twice in one rule; use 'in [a, b]'");
                if (!c.isFull(table_)) r.setCondition(c);
                if (!keyword(peek(), "and")) break;
                next();
            }
        }
        if (!keyword(peek(), "then"))
            error(peek(), "expected 'AND' or 'THEN' after a condition, found " + describe(peek()));
        next();
        for (;;) {
            action(r);
            if (!keyword(peek(), "and")) break;
            next();
        }
        if (keyword(peek(), "with")) {
            next();
            stats(r);
        } else if (peek().kind != Tok::End && !startsRule(peek()) && !keyword(peek(), "ruleset")) {
            error(peek(), "expected 'AND', 'WITH' or the next rule after an action, found " +
                              describe(peek()));
        }
        return r;
    }

    std::vector<Token> toks_;
    std::size_t pos_ = 0;
    const AttributeTable& table_;
    std::vector<Diagnostic>& diags_;
    std::vector<RuleSpan>& spans_;
};

}  // namespace

ParseResult parseRuleSet(std::string_view text, const AttributeTable& table) {
    ParseResult result;
    auto tokens = Lexer(text, result.diagnostics).run();
    result.ruleSet = Parser(std::move(tokens), table, result.diagnostics, result.spans).run();
    std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
    return result;
}

ParseResult parseRuleFile(const std::string& path, const AttributeTable& table) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        ParseResult r;
        r.diagnostics.push_back({0, 0, "cannot open file", false});
        return r;
    }
    std::ostringstream s;
    s << in.rdbuf();
    return parseRuleSet(s.str(), table);
}

RuleSet loadRuleSet(const std::string& path, const AttributeTable& table) {
    ParseResult r = parseRuleFile(path, table);
    if (!r.ok()) {
        std::string msg;
        for (const auto& d : r.diagnostics)
            if (!d.warning) msg += (msg.empty() ? "" : "\n") + d.format(path);
        throw std::runtime_error(msg);
    }
    return std::move(r.ruleSet);
}

}  // namespace samuel::core
