// The distilled file's text: a header that says how it was made, a comment per rule.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/distill/distill.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"

namespace samuel::core {

namespace {

std::string percent(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100 * v);
    return buf;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

// Wraps words into comment lines of at most 100 characters.
std::string commentLines(const std::string& words) {
    std::istringstream in(words);
    std::string out, line = "#", w;
    while (in >> w) {
        if (line.size() + 1 + w.size() > 100) {
            out += line + "\n";
            line = "#";
        }
        line += " " + w;
    }
    return out + line + "\n";
}

bool matchesAll(const Rule& r, const SensorState& s) {
    for (const Condition& c : r.conditions)
        if (!c.matches(s[static_cast<std::size_t>(c.attr)])) return false;
    return true;
}

std::string polishNote(const DistillResult& r) {
    if (!r.polishRan) return "not polished (the budget left too few episodes)";
    return (r.polished ? "polished: " : "polish did not win, kept: ") +
           percent(r.polishedValidation);
}

}  // namespace

std::string distillHeader(const MlpPolicy& policy, const std::vector<Profile>& profiles,
                          const DistillSettings& s, const DistillResult& r) {
    std::string names;
    for (const Profile& p : profiles) names += (names.empty() ? "" : ", ") + p.name;
    std::string rounds;
    for (const DistillRound& d : r.rounds) rounds += " " + percent(d.success);
    std::string words = "Distilled from the policy \"" + policy.name +
                        "\" by samuel distill: at most " + std::to_string(s.tree.rules) +
                        " rules, grown on the attribute grid from the states of " +
                        std::to_string(r.rounds.size()) + " rounds of " +
                        std::to_string(s.roundTrials) + " rollouts (DAgger) under " + names +
                        ", seed " + std::to_string(s.seed) + ", " + std::to_string(r.episodes) +
                        " episodes in all. Success per round (the first is the policy):" + rounds +
                        ". Round " + std::to_string(r.chosenRound) + "'s set";
    if (r.validation < 0)
        words += ", not validated: cancelled before the end.";
    else
        words += ": " + percent(r.validation) + " on " + std::to_string(s.validationTrials) +
                 " validation layouts; " + polishNote(r) + "." +
                 (r.cancelled ? " Cancelled before the end." : "");
    words +=
        " Before each rule: the share of the states this set visits on the validation "
        "layouts where it sets its action, the policy's mean value there, and how often the policy "
        "is within one grid step of the rule.";
    return commentLines(words);
}

std::string annotateRules(const RuleSet& rs, const std::vector<LabelledState>& states,
                          const std::string& header, const AttributeTable& table) {
    std::vector<long> share(rs.rules.size()), agree(rs.rules.size());
    std::vector<double> taughtSum(rs.rules.size());
    for (const LabelledState& st : states)
        for (std::size_t a = 0; a < kActCount; ++a)
            for (std::size_t k = 0; k < rs.rules.size(); ++k) {
                const Rule& r = rs.rules[k];
                if (!r.sets[a] || !matchesAll(r, st.sensors)) continue;
                const auto act = static_cast<Act>(a);
                const double taught = act == Act::Speed ? st.label.speed : st.label.turn;
                ++share[k];
                taughtSum[k] += taught;
                agree[k] += std::fabs(taught - r.value[a]) <= table[act].step ? 1 : 0;
                break;  // the first that matches: in a distilled set, the only one
            }
    RuleSet head{rs.name, rs.origin, {}};
    std::string out = printRuleSet(head, table) + header + "\n";
    const double n = states.empty() ? 1.0 : double(states.size());
    for (std::size_t k = 0; k < rs.rules.size(); ++k) {
        const Act act = rs.rules[k].setsAction(Act::Speed) ? Act::Speed : Act::Turn;
        out += "# " + percent(double(share[k]) / n) + " of the states";
        if (share[k])
            out += "; the policy's " + std::string(table[act].name) +
                   " there: " + number(taughtSum[k] / double(share[k])) +
                   " on average, within one step " + percent(double(agree[k]) / double(share[k]));
        out += "\n";
        out += printRule(rs.rules[k], table, false) + "\n";
    }
    return out;
}

}  // namespace samuel::core
