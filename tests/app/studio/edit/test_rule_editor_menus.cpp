// The rule-set editor window's menus and files: distinct names, the Save-as key and the list
// of shortcuts, a copy named after its file, and a clean end with the completion popup open.
#include <QAbstractItemView>
#include <QAction>
#include <QCompleter>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/test_drive_panel.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "editor/rule_set_document.h"
#include "editor/rule_text_editor.h"

using namespace samuel;

class TestRuleEditorMenus : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void destroyedWithTheCompletionOpen() {
        // The views go before the document they show (it crashed on the way out).
        auto* w = new app::RuleEditorWindow;
        w->setAskBeforeDiscarding(false);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w));
        w->editor()->textEdit()->setFocus();
        QTest::keyClicks(w->editor()->textEdit(), "IF spe");
        auto* completer = w->editor()->findChild<QCompleter*>();
        QTRY_VERIFY(completer->popup()->isVisible());
        delete w;
    }

    void runMenuItemsHaveDistinctNames() {
        app::RuleEditorWindow w;
        QMenu* run = nullptr;
        for (QAction* a : w.menuBar()->actions())
            if (a->text().remove('&') == "Run") run = a->menu();
        QVERIFY(run);
        QStringList names;
        for (QAction* a : run->actions())
            if (!a->isSeparator()) names << a->text().remove('&');
        QStringList unique = names;
        unique.removeDuplicates();
        QCOMPARE(unique, names);
    }

    void saveAsHasItsShortcut() {
        app::RuleEditorWindow w;
        QAction* saveAs = nullptr;
        for (QAction* menu : w.menuBar()->actions())
            if (menu->menu())
                for (QAction* a : menu->menu()->actions())
                    if (a->text().remove('&').startsWith("Save as")) saveAs = a;
        QVERIFY(saveAs);
        QVERIFY2(saveAs->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)),
                 qPrintable(saveAs->shortcut().toString()));
        // The list Help -> Keyboard shortcuts shows: every menu shortcut of the editor, and the
        // completion key that no menu holds.
        const auto list = app::RuleEditorWindow::shortcutList();
        auto has = [&](const QString& what, const QKeySequence& key) {
            for (const auto& [name, k] : list)
                if (name == what && k == key) return true;
            return false;
        };
        QVERIFY(has("Editor: File → Save as…", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
        QVERIFY(has("Editor: Run → Run a test drive", QKeySequence(Qt::Key_F5)));
        QVERIFY(has("Editor: Rules → Duplicate", QKeySequence(Qt::CTRL | Qt::Key_D)));
        QVERIFY(has("Editor: Text → Complete a name", QKeySequence(Qt::CTRL | Qt::Key_Space)));
        for (const auto& [name, k] : list)
            QVERIFY2(!k.isEmpty() && !name.contains('&'), qPrintable(name));
    }

    void saveAsNamesTheCopyAfterItsFile() {
        QTemporaryDir tmp;
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        QVERIFY(w.openFile(QString::fromStdString(core::resourcePath("seeds/dodge-and-seek.rules")),
                           true));
        const QString copy = tmp.filePath("my-dodger.rules");
        QVERIFY(w.saveAs(copy));
        QVERIFY(!w.isWindowModified());
        QCOMPARE(core::parseRuleFile(copy.toStdString()).ruleSet.name, std::string("my-dodger"));
        QVERIFY(w.editor()->text().startsWith("ruleset \"my-dodger\"\n# The best"));
        // Saving again under the same file changes nothing; undo brings the old name back.
        QVERIFY(w.saveAs(copy));
        w.document()->undoStack()->undo();
        QVERIFY(w.editor()->text().startsWith("ruleset \"dodge-and-seek\""));
    }

    // A test drive's tally is of the rules it drove: an edit after it says it is out of date,
    // and undoing the edit makes it current again.
    void aTallyOfOtherRulesSaysItIsOutOfDate() {
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        QVERIFY(w.openFile(QString::fromStdString(core::resourcePath("seeds/dodge-and-seek.rules")),
                           true));
        QSignalSpy finished(w.testDrivePanel(), &app::TestDrivePanel::finished);
        QVERIFY(w.testDrive(2));
        QVERIFY(finished.wait(30000));
        auto* summary = w.testDrivePanel()->findChild<QLabel*>("driveSummary");
        QVERIFY(summary && !summary->text().contains("out of date"));
        w.editor()->textEdit()->appendPlainText("IF forward_sonar < 5 THEN speed = 0");
        w.editor()->validateNow();
        QTRY_VERIFY(w.testDrivePanel()->outOfDate());
        QVERIFY2(summary->text().contains("out of date"), qPrintable(summary->text()));
        w.document()->undoStack()->undo();
        w.editor()->validateNow();
        QTRY_VERIFY(!w.testDrivePanel()->outOfDate());
    }
};

QTEST_MAIN(TestRuleEditorMenus)
#include "test_rule_editor_menus.moc"
