// What the room view shows: the Watch box's choices, their labels and the --watch syntax.
#include "app/studio/player/watch_target.h"

#include "core/sim/baselines.h"

namespace samuel::app {

const std::vector<WatchTarget::Choice>& WatchTarget::choices() {
    // Built by calls, not a braced list: GCC 12 at -O3 warns (falsely) that a braced list's
    // strings may be used uninitialised.
    static const std::vector<Choice> table = [] {
        std::vector<Choice> t;
        auto add = [&t](Kind kind, const char* baseline, const char* label) {
            WatchTarget w;
            w.kind = kind;
            w.baseline = baseline;
            t.push_back({w, label});
        };
        add(Kind::Champion, "", "Champion");
        add(Kind::Best, "", "Best of last generation");
        add(Kind::Selected, "", "Selected in population");
        add(Kind::Baseline, "gap", "Baseline: gap seeker (whole ring)");
        add(Kind::Baseline, "side-aware", "Baseline: side-aware");
        return t;
    }();
    return table;
}

std::optional<WatchTarget> WatchTarget::parse(const QString& text) {
    if (text.startsWith("baseline:")) {
        const std::string name = text.mid(9).toStdString();
        if (!core::makeBaseline(name)) return std::nullopt;
        return WatchTarget{Kind::Baseline, name};
    }
    for (const Choice& c : choices())
        if (c.target.kind != Kind::Baseline && c.target.id() == text) return c.target;
    return std::nullopt;
}

QString WatchTarget::id() const {
    switch (kind) {
        case Kind::Champion:
            return "champion";
        case Kind::Best:
            return "best";
        case Kind::Selected:
            return "selected";
        case Kind::Baseline:
            return "baseline:" + QString::fromStdString(baseline);
    }
    return {};
}

int WatchTarget::choiceIndex() const {
    const auto& all = choices();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].target == *this) return int(i);
    return -1;
}

}  // namespace samuel::app
