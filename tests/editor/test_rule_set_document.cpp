// The rule-set document beyond the table's edits: a member's statistics rounded for reading,
// and a table edit keeping the conditions in the order they were written.
#include <QtTest>

#include "core/rules/rule_text.h"
#include "editor/rule_set_document.h"
#include "editor/rule_table_model.h"

using namespace samuel;
using editor::RuleTableModel;

namespace {

const char* kText =
    "ruleset \"t\"\n"
    "IF forward_ir < 10 THEN speed = 0 AND turn = -40  # close\n"
    "IF bearing > 10 THEN turn = 25\n";

int col(core::Attr a) {
    return RuleTableModel::kFirstAttr + int(a);
}
int col(core::Act a) {
    return RuleTableModel::kFirstAct + int(a);
}

QVariantMap interval(double lo, double hi, bool any = false, bool loOpen = false,
                     bool hiOpen = false) {
    return {{"any", any}, {"lo", lo}, {"hi", hi}, {"loOpen", loOpen}, {"hiOpen", hiOpen}};
}

}  // namespace

class TestRuleSetDocument : public QObject {
    Q_OBJECT
private slots:
    void statisticsAreRoundedForReading() {
        // A member's statistics read as the table shows them, not to 17 digits; the rest of
        // the text (rules, comments, counts, names) stays as it is.
        const QString exact =
            "ruleset \"g3-7\"\n# mu=0.123456789 in a comment stays\n"
            "IF forward_ir < 10 THEN speed = 0 AND turn = -40\n"
            "    WITH speed(mu=0.49986377997923764, var=0.0012345678, strength=0.50012345) "
            "turn(mu=1, var=0, strength=0.25) matches=3 fires=2 activity=0.33333333333333331 "
            "born=2 op=\"creep\"\n";
        const QString r = editor::roundStatistics(exact);
        QVERIFY2(r.contains("WITH speed(mu=0.5, var=0.00123, strength=0.5) "
                            "turn(mu=1, var=0, strength=0.25) matches=3 fires=2 activity=0.333 "
                            "born=2 op=\"creep\""),
                 qPrintable(r));
        QVERIFY(r.contains("# mu=0.123456789 in a comment stays"));
        QVERIFY(r.startsWith("ruleset \"g3-7\"\n"));
        const core::ParseResult p = core::parseRuleSet(r.toStdString());
        QVERIFY(p.ok());
        QCOMPARE(p.ruleSet.rules[0].stats[0].mu, 0.5);
        QCOMPARE(editor::roundStatistics(kText), QString(kText));
    }

    void tableEditsKeepTheWrittenOrder() {
        // Conditions stay in the order the author wrote them, not the attribute table's.
        editor::RuleSetDocument doc;
        const QString text =
            "IF forward_ir >= 10 AND forward_sonar < 24 THEN speed = 5 AND turn = -20\n"
            "IF bearing > 10 AND range <= 120 THEN turn = 25\n";
        doc.load(text);
        RuleTableModel m(&doc);
        QVERIFY(m.setData(m.index(0, col(core::Attr::ForwardSonar)),
                          interval(0, 36, false, false, true), Qt::EditRole));
        QVERIFY2(doc.text().startsWith(
                     "IF forward_ir >= 10 AND forward_sonar < 36 THEN speed = 5 AND turn = -20\n"),
                 qPrintable(doc.text()));
        QVERIFY(m.setData(m.index(1, col(core::Act::Turn)), 30.0, Qt::EditRole));
        QVERIFY2(doc.text().contains("IF bearing > 10 AND range <= 120 THEN turn = 30\n"),
                 qPrintable(doc.text()));
        // A new condition goes before the first written one that the attribute table puts after
        // it; the others keep their places.
        QVERIFY(
            m.setData(m.index(1, col(core::Attr::ForwardSonar)), interval(24, 240), Qt::EditRole));
        QVERIFY2(doc.text().contains("IF forward_sonar >= 24 AND bearing > 10 AND range <= 120"),
                 qPrintable(doc.text()));
        QVERIFY(
            m.setData(m.index(1, col(core::Attr::Bearing)), interval(0, 0, true), Qt::EditRole));
        QVERIFY2(doc.text().contains("IF forward_sonar >= 24 AND range <= 120 THEN"),
                 qPrintable(doc.text()));
    }
};

QTEST_MAIN(TestRuleSetDocument)
#include "test_rule_set_document.moc"
