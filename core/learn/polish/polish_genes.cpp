// The numbers of a rule-set text as polish's genes, and candidates written back into the text.
#include "core/learn/polish/polish_genes.h"

#include <algorithm>
#include <cctype>
#include <charconv>  // rule_lexer.h needs these before it
#include <cmath>
#include <iterator>
#include <map>
#include <stdexcept>
#include <tuple>

#include "core/rules/rule_lexer.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

namespace {

using detail::Tok;
using detail::Token;

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool isPunct(const std::vector<Token>& t, std::size_t i, std::string_view any) {
    if (i >= t.size() || t[i].kind != Tok::Punct) return false;
    for (std::size_t p = 0; p < any.size();) {  // any: space-separated spellings
        const std::size_t q = std::min(any.find(' ', p), any.size());
        if (t[i].text == any.substr(p, q - p)) return true;
        p = q + 1;
    }
    return false;
}

bool isNumber(const std::vector<Token>& t, std::size_t i) {
    return i < t.size() && t[i].kind == Tok::Number && !t[i].bad;
}

// The info of a name where it stands: an attribute before THEN, an action after it.
const AttributeInfo* infoOf(const AttributeTable& table, const std::string& name, bool action) {
    if (action) {
        const auto a = table.findAct(name);
        return a ? &table[*a] : nullptr;
    }
    const auto a = table.findAttr(name);
    return a ? &table[*a] : nullptr;
}

// Mirror linking's key of a name: left_ and right_ twins share one, and the sign of a signed
// quantity (bearing, turn: the task is symmetric about the robot's heading) is dropped.
std::string mirrorFamily(std::string name) {
    for (const char* side : {"left_", "right_"})
        if (name.rfind(side, 0) == 0) return "side_" + name.substr(std::string(side).size());
    return name;
}

bool isSigned(std::string_view name) {
    return name == "bearing" || name == "turn";
}

}  // namespace

NumberGenes::NumberGenes(std::string text, GeneLinking linking, const AttributeTable& table)
    : text_(std::move(text)) {
    const ParseResult parsed = parseRuleSet(text_, table);
    if (!parsed.ok()) throw std::runtime_error("polish: the rule set does not parse");
    // Genes keyed by (action?, name, value): equal numbers of one attribute move as one.
    std::map<std::tuple<bool, std::string, double>, int> linked;
    const bool mirror = linking == GeneLinking::Mirror;
    auto addSlot = [&](const Token& tok, const AttributeInfo& info, bool action, int side,
                       bool open) {
        NumberSlot s{tok.begin, tok.end, info, -1, -1, 1, tok.number, false, side, open};
        const bool flip = mirror && isSigned(info.name);
        if (flip && tok.number == 0) {  // its own mirror image: moving it would break symmetry
            slots_.push_back(s);
            return;
        }
        const auto key = std::make_tuple(
            action, mirror ? mirrorFamily(std::string(info.name)) : std::string(info.name),
            flip ? std::abs(tok.number) : tok.number);
        auto it = linking == GeneLinking::None ? linked.end() : linked.find(key);
        if (it == linked.end()) {
            genes_.push_back({info, tok.number, {}});
            it = linked.insert_or_assign(key, int(genes_.size()) - 1).first;
        }
        s.gene = it->second;
        if (genes_[std::size_t(s.gene)].value != tok.number) s.sign = -1;  // its mirror image
        genes_[std::size_t(s.gene)].uses.push_back(int(slots_.size()));
        slots_.push_back(s);
    };
    std::vector<Diagnostic> ignored;
    const std::vector<Token> all = detail::Lexer(text_, ignored).run();
    for (const RuleSpan& span : parsed.spans) {
        std::vector<Token> t;  // only the rule's own tokens: from its IF to its last token
        std::copy_if(all.begin(), all.end(), std::back_inserter(t), [&](const Token& k) {
            return k.begin >= span.begin && k.end <= span.end && k.kind != Tok::End;
        });
        bool action = false;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (t[i].kind != Tok::Ident) continue;
            const std::string word = lower(t[i].text);
            if (word == "then") action = true;
            if (word == "with") break;  // statistics are not genes
            const AttributeInfo* info = infoOf(table, t[i].text, action);
            if (!info) continue;
            if (isPunct(t, i + 1, "< <= > >= =") && isNumber(t, i + 2)) {
                const std::string& op = t[i + 1].text;
                const int side = action || op == "=" ? 0 : op[0] == '<' ? 1 : -1;
                addSlot(t[i + 2], *info, action, side, op == "<" || op == ">");
            } else if (i + 6 < t.size() && lower(t[i + 1].text) == "in" &&
                       isPunct(t, i + 2, "[ (") && isNumber(t, i + 3) && isPunct(t, i + 4, ",") &&
                       isNumber(t, i + 5) && isPunct(t, i + 6, "] )")) {
                addSlot(t[i + 3], *info, action, -1, t[i + 2].text == "(");
                addSlot(t[i + 5], *info, action, 1, t[i + 6].text == ")");
                NumberSlot& lo = slots_[slots_.size() - 2];
                lo.pairWith = int(slots_.size()) - 1;
                slots_.back().pairWith = int(slots_.size()) - 2;
                lo.wrapping = info->cyclic && t[i + 3].number > t[i + 5].number;
            }
        }
    }
}

std::vector<double> NumberGenes::start() const {
    std::vector<double> x;
    for (const NumberGene& g : genes_) x.push_back(g.value / g.info.step);
    return x;
}

std::vector<double> NumberGenes::snapped(const std::vector<double>& x) const {
    if (x.size() != genes_.size())
        throw std::invalid_argument("polish: a point of " + std::to_string(x.size()) +
                                    " values for " + std::to_string(genes_.size()) + " genes");
    std::vector<double> v(genes_.size());
    for (std::size_t i = 0; i < genes_.size(); ++i)
        v[i] = AttributeTable::snapTo(genes_[i].info, x[i] * genes_[i].info.step);
    return v;
}

std::string NumberGenes::textOf(const std::vector<double>& x, int* repaired) const {
    const std::vector<double> v = snapped(x);
    std::vector<double> slotValue(slots_.size());
    for (std::size_t s = 0; s < slots_.size(); ++s)
        slotValue[s] =
            slots_[s].gene < 0 ? slots_[s].input : slots_[s].sign * v[std::size_t(slots_[s].gene)];
    int moved = 0;
    auto step = [](const AttributeInfo& info, double value, double by) {
        return AttributeTable::snapTo(info, value + by * info.step);
    };
    for (std::size_t s = 0; s < slots_.size(); ++s) {
        const NumberSlot& n = slots_[s];
        const AttributeInfo& info = n.info;
        if (n.pairWith >= 0) {
            if (n.side > 0) continue;  // the interval's hi: done with its lo
            const std::size_t hi = std::size_t(n.pairWith);
            double& a = slotValue[s];
            double& b = slotValue[hi];
            if (n.wrapping ? a < b : a > b) std::swap(a, b);
            // `in [a, a)` is empty: one step apart. An interval that does not wrap is nearly
            // empty there and widens to one step; a wrapping one is nearly the whole circle
            // there (its lo came down to its hi) and stays wrapping, all but one step.
            if (a == b && (n.open || slots_[hi].open)) {
                ++moved;
                double& low = n.wrapping ? b : a;  // the bound that may step down
                double& high = n.wrapping ? a : b;
                if (high < info.max)
                    high = step(info, high, 1);
                else
                    low = step(info, low, -1);
            }
        } else if (n.open && n.side == 1 && slotValue[s] <= info.min) {  // `< min`: empty
            ++moved, slotValue[s] = step(info, info.min, 1);
        } else if (n.open && n.side == -1 && slotValue[s] >= info.max) {  // `> max`: empty
            ++moved, slotValue[s] = step(info, info.max, -1);
        }
    }
    if (repaired) *repaired = moved;
    std::string out = text_;
    for (std::size_t s = slots_.size(); s-- > 0;)  // back to front: offsets stay valid
        out.replace(slots_[s].begin, slots_[s].end - slots_[s].begin, formatNumber(slotValue[s]));
    return out;
}

}  // namespace samuel::core
