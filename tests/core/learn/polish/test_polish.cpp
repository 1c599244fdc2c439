// Polish: genes linked when equal or mirrored (and not with --unlink), the text keeps comments and
// rule order, the same seed gives the same result for 1 and 2 threads, and a budget too small to
// improve returns the input text unchanged.
#include <QtTest>

#include "core/learn/polish/polish.h"
#include "core/learn/polish/polish_genes.h"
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
        const NumberGenes linked(kText, GeneLinking::Equal);
        // forward_ir 8 (x2), speed 0, speed 5, forward_sonar 24 (x3), bearing -10 (x2), 10 (x2),
        // 40, -40, turn 0, 20, -20.
        QCOMPARE(int(linked.genes().size()), 11);
        QCOMPARE(int(linked.numberSlots().size()), 16);
        const NumberGenes apart(kText, GeneLinking::None);
        QCOMPARE(int(apart.genes().size()), 16);
        // The start point writes the input back exactly.
        QCOMPARE(linked.textOf(linked.start()), kText);
    }
    void linksMirrorImages() {
        const std::string text =
            "ruleset \"m\"\n"
            "IF left_ir < 6 THEN turn = -20\n"
            "IF right_ir < 6 THEN turn = 20\n"
            "IF left_sonar < 18 AND bearing in [-30, -10] THEN turn = -5\n"
            "IF right_sonar < 18 AND bearing in [10, 30] THEN turn = 5\n"
            "IF bearing in [-10, 10] THEN turn = 0 AND speed = 5\n"
            "IF bearing >= 0 AND forward_ir < 9 THEN turn = 40\n"
            "IF bearing < 0 AND forward_ir < 9 THEN turn = -40\n";
        // Equal: left_ir 6, right_ir 6, turn -20, 20, left/right_sonar 18, bearing -30, -10, 10,
        // 30, turn -5, 5, 0, speed 5, bearing 0, forward_ir 9, turn 40, -40. Mirror: side_ir 6,
        // turn 20, side_sonar 18, bearing 10, 30, turn 5, speed 5, forward_ir 9, turn 40; bearing
        // 0 and turn 0 are their own mirror images and stay.
        QCOMPARE(int(NumberGenes(text, GeneLinking::Equal).genes().size()), 18);
        const NumberGenes m(text, GeneLinking::Mirror);
        QCOMPARE(int(m.genes().size()), 9);
        QCOMPARE(m.textOf(m.start()), text);
        std::vector<double> x = m.start();
        for (double& v : x) v += v >= 0 ? 1 : -1;  // every gene's magnitude a step up
        // Mirrored pairs stay mirrored, the zeros stay, intervals stay ordered, and speed stays
        // in its range.
        QCOMPARE(m.textOf(x),
                 std::string("ruleset \"m\"\n"
                             "IF left_ir < 7 THEN turn = -25\n"
                             "IF right_ir < 7 THEN turn = 25\n"
                             "IF left_sonar < 24 AND bearing in [-40, -20] THEN turn = -10\n"
                             "IF right_sonar < 24 AND bearing in [20, 40] THEN turn = 10\n"
                             "IF bearing in [-20, 20] THEN turn = 0 AND speed = 5\n"
                             "IF bearing >= 0 AND forward_ir < 10 THEN turn = 40\n"
                             "IF bearing < 0 AND forward_ir < 10 THEN turn = -40\n"));
        // A gene that crosses zero: bearing -10 (as first written) to +10. The pairs swap back
        // into order and stay each other's mirror images.
        const std::vector<double> s0 = m.start();
        std::vector<double> y = s0;
        for (std::size_t g = 0; g < y.size(); ++g)
            if (m.genes()[g].info.name == "bearing" && m.genes()[g].value == -10) y[g] = 1;
        QCOMPARE(m.textOf(y),
                 std::string("ruleset \"m\"\n"
                             "IF left_ir < 6 THEN turn = -20\n"
                             "IF right_ir < 6 THEN turn = 20\n"
                             "IF left_sonar < 18 AND bearing in [-30, 10] THEN turn = -5\n"
                             "IF right_sonar < 18 AND bearing in [-10, 30] THEN turn = 5\n"
                             "IF bearing in [-10, 10] THEN turn = 0 AND speed = 5\n"
                             "IF bearing >= 0 AND forward_ir < 9 THEN turn = 40\n"
                             "IF bearing < 0 AND forward_ir < 9 THEN turn = -40\n"));
    }
    void aWrappingBearingIntervalStaysWrapping() {
        const std::string text = "IF bearing in [150, -150] THEN turn = 40\n";
        for (GeneLinking l : {GeneLinking::Equal, GeneLinking::Mirror, GeneLinking::None}) {
            const NumberGenes g(text, l);
            QCOMPARE(g.textOf(g.start()), text);
        }
        const NumberGenes g(text, GeneLinking::Equal);  // genes: bearing 150, -150, turn 40
        QCOMPARE(int(g.genes().size()), 3);
        QCOMPARE(g.textOf({16, -14, 8}), std::string("IF bearing in [160, -140] THEN turn = 40\n"));
        // Moved past each other, the bounds swap so that the interval still wraps.
        QCOMPARE(g.textOf({-17, -15, 8}),
                 std::string("IF bearing in [-150, -170] THEN turn = 40\n"));
        // An interval that does not wrap never comes to wrap.
        const NumberGenes n("IF bearing in [-20, 20] THEN turn = 0\n", GeneLinking::Equal);
        QCOMPARE(n.textOf({3, -3, 0}), std::string("IF bearing in [-30, 30] THEN turn = 0\n"));
    }
    void keepsCommentsAndOrder() {
        const NumberGenes g(kText, GeneLinking::Equal);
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
