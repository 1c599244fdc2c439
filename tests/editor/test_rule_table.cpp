// The rule table and its document: model contract, every kind of edit undone and redone exactly,
// text and table in step, read-only while the text has errors, the interval editor's grid.
#include <QAbstractItemModelTester>
#include <QDoubleSpinBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QTableView>
#include <QUndoStack>
#include <QtTest>

#include "core/rules/rule_text.h"
#include "editor/interval_editor.h"
#include "editor/rule_set_document.h"
#include "editor/rule_set_model.h"
#include "editor/rule_table_model.h"
#include "editor/rule_table_view.h"

using namespace samuel;
using editor::RuleTableModel;

namespace {

const char* kText =
    "ruleset \"t\"\n"
    "# pivot when blocked\n"
    "IF forward_ir < 10 THEN speed = 0 AND turn = -40  # close\n"
    "IF forward_sonar >= 24 AND bearing in [-10, 10] THEN speed = 5 AND turn = 0\n"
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

/// Runs `edit`, checks the text became `expected` (when given), then that undo restores the
/// text exactly and redo gives the edited text again, as one step each.
void roundTrip(editor::RuleSetDocument& doc, const std::function<bool()>& edit,
               const QString& expected = {}) {
    const QString before = doc.text();
    const int steps = doc.undoStack()->count();
    QVERIFY(edit());
    const QString after = doc.text();
    QVERIFY(after != before);
    if (!expected.isEmpty()) QCOMPARE(after, expected);
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QCOMPARE(doc.errorCount(), 0);
    doc.undoStack()->undo();
    QCOMPARE(doc.text(), before);
    doc.undoStack()->redo();
    QCOMPARE(doc.text(), after);
}

}  // namespace

class TestRuleTable : public QObject {
    Q_OBJECT
private slots:
    void modelsKeepTheirContract() {
        editor::RuleSetDocument doc;
        RuleTableModel model(&doc);
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        doc.load(kText);
        QCOMPARE(model.rowCount(), 3);
        QCOMPARE(model.columnCount(), RuleTableModel::kColumnCount);
        model.addRule(1);
        model.deleteRule(0);
        doc.replaceText(0, 0, "IF nonsense\n", "broken");
        doc.undoStack()->undo();
        doc.load("");
        QCOMPARE(model.rowCount(), 0);
        // The read-only model of the main window too.
        editor::RuleSetModel ro;
        QAbstractItemModelTester t2(&ro, QAbstractItemModelTester::FailureReportingMode::QtTest);
        ro.setRuleSet(core::parseRuleSet(kText).ruleSet);
        ro.setHighlight(1);
        ro.setRuleSet({});
    }

    void cellsShowTheRules() {
        editor::RuleSetDocument doc;
        doc.load(kText);
        RuleTableModel m(&doc);
        QCOMPARE(m.data(m.index(0, col(core::Attr::ForwardIr)), Qt::DisplayRole).toString(),
                 QString("< 10"));
        QCOMPARE(m.data(m.index(1, col(core::Attr::Bearing)), Qt::DisplayRole).toString(),
                 QString("in [-10, 10]"));
        QCOMPARE(m.data(m.index(2, col(core::Attr::ForwardSonar)), Qt::DisplayRole).toString(),
                 QString());  // any value
        QCOMPARE(m.data(m.index(2, col(core::Act::Speed)), Qt::DisplayRole).toString(), QString());
        QCOMPARE(m.data(m.index(2, col(core::Act::Turn)), Qt::EditRole).toDouble(), 25.0);
        QVERIFY(!m.data(m.index(2, col(core::Act::Speed)), Qt::EditRole).isValid());
        QVERIFY(!(m.flags(m.index(0, RuleTableModel::kStrength)) & Qt::ItemIsEditable));
        QCOMPARE(m.data(m.index(0, RuleTableModel::kOrigin), Qt::DisplayRole).toString(),
                 QString("seed, gen. 0"));
        // A protected rule says so where the table says who made it.
        doc.load("FROZEN IF forward_ir < 3 THEN speed = -1\nDEFAULT IF true THEN speed = 5\n");
        QCOMPARE(m.data(m.index(0, RuleTableModel::kOrigin), Qt::DisplayRole).toString(),
                 QString("seed, gen. 0 · frozen"));
        QCOMPARE(m.data(m.index(1, RuleTableModel::kOrigin), Qt::DisplayRole).toString(),
                 QString("seed, gen. 0 · default"));
        QVERIFY(m.flags(m.index(0, col(core::Attr::Range))) & Qt::ItemIsEditable);
    }

    void rulesAreNumberedFromOne() {
        // People count rules from 1: the main window's list as the editor's table.
        editor::RuleSetModel ro;
        ro.setRuleSet(core::parseRuleSet(kText).ruleSet);
        QCOMPARE(ro.data(ro.index(0, editor::RuleSetModel::Index), Qt::DisplayRole).toInt(), 1);
        QCOMPARE(ro.data(ro.index(2, editor::RuleSetModel::Index), Qt::DisplayRole).toInt(), 3);
        editor::RuleSetDocument doc;
        doc.load(kText);
        RuleTableModel m(&doc);
        QCOMPARE(m.data(m.index(0, 0), Qt::DisplayRole).toInt(), 1);
        QCOMPARE(m.headerData(2, Qt::Vertical, Qt::DisplayRole).toInt(), 3);
    }

    void everyKindOfEditUndoesAndRedoesExactly() {
        editor::RuleSetDocument doc;
        doc.load(kText);
        RuleTableModel m(&doc);
        // A condition narrowed: only that rule's text changes; comments stay.
        roundTrip(
            doc,
            [&] {
                return m.setData(m.index(0, col(core::Attr::ForwardIr)),
                                 interval(0, 6, false, false, true), Qt::EditRole);
            },
            QString(kText).replace("forward_ir < 10 THEN", "forward_ir < 6 THEN"));
        QVERIFY(doc.text().contains("turn = -40  # close"));
        // A condition added; a bound off the grid snaps to it (bearing steps of 10: 33 is 30).
        roundTrip(doc, [&] {
            return m.setData(m.index(2, col(core::Attr::Range)), interval(0, 120), Qt::EditRole);
        });
        QVERIFY(doc.text().contains("IF range <= 120 AND bearing > 10 THEN turn = 25"));
        roundTrip(doc, [&] {
            return m.setData(m.index(2, col(core::Attr::Bearing)), interval(33, 180), Qt::EditRole);
        });
        QVERIFY(doc.text().contains("bearing >= 30 THEN"));
        // A condition removed ("any").
        roundTrip(doc, [&] {
            return m.setData(m.index(1, col(core::Attr::ForwardSonar)), interval(0, 0, true),
                             Qt::EditRole);
        });
        QVERIFY(doc.text().contains("IF bearing in [-10, 10] THEN speed = 5 AND turn = 0"));
        // A wrapping bearing interval is legal; a reversed sonar one is not.
        roundTrip(doc, [&] {
            return m.setData(m.index(1, col(core::Attr::Bearing)), interval(170, -170),
                             Qt::EditRole);
        });
        QVERIFY(doc.text().contains("bearing in [170, -170]"));
        QVERIFY(!m.setData(m.index(1, col(core::Attr::LeftSonar)), interval(60, 30), Qt::EditRole));
        // Actions: set, snapped, unset; a rule keeps at least one.
        roundTrip(doc,
                  [&] { return m.setData(m.index(2, col(core::Act::Speed)), 3.4, Qt::EditRole); });
        QVERIFY(doc.text().contains("THEN speed = 3 AND turn = 25"));
        roundTrip(doc, [&] {
            return m.setData(m.index(2, col(core::Act::Turn)), QVariant(), Qt::EditRole);
        });
        QVERIFY(!m.setData(m.index(2, col(core::Act::Speed)), QVariant(), Qt::EditRole));
        // Rows: add, duplicate, delete, move (buttons and drag).
        const int rules = m.rowCount();
        roundTrip(doc, [&] { return m.addRule(0) == 0; });
        QCOMPARE(m.rowCount(), rules + 1);
        QVERIFY(doc.text().contains("IF true THEN speed = 5 AND turn = 0\n# pivot") ||
                doc.text().contains("IF true THEN speed = 5 AND turn = 0\nIF forward_ir"));
        roundTrip(doc, [&] { return m.duplicateRule(1) == 2; });
        QCOMPARE(doc.ruleSet().rules[1], doc.ruleSet().rules[2]);
        roundTrip(doc, [&] { return m.deleteRule(2); });
        const core::Rule first = doc.ruleSet().rules[0];
        roundTrip(doc, [&] { return m.moveRule(0, 2); });
        QCOMPARE(doc.ruleSet().rules[2], first);
        // A drag of row 2 onto the top: the rule's own text moves, comment and all.
        const core::Rule third = doc.ruleSet().rules[2];
        QMimeData* drag = m.mimeData({m.index(2, 0)});
        const QString beforeDrop = doc.text();
        m.dropMimeData(drag, Qt::MoveAction, 0, 0, {});
        delete drag;
        QCOMPARE(doc.ruleSet().rules[0], third);
        doc.undoStack()->undo();
        QCOMPARE(doc.text(), beforeDrop);
        // Undo all the way back gives the file as loaded.
        while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
        QCOMPARE(doc.text(), QString(kText));
    }

    void typingAndTableShareOneHistory() {
        editor::RuleSetDocument doc;
        doc.load(kText);
        RuleTableModel m(&doc);
        QPlainTextEdit text;
        text.setDocument(doc.textDocument());
        // Typing in the text: the table follows at once.
        QTextCursor c(doc.textDocument());
        c.movePosition(QTextCursor::End);
        text.setTextCursor(c);
        QTest::keyClicks(&text, "IF time > 40 THEN speed = 1");
        QTest::keyClick(&text, Qt::Key_Return);
        QCOMPARE(m.rowCount(), 4);
        QCOMPARE(m.data(m.index(3, col(core::Attr::Time)), Qt::DisplayRole).toString(),
                 QString("> 40"));
        const int typed = doc.undoStack()->count();
        QVERIFY(typed >= 1 && typed < 12);  // words merge into steps, not one per key
        // A table edit, then undo twice: first the table's, then the typing's.
        QVERIFY(m.setData(m.index(3, col(core::Act::Speed)), 2.0, Qt::EditRole));
        QVERIFY(doc.text().contains("IF time > 40 THEN speed = 2\n"));
        doc.undoStack()->undo();
        QVERIFY(doc.text().contains("IF time > 40 THEN speed = 1\n"));
        while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
        QCOMPARE(doc.text(), QString(kText));
        QCOMPARE(m.rowCount(), 3);
        QVERIFY(doc.undoStack()->isClean());
        // Redo all of it.
        while (doc.undoStack()->canRedo()) doc.undoStack()->redo();
        QVERIFY(doc.text().contains("speed = 2\n"));
    }

    void tableIsReadOnlyWhileTheTextHasErrors() {
        editor::RuleSetDocument doc;
        doc.load(QString(kText) + "IF forward_sonr < 3 THEN turn = 5\n");
        RuleTableModel m(&doc);
        QVERIFY(doc.errorCount() > 0);
        QCOMPARE(m.rowCount(), 3);  // the rules that parse are shown
        QVERIFY(!(m.flags(m.index(0, col(core::Attr::Range))) & Qt::ItemIsEditable));
        QVERIFY(!m.setData(m.index(0, col(core::Act::Speed)), 1.0, Qt::EditRole));
        QCOMPARE(m.addRule(0), -1);
        editor::RuleTableView view(&doc);
        QVERIFY(!view.rowActions().first()->isEnabled());
    }

    void savedTextReadsBackAsTheTable() {
        editor::RuleSetDocument doc;
        doc.load("");
        RuleTableModel m(&doc);
        QCOMPARE(m.addRule(0), 0);
        QVERIFY(m.setData(m.index(0, col(core::Attr::ForwardSonar)),
                          interval(0, 24, false, false, true), Qt::EditRole));
        QVERIFY(m.setData(m.index(0, col(core::Act::Turn)), -20.0, Qt::EditRole));
        QCOMPARE(m.addRule(1), 1);
        const core::ParseResult back = core::parseRuleSet(doc.text().toStdString());
        QVERIFY(back.ok());
        QCOMPARE(back.ruleSet, doc.ruleSet());
        QCOMPARE(back.ruleSet.rules.size(), std::size_t(2));
        QCOMPARE(QString::fromStdString(core::printRule(back.ruleSet.rules[0])),
                 QString("IF forward_sonar < 24 THEN speed = 5 AND turn = -20"));
    }

    void intervalEditorStaysOnTheGrid() {
        editor::IntervalEditor e(core::Attr::ForwardSonar, core::defaultAttributes());
        e.setValue(interval(12, 48));
        auto* lo = e.findChild<QDoubleSpinBox*>("lo");
        QVERIFY(lo);
        QCOMPARE(lo->singleStep(), 6.0);  // the attribute table's step
        QCOMPARE(lo->maximum(), 240.0);
        lo->setValue(13);
        QCOMPARE(e.value().value("lo").toDouble(), 12.0);  // snapped
        QCOMPARE(e.value().value("any").toBool(), false);
    }
};

QTEST_MAIN(TestRuleTable)
#include "test_rule_table.moc"
