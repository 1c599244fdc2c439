// Polish: genes linked when equal (and not with --unlink), the text keeps comments and rule
// order, the same seed gives the same result for 1 and 2 threads, and a budget too small to
// improve returns the input text unchanged.
#include <QtTest>

#include "core/learn/polish.h"
#include "core/learn/polish_genes.h"
#include "core/rules/rule_text.h"

using namespace samuel::core;

namespace {

const std::string kText =
    "ruleset \"t\"\n"
    "# stop close\n"
    "IF forward_ir < 8 THEN speed = 0  # trailing comment\n"
    "FIXED IF forward_ir >= 8 THEN speed = 5\n"
    "IF forward_sonar < 24 AND bearing in [-10, 10] THEN turn = 0\n"
    "IF forward_sonar >= 24 AND bearing in [10, 40] THEN turn = 20\n"
    "IF forward_sonar >= 24 AND bearing in [-40, -10] THEN turn = -20\n";

Experiment tiny() {
    Experiment e;
    e.name = "polish-test";
    return e;
}

PolishSettings small(long long episodes) {
    PolishSettings s;
    s.episodes = episodes;
    s.population = 6;
    s.trialsPerCandidate = 4;
    s.finalTrials = 20;
    s.seed = 5;
    return s;
}

}  // namespace

class TestPolish : public QObject {
    Q_OBJECT
private slots:
    void linksEqualNumbers() {
        const NumberGenes linked(kText, false);
        // forward_ir 8 (x2), speed 0, speed 5, forward_sonar 24 (x3), bearing -10 (x2), 10 (x2),
        // 40, -40, turn 0, 20, -20.
        QCOMPARE(int(linked.genes().size()), 11);
        QCOMPARE(int(linked.numberSlots().size()), 16);
        const NumberGenes apart(kText, true);
        QCOMPARE(int(apart.genes().size()), 16);
        // The start point writes the input back exactly.
        QCOMPARE(linked.textOf(linked.start()), kText);
    }
    void keepsCommentsAndOrder() {
        const NumberGenes g(kText, false);
        std::vector<double> x = g.start();
        for (double& v : x) v += 1.3;  // every number moves
        const std::string moved = g.textOf(x);
        QVERIFY(moved != kText);
        QVERIFY(moved.find("# stop close\n") != std::string::npos);
        QVERIFY(moved.find("# trailing comment") != std::string::npos);
        QVERIFY(moved.find("FIXED IF forward_ir >= 9") != std::string::npos);
        const ParseResult p = parseRuleSet(moved);
        QVERIFY(p.ok());
        QCOMPARE(int(p.ruleSet.rules.size()), 5);
        QCOMPARE(p.ruleSet.rules[1].fixed, Fixed::Kept);
        for (const Rule& r : p.ruleSet.rules)  // intervals stay ordered, never wrap
            for (const Condition& c : r.conditions) QVERIFY(c.lo <= c.hi);
    }
    void sameForAnyThreadCount() {
        const PolishResult one = polishRuleText(kText, tiny(), small(240), 1);
        const PolishResult two = polishRuleText(kText, tiny(), small(240), 2);
        QCOMPARE(one.iterations, 10);
        QCOMPARE(one.searched, two.searched);
        QCOMPARE(one.text, two.text);
        QCOMPARE(one.searchedFresh.successes, two.searchedFresh.successes);
    }
    void neverWorseThanTheInput() {
        // No iteration fits the budget: the input comes back unchanged.
        const PolishResult none = polishRuleText(kText, tiny(), small(10), 1);
        QCOMPARE(none.iterations, 0);
        QVERIFY(!none.improved);
        QCOMPARE(none.text, kText);
        // Whatever the search found, the result does not lose to the input on the fresh trials.
        const PolishResult r = polishRuleText(kText, tiny(), small(240), 2);
        if (r.improved)
            QVERIFY(r.searchedFresh.successes > r.inputFresh.successes);
        else
            QCOMPARE(r.text, kText);
    }
};

QTEST_APPLESS_MAIN(TestPolish)
#include "test_polish.moc"
