// The rule-set editor window: open, edit, save (atomically) and read back, revert, markers.
#include <QPlainTextEdit>
#include <QTemporaryDir>
#include <QtTest>

#include "app/studio/main_window.h"
#include "app/studio/rule_editor_window.h"
#include "editor/rule_text_editor.h"
#include "resources.h"
#include "rules/rule_text.h"

using namespace samuel;

class TestRuleEditorWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void openEditSaveRevert() {
        QTemporaryDir tmp;
        const QString seed = QString::fromStdString(core::resourcePath("seeds/goal-seeker.rules"));
        const QString copy = tmp.filePath("mine.rules");
        QVERIFY(QFile::copy(seed, copy));
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        QVERIFY(w.openFile(copy, true));
        QVERIFY(!w.isWindowModified());
        QCOMPARE(w.editor()->errorCount(), 0);
        // An edit marks the window modified; saving writes exactly the text.
        w.editor()->textEdit()->appendPlainText("IF rear_sonar < 12 THEN speed = 5");
        QVERIFY(w.isWindowModified());
        QVERIFY(w.saveTo(copy));
        QVERIFY(!w.isWindowModified());
        QFile f(copy);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(f.readAll()), w.editor()->text());
        const core::ParseResult back = core::parseRuleFile(copy.toStdString());
        QVERIFY(back.ok());
        QCOMPARE(back.ruleSet.rules.size(), std::size_t(6));
        // Revert drops unsaved edits.
        w.editor()->textEdit()->appendPlainText("IF nonsense");
        w.editor()->validateNow();
        QCOMPARE(w.editor()->errorCount(), 1);
        w.revert();
        QCOMPARE(w.editor()->errorCount(), 0);
        QVERIFY(!w.isWindowModified());
        QVERIFY(!w.openFile(tmp.filePath("missing.rules"), true));
        QCOMPARE(w.filePath(), copy);  // a failed open keeps the current file
    }

    void mainWindowOpensMembersInTheEditor() {
        app::MainWindow mw;
        core::RuleSet rs = core::loadRuleSet(core::resourcePath("seeds/dodge-and-seek.rules"));
        app::RuleEditorWindow* ed = mw.editRuleSet(rs, "g3-7");
        QVERIFY(ed);
        ed->setAskBeforeDiscarding(false);
        QVERIFY(ed->isWindowModified());  // text in no file yet
        QCOMPARE(ed->editor()->errorCount(), 0);
        QCOMPARE(ed->editor()->ruleSet().rules.size(), rs.rules.size());
        QVERIFY(ed->windowTitle().contains("g3-7"));
        ed->close();
        // A saved rule set becomes a seed of the experiment, checked like the others.
        QTemporaryDir tmp;
        const QString mine = tmp.filePath("mine.rules");
        app::RuleEditorWindow* w2 = mw.editRuleSet(rs, "mine");
        w2->setAskBeforeDiscarding(false);
        QVERIFY(w2->saveTo(mine));
        const std::size_t before = mw.experiment().seedFiles.size();
        emit w2->useAsSeed(mine);
        QCOMPARE(mw.experiment().seedFiles.size(), before + 1);
        QVERIFY(mw.seedProblems().isEmpty());
        emit w2->useAsSeed(mine);  // once only
        QCOMPARE(mw.experiment().seedFiles.size(), before + 1);
        w2->close();
    }
};

QTEST_MAIN(TestRuleEditorWindow)
#include "test_rule_editor_window.moc"
