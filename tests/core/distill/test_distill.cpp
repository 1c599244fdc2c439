// Distilling a policy (issue #38): trees on the grid that run as fitted, the budget, merged
// neighbours, the annotated text, every episode counted, the same file for any thread count.
#include <QtTest>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "core/distill/distill.h"
#include "core/learn/ga/interpreter.h"
#include "core/learn/run/experiment.h"
#include "core/random.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"

using namespace samuel::core;

namespace {
SensorState randomState(Rng& rng) {
    const AttributeTable& t = defaultAttributes();
    SensorState s{};
    for (std::size_t a = 0; a < kAttrCount; ++a) s[a] = rng.uniform(t.attrs[a].min, t.attrs[a].max);
    return s;
}

std::vector<LabelledState> labelled(int n, Action (*label)(const SensorState&)) {
    Rng rng(7);
    std::vector<LabelledState> out;
    for (int i = 0; i < n; ++i) {
        const SensorState s = randomState(rng);
        out.push_back({s, label(s), 1.0});
    }
    return out;
}

Action twoSplits(const SensorState& s) {
    return {s[std::size_t(Attr::ForwardSonar)] < 30 ? 0.0 : 5.0,
            s[std::size_t(Attr::Bearing)] < 0 ? -40.0 : 40.0};
}

Action wavy(const SensorState& s) {
    const double b = s[std::size_t(Attr::Bearing)], f = s[std::size_t(Attr::ForwardSonar)];
    return {f / 48.0, 40 * std::sin(b / 40.0) * (f < 60 ? -1 : 1)};
}

// The rules, run by the interpreter on state s.
Action interpreted(const RuleSet& rs, const SensorState& s) {
    Interpreter in(rs);
    in.beginEpisode(1);
    return in.decide(s, Action{}).action;
}

int matching(const RuleSet& rs, const SensorState& s, Act a) {
    int n = 0;
    for (const Rule& r : rs.rules) {
        bool all = r.setsAction(a);
        for (const Condition& c : r.conditions) all = all && c.matches(s[std::size_t(c.attr)]);
        n += all ? 1 : 0;
    }
    return n;
}

DistillSettings small() {
    DistillSettings s;
    s.tree.rules = 16;
    s.rounds = 3;
    s.roundTrials = 24;
    s.validationTrials = 24;
    s.finalists = 2;
    s.episodes = 3 * 24 + 3 * 24 + 2 * 24 + 2400;  // rounds, validation, polish's comparison, 2400
    s.tree.minWeight = 10;
    s.seed = 5;
    return s;
}

Experiment paper() {
    return loadExperiment(resourcePath("experiments/paper.experiment.json"));
}
MlpPolicy policy() {
    return loadPolicy(resourcePath("policies/reference-virtual.policy.json"));
}
}  // namespace

class TestDistill : public QObject {
    Q_OBJECT
private slots:
    void whatWasFittedIsWhatRuns() {
        const RuleSet rs = rulesOf(growRules(labelled(2000, twoSplits), {4, 5, 1}));
        QCOMPARE(rs.rules.size(), std::size_t(4));
        Rng rng(11);
        for (int i = 0; i < 500; ++i) {
            const SensorState s = randomState(rng);
            QCOMPARE(interpreted(rs, s), twoSplits(s));
        }
    }

    void everyStateMatchesOneRulePerActionWithinTheBudget() {
        for (int budget : {2, 7, 30}) {
            const std::vector<GrownRule> grown = growRules(labelled(3000, wavy), {budget, 5, 1});
            QVERIFY(int(grown.size()) <= budget);
            QVERIFY(int(grown.size()) >= std::min(budget, 20));  // the budget is used
            const RuleSet rs = rulesOf(grown);
            Rng rng(3);
            for (int i = 0; i < 300; ++i) {
                const SensorState s = randomState(rng);
                QCOMPARE(matching(rs, s, Act::Speed), 1);
                QCOMPARE(matching(rs, s, Act::Turn), 1);
            }
        }
        // Two rules: one per action, without conditions, at the labels' means on the grid.
        const RuleSet two = rulesOf(growRules(labelled(1000, twoSplits), {2, 5, 1}));
        QCOMPARE(two.rules.size(), std::size_t(2));
        QVERIFY(two.rules[0].conditions.empty() && two.rules[0].setsAction(Act::Speed));
    }

    void noTwoNeighboursOfOneValueAreLeftApart() {
        const std::vector<GrownRule> g = growRules(labelled(4000, wavy), {60, 5, 1});
        for (std::size_t i = 0; i < g.size(); ++i)
            for (std::size_t j = i + 1; j < g.size(); ++j) {
                if (g[i].sets != g[j].sets || g[i].value != g[j].value) continue;
                int differ = 0, touching = 0;
                for (std::size_t k = 0; k < kAttrCount; ++k) {
                    if (g[i].box.lo[k] == g[j].box.lo[k] && g[i].box.hi[k] == g[j].box.hi[k])
                        continue;
                    ++differ;
                    touching +=
                        g[i].box.hi[k] == g[j].box.lo[k] || g[j].box.hi[k] == g[i].box.lo[k];
                }
                QVERIFY2(!(differ == 1 && touching == 1), "two mergeable neighbours were left");
            }
    }

    void theSameSeedGivesTheSameFileForAnyThreadCount() {
        const DistillResult one =
            distillPolicy(policy(), paper(), {loadProfile("paper")}, small(), 1);
        const DistillResult two =
            distillPolicy(policy(), paper(), {loadProfile("paper")}, small(), 2);
        QCOMPARE(one.text, two.text);
        DistillSettings other = small();
        other.seed = 6;
        QVERIFY(distillPolicy(policy(), paper(), {loadProfile("paper")}, other, 2).text !=
                one.text);
    }

    void theTextIsAnnotatedAndEveryEpisodeCounted() {
        const DistillSettings s = small();
        const DistillResult r = distillPolicy(policy(), paper(), {loadProfile("paper")}, s, 2);
        QVERIFY(r.episodes <= s.episodes);
        // Rounds, finalists, the final pass, and polish's training and comparison.
        QVERIFY(r.episodes > 3 * 24 + 3 * 24 + 2 * 24);
        QCOMPARE(int(r.rounds.size()), s.rounds);
        QCOMPARE(r.rounds.front().rules, 0);  // the first round is the policy's
        const ParseResult p = parseRuleSet(r.text);
        QVERIFY(p.ok());
        QCOMPARE(p.ruleSet.rules.size(), r.rules.rules.size());
        QVERIFY(int(r.rules.rules.size()) <= s.tree.rules);
        QCOMPARE(r.rules.name, std::string("distilled-") + policy().name);
        QCOMPARE(int(QString::fromStdString(r.text).count("% of the states")),
                 int(r.rules.rules.size()));
        QVERIFY(r.text.find("by samuel distill") != std::string::npos);
    }

    void badSettingsAndCancellingSayWhat() {
        DistillSettings s = small();
        s.episodes = 100;
        try {
            distillPolicy(policy(), paper(), {loadProfile("paper")}, s);
            QFAIL("too small a budget was accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(std::string(e.what()).find("needed") != std::string::npos, e.what());
        }
        std::atomic<bool> cancel{true};
        QVERIFY_THROWS_EXCEPTION(
            std::runtime_error,
            distillPolicy(policy(), paper(), {loadProfile("paper")}, small(), 2, &cancel));
        // Cancelled after its first round: the set so far, said to be cut short.
        cancel = false;
        const DistillResult r =
            distillPolicy(policy(), paper(), {loadProfile("paper")}, small(), 2, &cancel,
                          [&](const DistillRound& d) { cancel = d.round >= 1 || cancel; });
        QVERIFY(r.cancelled);
        QVERIFY(parseRuleSet(r.text).ok());
        // The header's words, unwrapped from its comment lines.
        const QString header = QString::fromStdString(r.text).replace("\n# ", " ");
        QVERIFY(header.contains("not validated: cancelled before the end"));
        QVERIFY(r.validation < 0);  // never measured, never shown as 0 %
    }
};

QTEST_APPLESS_MAIN(TestDistill)
#include "test_distill.moc"
