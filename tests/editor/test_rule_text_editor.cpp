// The rule-set text editor: live validation at the right place, hover messages, jumps, undo.
#include <QAbstractItemView>
#include <QCompleter>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>
#include <QUndoStack>
#include <QtTest>

#include "core/rules/rule_text.h"
#include "editor/rule_highlighter.h"
#include "editor/rule_set_document.h"
#include "editor/rule_text_editor.h"

using namespace samuel;

namespace {
const char* kText =
    "ruleset \"demo\"\n"
    "IF forward_sonar < 24 AND bearing > 10 THEN turn = 20\n"
    "IF front_ir < 5 THEN speed = -10\n"
    "IF forward_sonr >= 24 THEN speed = 5 AND turn = 0\n";
}

class TestRuleTextEditor : public QObject {
    Q_OBJECT
private slots:
    void protectionWordsAreKeywords() {
        // DEFAULT, FIXED and FROZEN are drawn like IF and THEN; a sensor name is not.
        QTextDocument doc("DEFAULT IF true THEN speed = 5\nfrozen IF range < 12 THEN turn = 0");
        editor::RuleHighlighter h(&doc);
        h.rehighlight();
        auto weightAt = [&](int block, int column) {
            for (const auto& r : doc.findBlockByNumber(block).layout()->formats())
                if (column >= r.start && column < r.start + r.length) return r.format.fontWeight();
            return int(QFont::Normal);
        };
        QCOMPARE(weightAt(0, 0), int(QFont::Bold));    // DEFAULT
        QCOMPARE(weightAt(0, 8), int(QFont::Bold));    // IF
        QCOMPARE(weightAt(1, 2), int(QFont::Bold));    // frozen
        QVERIFY(weightAt(1, 11) != int(QFont::Bold));  // range
    }

    void problemsAreListedWhereTheParserPutsThem() {
        editor::RuleTextEditor e;
        e.setText(kText);
        const core::ParseResult expected = core::parseRuleSet(kText);
        QCOMPARE(e.diagnostics().size(), expected.diagnostics.size());
        QCOMPARE(e.errorCount(), 1);
        QCOMPARE(e.problemsList()->count(), 2);
        // The warning (clamped -10) on line 3 and the unknown sensor on line 4, column 4.
        const auto& err = e.diagnostics()[1];
        QCOMPARE(err.line, 4);
        QCOMPARE(err.column, 4);
        QVERIFY(e.problemsList()->item(1)->text().startsWith("4:4"));
        QVERIFY(e.messageAt(4, 6).contains("forward_sonr"));
        QVERIFY(e.messageAt(2, 6).isEmpty());
        QVERIFY(e.messageAt(3, 30).startsWith("warning:"));
    }

    void editsRevalidateAfterAPause() {
        editor::RuleTextEditor e;
        e.setText(kText);
        QSignalSpy spy(&e, &editor::RuleTextEditor::validated);
        QTextCursor c(e.textEdit()->document()->findBlockByNumber(3));
        c.movePosition(QTextCursor::Right, QTextCursor::MoveAnchor, 3);
        c.movePosition(QTextCursor::Right, QTextCursor::KeepAnchor, 12);
        c.insertText("forward_sonar");
        QVERIFY(spy.wait(2000));
        QCOMPARE(spy.last().at(0).toInt(), 0);  // no error left
        QCOMPARE(e.ruleSet().rules.size(), std::size_t(3));
        // Ctrl+Z in the text goes to the document's one undo stack and brings the error back.
        QTest::keyClick(e.textEdit(), Qt::Key_Z, Qt::ControlModifier);
        e.validateNow();
        QCOMPARE(e.errorCount(), 1);
        QVERIFY(e.document()->undoStack()->canRedo());
    }

    void clickingAProblemJumpsToIt() {
        editor::RuleTextEditor e;
        e.setText(kText);
        QListWidgetItem* item = e.problemsList()->item(1);
        emit e.problemsList()->itemClicked(item);
        const QTextCursor c = e.textEdit()->textCursor();
        QCOMPARE(c.blockNumber() + 1, 4);
        QCOMPARE(c.positionInBlock() + 1, 4);
    }

    void completionListsEachNameOnceAndCloses() {
        editor::RuleTextEditor e;
        e.show();
        QVERIFY(QTest::qWaitForWindowExposed(&e));
        e.setText("");
        e.textEdit()->setFocus();
        auto* completer = e.findChild<QCompleter*>();
        QVERIFY(completer);
        QAbstractItemView* popup = completer->popup();
        auto openOn = [&](const char* typed) {
            e.setText("");
            QTest::keyClicks(e.textEdit(), typed);
            QTRY_VERIFY(popup->isVisible());
        };
        // "speed" is a sensor and an action: one entry.
        openOn("IF spe");
        int speeds = 0;
        for (int r = 0; r < completer->completionModel()->rowCount(); ++r)
            speeds += completer->completionModel()->index(r, 0).data().toString() == "speed";
        QCOMPARE(speeds, 1);
        // While the popup is up it has the keys: a space ends the word and closes it.
        QTest::keyClick(popup, Qt::Key_Space);
        QCOMPARE(e.text(), QString("IF spe "));
        QTRY_VERIFY(!popup->isVisible());
        // Typing on past every name closes it.
        openOn("IF spe");
        QTest::keyClicks(popup, "xq");
        QCOMPARE(e.text(), QString("IF spexq"));
        QTRY_VERIFY(!popup->isVisible());
        // Typing on while names still match narrows it and keeps it open.
        openOn("IF for");
        QTest::keyClicks(popup, "ward_s");
        QTRY_COMPARE(completer->completionPrefix(), QString("forward_s"));
        QVERIFY(popup->isVisible());
        // The cursor moving away closes it.
        QTest::keyClick(popup, Qt::Key_Home);
        QTRY_VERIFY(!popup->isVisible());
        openOn("IF spe");
        QTextCursor c = e.textEdit()->textCursor();
        c.setPosition(1);
        e.textEdit()->setTextCursor(c);
        QTRY_VERIFY(!popup->isVisible());
    }

    void destroyedWithTheCompletionOpen() {
        // The popup goes before the document the text widget shows (it crashed on the way out).
        auto* e = new editor::RuleTextEditor;
        e->show();
        QVERIFY(QTest::qWaitForWindowExposed(e));
        e->textEdit()->setFocus();
        QTest::keyClicks(e->textEdit(), "IF spe");
        QTRY_VERIFY(e->findChild<QCompleter*>()->popup()->isVisible());
        delete e;
    }

    void validTextSaysSo() {
        editor::RuleTextEditor e;
        e.setText("IF forward_sonar >= 24 THEN speed = 5 AND turn = 0\n");
        QCOMPARE(e.errorCount(), 0);
        QCOMPARE(e.problemsList()->count(), 0);
        QCOMPARE(e.ruleSet().rules.size(), std::size_t(1));
        QVERIFY(!e.document()->undoStack()->canUndo());
    }
};

QTEST_MAIN(TestRuleTextEditor)
#include "test_rule_text_editor.moc"
