// Rule operators on worked cases on the step grid.
#include <QtTest>

#include "core/learn/ga/operators.h"
#include "core/learn/ga/population.h"
#include "core/rules/rule_text.h"

using namespace samuel::core;

namespace {
// A table where forward_sonar spans 0..2000 in steps of 100, as in the guide's examples.
AttributeTable wideTable() {
    AttributeTable t;
    t.attrs[0] = {"forward_sonar", "in", 0, 2000, 100, false};
    return t;
}
Rule oneCondition(double lo, double hi, Attr a = Attr::ForwardSonar) {
    Rule r;
    r.setCondition({a, lo, hi});
    r.sets[1] = true;
    r.value[1] = 20;
    return r;
}
SensorState reading(double v, Attr a = Attr::ForwardSonar) {
    SensorState s{};
    s.fill(0);
    s[size_t(a)] = v;
    return s;
}
}  // namespace

class TestOperators : public QObject {
    Q_OBJECT
private slots:
    void specializeHalfwayTowardTheReading() {
        const AttributeTable t = wideTable();
        Rng rng(1);
        const auto r = specializeRule(oneCondition(100, 1500), reading(500), t, rng);
        QVERIFY(r);
        QCOMPARE(r->conditions[0].lo, 300.0);
        QCOMPARE(r->conditions[0].hi, 1000.0);
        QCOMPARE(QString::fromStdString(r->op), QString("specialize"));
    }

    void specializeAllAttributesNarrowsOpenOnes() {
        // The guide's full-rule example in our attributes: an open attribute is narrowed
        // halfway toward the reading like a constrained one (turn [-180, 180] with reading 0
        // becomes [-90, 90]; here bearing, range 0..480 with reading 100 becomes [48, 300]).
        const AttributeTable t = wideTable();
        Rng rng(1);
        SensorState x = reading(500);
        x[size_t(Attr::Bearing)] = 0;
        x[size_t(Attr::Range)] = 100;
        const auto r = specializeRule(oneCondition(100, 1500), x, t, rng, true);
        QVERIFY(r);
        QCOMPARE(int(r->conditions.size()), int(kAttrCount));
        const Condition* f = r->find(Attr::ForwardSonar);
        QVERIFY(f);
        QCOMPARE(f->lo, 300.0);
        QCOMPARE(f->hi, 1000.0);
        const Condition* b = r->find(Attr::Bearing);
        QVERIFY(b);
        QCOMPARE(b->lo, -90.0);
        QCOMPARE(b->hi, 90.0);
        const Condition* g = r->find(Attr::Range);
        QVERIFY(g);
        QCOMPARE(g->lo, 48.0);
        QCOMPARE(g->hi, 300.0);
        // Without the option only the rule's own condition changes.
        Rng rng2(1);
        const auto plain = specializeRule(oneCondition(100, 1500), x, t, rng2);
        QVERIFY(plain);
        QCOMPARE(int(plain->conditions.size()), 1);
    }

    void creepMovesOneStep() {
        const AttributeTable t = wideTable();
        int widened = 0, narrowed = 0;
        for (std::uint64_t s = 0; s < 200; ++s) {
            Rng rng(s);
            Rule parent = oneCondition(300, 1000);
            parent.sets[1] = false;  // only the two bounds can move
            parent.sets[0] = true;
            parent.value[0] = 5;
            const auto r = creepRule(parent, t, rng);
            if (!r) continue;
            const Condition& c = r->conditions[0];
            if (r->value[0] != 5) {
                QCOMPARE(std::fabs(r->value[0] - 5), 1.0);
                continue;
            }
            const double dlo = c.lo - 300, dhi = c.hi - 1000;
            QVERIFY((std::fabs(dlo) == 100 && dhi == 0) || (dlo == 0 && std::fabs(dhi) == 100));
            if (dlo < 0 || dhi > 0)
                ++widened;
            else
                ++narrowed;
        }
        QVERIFY(widened > 40 && narrowed > 40);
    }

    void mergeGivesTheHull() {
        const AttributeTable t = wideTable();
        Rule a = oneCondition(100, 500);
        a.setCondition({Attr::Time, 4, 20});
        Rule b = oneCondition(300, 900);
        b.setCondition({Attr::Time, 12, 40});
        const auto m = mergeRules(a, b, t);
        QVERIFY(m);
        QCOMPARE(m->find(Attr::ForwardSonar)->lo, 100.0);
        QCOMPARE(m->find(Attr::ForwardSonar)->hi, 900.0);
        QCOMPARE(m->find(Attr::Time)->lo, 4.0);
        QCOMPARE(m->find(Attr::Time)->hi, 40.0);
        Rule other = b;
        other.value[1] = -20;  // different action: no merge
        QVERIFY(!mergeRules(a, other, t));
    }

    void coverMovesTheViolatedBoundToTheReading() {
        const AttributeTable t = wideTable();
        const auto r = coverRule(oneCondition(700, 1500), reading(500), t);
        QVERIFY(r);
        QCOMPARE(r->conditions[0].lo, 500.0);
        QCOMPARE(r->conditions[0].hi, 1500.0);
        // Off-grid reading: the bound moves outward to the grid so the reading matches.
        const auto g = coverRule(oneCondition(700, 1500), reading(1730), t);
        QCOMPARE(g->conditions[0].hi, 1800.0);
        QVERIFY(g->conditions[0].matches(1730));
        // Cyclic: bearing [10, 40] covering -170 moves the nearer bound around the circle.
        const auto c = coverRule(oneCondition(10, 40, Attr::Bearing), reading(170, Attr::Bearing),
                                 defaultAttributes());
        QVERIFY(c->conditions[0].matches(170));
    }

    void generalizeWidensAroundTheReading() {
        const AttributeTable t = wideTable();
        // The guide's example: range 0-2000, [800, 1400], reading 1000, level 1 -> [500, 1500].
        const auto r = generalizeRule(oneCondition(800, 1400), reading(1000), t, 1.0);
        QVERIFY(r);
        QCOMPARE(r->conditions[0].lo, 500.0);
        QCOMPARE(r->conditions[0].hi, 1500.0);
        // A small level still widens by at least one grid step.
        const auto small = generalizeRule(oneCondition(800, 1400), reading(1350), t, 0.1);
        QVERIFY(small);
        QCOMPARE(small->conditions[0].hi, 1500.0);
        // Widening to the whole range drops the condition.
        const auto all = generalizeRule(oneCondition(100, 1900), reading(1000), t, 4.0);
        QVERIFY(all->conditions.empty());
    }

    void operatorsNeverWriteEmptyConditions() {
        // `forward_sonar < 6` narrowed by creep must not become the unparsable [0, 0).
        Rng rng(11);
        Rule r;
        r.setCondition({Attr::ForwardSonar, 0, 6, false, true});
        r.sets[1] = true;
        for (int i = 0; i < 200; ++i) {
            auto c = creepRule(r, defaultAttributes(), rng);
            if (!c) continue;
            for (const auto& cond : c->conditions)
                QVERIFY(!(cond.lo == cond.hi && (cond.loOpen || cond.hiOpen)));
        }
    }

    void mutateStaysLegal() {
        const AttributeTable& t = defaultAttributes();
        Rng rng(5);
        for (int i = 0; i < 500; ++i) {
            Rule r = oneCondition(30, 90);
            const auto m = mutateRule(r, t, rng);
            if (!m) continue;
            for (const auto& c : m->conditions) {
                QVERIFY(c.lo <= c.hi);
                QCOMPARE(t.snap(c.attr, c.lo), c.lo);
                QCOMPARE(t.snap(c.attr, c.hi), c.hi);
            }
            QCOMPARE(t.snap(Act::Turn, m->value[1]), m->value[1]);
        }
    }

    void mutateAllAttributesAddsOneSidedConditions() {
        const AttributeTable& t = defaultAttributes();
        Rng rng(7);
        int added = 0;
        for (int i = 0; i < 400; ++i) {
            const Rule r = oneCondition(30, 90);
            const auto m = mutateRule(r, t, rng, true);
            if (!m) continue;
            QVERIFY(!m->sameBehaviour(r));
            if (m->conditions.size() == 2) {
                ++added;
                const Condition& c = m->conditions[0].attr == Attr::ForwardSonar ? m->conditions[1]
                                                                                 : m->conditions[0];
                const AttributeInfo& info = t[c.attr];
                // One end stays at the range's end: the new condition is one-sided.
                QVERIFY(c.lo == info.min || c.hi == info.max);
                QVERIFY(!c.isFull(t));
            }
        }
        // 12 open attributes give 24 of the 27 genes: most mutations add a condition.
        QVERIFY2(added > 250, qPrintable(QString::number(added)));
        Rng plain(7);
        for (int i = 0; i < 100; ++i) {
            const auto m = mutateRule(oneCondition(30, 90), t, plain);
            if (m) QVERIFY(m->conditions.size() <= 1);
        }
    }

    void shiftMovesASharedValueEverywhere() {
        ParseResult p = parseRuleSet(
            "IF forward_sonar < 24 THEN turn = 40\n"
            "IF forward_sonar >= 24 AND bearing > 10 THEN turn = 40\n"
            "IF forward_sonar in [24, 60] THEN speed = 3\n"
            "IF left_sonar < 24 THEN turn = -40\n");
        QVERIFY(p.ok());
        const AttributeTable& t = defaultAttributes();
        int thresholds = 0, turns = 0;
        for (std::uint64_t seed = 0; seed < 200; ++seed) {
            RuleSet rs = p.ruleSet;
            Rng rng(seed);
            if (!shiftValue(rs, t, rng)) continue;
            const Condition* a = rs.rules[0].find(Attr::ForwardSonar);
            const Condition* b = rs.rules[1].find(Attr::ForwardSonar);
            const Condition* c = rs.rules[2].find(Attr::ForwardSonar);
            if (a->hi != 24) {
                // The 24 in threshold moved one step in all three rules, and only there.
                ++thresholds;
                QVERIFY(a->hi == 18 || a->hi == 30);
                QCOMPARE(b->lo, a->hi);
                QCOMPARE(c->lo, a->hi);
                QCOMPARE(rs.rules[3].find(Attr::LeftSonar)->hi, 24.0);
            }
            if (rs.rules[0].value[1] != 40) {
                // turn = 40 can only move down, in both rules that hold it.
                ++turns;
                QCOMPARE(rs.rules[0].value[1], 35.0);
                QCOMPARE(rs.rules[1].value[1], 35.0);
                QCOMPARE(rs.rules[3].value[1], -40.0);
            }
        }
        QVERIFY(thresholds > 10);
        QVERIFY(turns > 5);
    }

    void avoidChangesAnAction() {
        Rng rng(3);
        const Rule r = oneCondition(30, 90);
        const auto a = avoidRule(r, defaultAttributes(), rng);
        QVERIFY(a);
        QVERIFY(a->value[1] != r.value[1]);
        QCOMPARE(a->conditions, r.conditions);
    }

    void crossoverPairsOneGeneVariants() {
        // Parent a holds r (bearing rule) and s; parent b holds r' (r with another turn) and s.
        // Paired, every child gets exactly one of r / r' and one s, whatever the coin flips.
        Member a, b;
        Rule r = oneCondition(100, 500), s = oneCondition(600, 900, Attr::Bearing);
        Rule rv = r;
        rv.value[1] = 30;
        a.rules.rules = {r, s};
        b.rules.rules = {rv, s};
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            Rng rng(seed);
            RuleSet ca, cb;
            crossover(a, b, ca, cb, rng, true, true);
            QCOMPARE(ca.rules.size(), std::size_t(2));
            QCOMPARE(cb.rules.size(), std::size_t(2));
        }
    }
    void fixedRulesAreNeverDeleted() {
        // Weak, inactive, subsumed and over the cap: only the ordinary rules go.
        const AttributeTable t = wideTable();
        GaSettings ga;
        ga.maxRules = 2;
        ga.deleteTrigger = 0;
        RuleSet rs;
        for (Fixed f :
             {Fixed::Kept, Fixed::None, Fixed::Frozen, Fixed::None, Fixed::Default, Fixed::None}) {
            Rule r = oneCondition(200, 500);
            r.value[1] = 5.0 * static_cast<double>(rs.rules.size());
            r.stats[1].strength = 0.01;
            r.activity = 0;
            r.fixed = f;
            rs.rules.push_back(r);
        }
        Rule general = oneCondition(0, 1000);
        general.stats[1].strength = 0.9;
        rs.rules.push_back(general);
        Rng rng(3);
        QCOMPARE(deleteRules(rs, ga, t, 50, rng), 4);
        QCOMPARE(rs.rules.size(), std::size_t(3));
        for (const Rule& r : rs.rules) QVERIFY(r.fixed != Fixed::None);
        // A fixed rule's offspring is an ordinary rule.
        Member m;
        m.rules.rules = {oneCondition(200, 500)};
        m.rules.rules[0].fixed = Fixed::Default;
        ga.mutateRate = 1;
        ga.creepRate = ga.specializeRate = ga.generalizeRate = ga.coverRate = ga.avoidRate =
            ga.mergeRate = 0;
        applyOperators(m, ga, t, 1, 3, rng);
        QVERIFY(m.rules.rules.size() > 1);
        QCOMPARE(m.rules.rules[0].fixed, Fixed::Default);
        for (std::size_t i = 1; i < m.rules.rules.size(); ++i)
            QCOMPARE(m.rules.rules[i].fixed, Fixed::None);
    }

    void subsumption() {
        const AttributeTable t = wideTable();
        QVERIFY(subsumes(oneCondition(0, 1000), oneCondition(200, 500), t));
        QVERIFY(!subsumes(oneCondition(200, 500), oneCondition(0, 1000), t));
        Rule noCond;
        noCond.sets[1] = true;
        noCond.value[1] = 20;
        QVERIFY(subsumes(noCond, oneCondition(200, 500), t));
    }
};

QTEST_APPLESS_MAIN(TestOperators)
#include "test_operators.moc"
