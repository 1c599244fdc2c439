// The rule language: the paper's rules, every syntax error with its position, round trips.
#include <QtTest>

#include "core/random.h"
#include "core/rules/rule_text.h"
#include "tests/support/random_rules.h"

using namespace samuel::core;

namespace {
const Diagnostic* firstError(const ParseResult& r) {
    for (const auto& d : r.diagnostics)
        if (!d.warning) return &d;
    return nullptr;
}
}  // namespace

class TestRuleText : public QObject {
    Q_OBJECT
private slots:
    void paperExampleRules() {
        const ParseResult r = parseRuleSet(
            "IF front_sonar < 30 AND bearing > 10 THEN turn = 20\n"
            "IF front_ir < 5 THEN speed = -10\n");
        QVERIFY(r.ok());
        QCOMPARE(r.ruleSet.rules.size(), std::size_t(2));
        const Rule& a = r.ruleSet.rules[0];
        QCOMPARE(a.conditions.size(), std::size_t(2));
        QCOMPARE(a.conditions[0].attr, Attr::ForwardSonar);
        QCOMPARE(a.conditions[0].hi, 30.0);
        QVERIFY(a.conditions[0].hiOpen);
        QVERIFY(a.conditions[0].matches(29.9) && !a.conditions[0].matches(30));
        QCOMPARE(a.conditions[1].attr, Attr::Bearing);
        QVERIFY(a.conditions[1].matches(11) && !a.conditions[1].matches(10));
        QVERIFY(a.setsAction(Act::Turn) && !a.setsAction(Act::Speed));
        QCOMPARE(a.actionValue(Act::Turn), 20.0);
        // speed = -10 is clamped to the range, with a warning at its position.
        QCOMPARE(r.ruleSet.rules[1].actionValue(Act::Speed), -1.0);
        QCOMPARE(r.diagnostics.size(), std::size_t(1));
        QVERIFY(r.diagnostics[0].warning);
        QCOMPARE(r.diagnostics[0].line, 2);
        QCOMPARE(r.diagnostics[0].column, 30);
    }

    void allComparisonsAndNames() {
        const ParseResult r = parseRuleSet(
            "ruleset \"all\"  # a comment\n"
            "IF forward_sonar <= 60 AND left_ir >= 6 AND time = 40 AND range in [0, 120]\n"
            "   AND bearing in [170, -170] THEN speed = 5 AND turn = 0\n"
            "if rear_sonar > 12 then turn = -40\n");
        QVERIFY(r.ok());
        QCOMPARE(QString::fromStdString(r.ruleSet.name), QString("all"));
        const Rule& a = r.ruleSet.rules[0];
        QCOMPARE(a.conditions.size(), std::size_t(5));
        const Condition* b = a.find(Attr::Bearing);
        QVERIFY(b && b->matches(175) && b->matches(-175) && !b->matches(0));  // wraps
        QVERIFY(a.find(Attr::Time)->matches(40) && !a.find(Attr::Time)->matches(44));
    }

    void offGridValuesSnapWithWarning() {
        const ParseResult r = parseRuleSet("IF forward_sonar < 31 THEN turn = 22\n");
        QVERIFY(r.ok());
        QCOMPARE(r.ruleSet.rules[0].conditions[0].hi, 30.0);
        QCOMPARE(r.ruleSet.rules[0].actionValue(Act::Turn), 20.0);
        QCOMPARE(r.diagnostics.size(), std::size_t(2));
        QVERIFY(r.diagnostics[0].message.find("grid") != std::string::npos);
        QCOMPARE(r.diagnostics[1].column, 35);
    }

    void syntaxErrorsWithPositions_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("needle");
        QTest::newRow("unknown sensor")
            << "IF foo < 3 THEN turn = 5" << 1 << 4 << "unknown sensor 'foo'";
        QTest::newRow("missing comparison")
            << "IF range 3 THEN turn = 5" << 1 << 10 << "expected a comparison";
        QTest::newRow("missing number")
            << "IF range < THEN turn = 5" << 1 << 12 << "expected a number";
        QTest::newRow("missing THEN")
            << "IF range < 12 turn = 5" << 1 << 15 << "expected 'AND' or 'THEN'";
        QTest::newRow("unknown action")
            << "IF range < 12 THEN jump = 5" << 1 << 20 << "unknown action 'jump'";
        QTest::newRow("missing =") << "IF range < 12 THEN turn 5" << 1 << 25 << "expected '='";
        QTest::newRow("action twice")
            << "IF range < 12 THEN turn = 5 AND turn = 0" << 1 << 33 << "set twice";
        QTest::newRow("empty interval")
            << "IF range in [120, 12] THEN turn = 5" << 1 << 14 << "empty interval";
        QTest::newRow("unclosed interval")
            << "IF range in [0, 12 THEN turn = 5" << 1 << 20 << "to close the interval";
        QTest::newRow("no IF") << "THEN turn = 5" << 1 << 1 << "expected 'IF'";
        QTest::newRow("bad character")
            << "IF range < 12 THEN turn = 5 ;" << 1 << 29 << "unexpected character ';'";
        QTest::newRow("bad number")
            << "IF range < 1.2.3 THEN turn = 5" << 1 << 12 << "is not a number";
        QTest::newRow("unterminated string")
            << "ruleset \"abc\nIF range < 12 THEN turn = 5" << 1 << 9 << "unterminated string";
        QTest::newRow("sensor twice")
            << "IF range < 12 AND range > 0 THEN turn = 5" << 1 << 19 << "tested twice";
        QTest::newRow("junk after action")
            << "IF range < 12 THEN turn = 5 7" << 1 << 29 << "expected 'AND', 'WITH'";
        QTest::newRow("bad statistic")
            << "IF range < 12 THEN turn = 5 WITH luck=3" << 1 << 34 << "unknown statistic";
        QTest::newRow("protection without IF")
            << "DEFAULT THEN turn = 5" << 1 << 9 << "expected 'IF' after 'DEFAULT'";
        QTest::newRow("second line")
            << "IF range < 12 THEN turn = 5\n  IF bearing >> 3 THEN turn = 5" << 2 << 15
            << "expected a number";
    }
    void syntaxErrorsWithPositions() {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, needle);
        const ParseResult r = parseRuleSet(text.toStdString());
        QVERIFY(!r.ok());
        const Diagnostic* e = firstError(r);
        QVERIFY(e);
        QVERIFY2(e->message.find(needle.toStdString()) != std::string::npos, e->message.c_str());
        QCOMPARE(e->line, line);
        QCOMPARE(e->column, column);
        QVERIFY(e->format("x.rules").rfind(
                    "x.rules:" + std::to_string(line) + ":" + std::to_string(column) + ": ", 0) ==
                0);
    }

    void oneBadRuleDoesNotHideTheNext() {
        const ParseResult r = parseRuleSet(
            "IF foo < 3 THEN turn = 5\n"
            "IF range < 12 THEN turn = 5\n"
            "IF range < 12 THEN spin = 5\n");
        QCOMPARE(r.errorCount(), 2);
        QCOMPARE(r.diagnostics[0].line, 1);
        QCOMPARE(r.diagnostics[1].line, 3);
        QCOMPARE(r.ruleSet.rules.size(), std::size_t(1));
    }

    void statisticsRoundTrip() {
        const std::string text =
            "IF range < 12 THEN speed = 5 AND turn = 0\n"
            "    WITH speed(mu=0.573, var=0.040401, strength=0.553) matches=3 fires=2 "
            "activity=0.25 born=4 op=\"creep\"\n";
        const ParseResult r = parseRuleSet(text);
        QVERIFY(r.ok());
        const Rule& a = r.ruleSet.rules[0];
        QCOMPARE(a.stats[0].mu, 0.573);
        QCOMPARE(a.stats[0].strength, 0.553);
        QCOMPARE(a.stats[1].mu, 0.5);
        QCOMPARE(a.born, 4);
        QCOMPARE(QString::fromStdString(a.op), QString("creep"));
        QCOMPARE(QString::fromStdString(printRuleSet(r.ruleSet)), QString::fromStdString(text));
    }

    void protectionWordsRoundTrip() {
        // SAMUEL-97's Fixed field 1, 2, 3 as FIXED, FROZEN, DEFAULT, in any case.
        const ParseResult r = parseRuleSet(
            "fixed IF range < 12 THEN speed = 0\n"
            "Frozen IF range < 24 THEN turn = 5\n"
            "DEFAULT IF true THEN speed = 5\n"
            "IF range < 36 THEN turn = 0\n");
        QVERIFY(r.ok());
        QCOMPARE(r.ruleSet.rules.size(), std::size_t(4));
        QCOMPARE(r.ruleSet.rules[0].fixed, Fixed::Kept);
        QCOMPARE(r.ruleSet.rules[1].fixed, Fixed::Frozen);
        QCOMPARE(r.ruleSet.rules[2].fixed, Fixed::Default);
        QCOMPARE(r.ruleSet.rules[3].fixed, Fixed::None);
        QCOMPARE(QString::fromStdString(printRuleSet(r.ruleSet)),
                 QString("FIXED IF range < 12 THEN speed = 0\nFROZEN IF range < 24 THEN turn = 5\n"
                         "DEFAULT IF true THEN speed = 5\nIF range < 36 THEN turn = 0\n"));
        // An error in a protected rule does not hide the next one.
        const ParseResult bad = parseRuleSet(
            "DEFAULT IF foo < 3 THEN turn = 5\nFIXED IF range < 12 "
            "THEN spin = 5\nIF range < 12 THEN turn = 5\n");
        QCOMPARE(bad.errorCount(), 2);
        QCOMPARE(bad.diagnostics[1].line, 2);
        QCOMPARE(bad.ruleSet.rules.size(), std::size_t(1));
    }

    void roundTripOfRandomRuleSets() {
        Rng rng(2024);
        for (int i = 0; i < 1000; ++i) {
            const RuleSet rs = samuel::testing::randomRuleSet(rng);
            const std::string text = printRuleSet(rs);
            const ParseResult back = parseRuleSet(text);
            QVERIFY2(back.ok(), text.c_str());
            QVERIFY2(back.diagnostics.empty(), text.c_str());
            QVERIFY2(back.ruleSet == rs, text.c_str());
            QCOMPARE(printRuleSet(back.ruleSet), text);
        }
    }

    void unreadableFileIsAnError() {
        const ParseResult r = parseRuleFile("/no/such/file.rules");
        QVERIFY(!r.ok());
        QVERIFY(r.diagnostics[0].message.find("cannot open") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestRuleText)
#include "test_rule_text.moc"
