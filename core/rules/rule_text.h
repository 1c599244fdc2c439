#pragma once
/// The text format of rule sets (spec §5): parse with positioned diagnostics, print so that
/// parsing again gives the same rule set, statistics included.
///
///   ruleset "cautious"               # optional name
///   IF front_sonar < 30 AND bearing > 10 THEN turn = 20
///   IF range in [0, 120] AND bearing in [-20, 20] THEN speed = 5 AND turn = 0
///      WITH speed(mu=0.6, var=0.01, strength=0.59) matches=3 fires=2 activity=0.4 born=2
///      op="creep"

#include <string>
#include <string_view>
#include <vector>

#include "core/rules/attributes.h"
#include "core/rules/rule_set.h"

namespace samuel::core {

/// One problem found in a text, 1-based line and column.
struct Diagnostic {
    int line = 0;
    int column = 0;
    std::string message;
    bool warning = false;
    /// "file:line:column: message" (warnings say "warning: ").
    std::string format(std::string_view file) const;
};

/// Where a parsed rule stands in its text: byte offsets [begin, end) from its IF to its last
/// token (statistics included), and the 1-based line of its IF.
struct RuleSpan {
    std::size_t begin = 0;
    std::size_t end = 0;
    int line = 0;
    bool operator==(const RuleSpan&) const = default;
};

/// A parsed rule set with everything the parser had to say about it.
struct ParseResult {
    RuleSet ruleSet;
    std::vector<RuleSpan> spans;          ///< one per rule of ruleSet, in order
    std::vector<Diagnostic> diagnostics;  ///< errors and warnings in text order
    /// True when no diagnostic is an error.
    bool ok() const;
    /// Number of errors.
    int errorCount() const;
};

/// Parses rule-set text. Never throws on bad input; every error is a diagnostic and one bad
/// rule does not hide the errors after it.
ParseResult parseRuleSet(std::string_view text, const AttributeTable& table = defaultAttributes());

/// Reads and parses a file; an unreadable file is one error at 0:0.
ParseResult parseRuleFile(const std::string& path,
                          const AttributeTable& table = defaultAttributes());

/// Prints a rule set in the text format; statistics are written when they differ from a
/// fresh rule's.
std::string printRuleSet(const RuleSet& rs, const AttributeTable& table = defaultAttributes());

/// Prints one rule on one line (without statistics when withStats is false).
std::string printRule(const Rule& r, const AttributeTable& table = defaultAttributes(),
                      bool withStats = true);

/// Prints one condition as the rules write it ("forward_sonar < 24", "bearing in [-10, 10]").
std::string printCondition(const Condition& c, const AttributeTable& table = defaultAttributes());
/// Shortest text that reads back as exactly v.
std::string formatNumber(double v);

/// Loads a rule file or throws std::runtime_error with every error as file:line:column.
RuleSet loadRuleSet(const std::string& path, const AttributeTable& table = defaultAttributes());

}  // namespace samuel::core
