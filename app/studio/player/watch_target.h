#pragma once
/// What the room view shows: a type instead of strings such as "baseline:gap", with the Watch
/// box's fixed choices and their labels in one table.

#include <QString>
#include <optional>
#include <string>
#include <vector>

namespace samuel::app {

/// One thing to watch in the room view.
struct WatchTarget {
    enum class Kind { Champion, Best, Selected, Baseline };
    Kind kind = Kind::Champion;
    std::string baseline;  ///< the core::makeBaseline name, for Kind::Baseline

    /// The Watch box's fixed choices, in order, with their labels.
    struct Choice;
    static const std::vector<Choice>& choices();
    /// Parses the `--watch` text: champion, best, selected or baseline:NAME (a known baseline).
    static std::optional<WatchTarget> parse(const QString& text);
    /// The text parse() reads.
    QString id() const;
    /// Its index among choices(), or -1.
    int choiceIndex() const;
    bool operator==(const WatchTarget&) const = default;
};

/// A choice of the Watch box.
struct WatchTarget::Choice {
    WatchTarget target;
    QString label;
};

}  // namespace samuel::app
