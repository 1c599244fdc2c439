// The rule-set editor window: open, edit, save (atomically) and read back, revert, markers.
#include <QAbstractItemView>
#include <QAction>
#include <QCompleter>
#include <QDoubleSpinBox>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "app/studio/common/rule_reference_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/test_drive_panel.h"
#include "app/studio/run/learner_controller.h"
#include "app/studio/run/population_model.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/ga/learner.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "editor/interval_editor.h"
#include "editor/rule_set_document.h"
#include "editor/rule_table_model.h"
#include "editor/rule_table_view.h"
#include "editor/rule_text_editor.h"
#include "tests/support/small_experiment.h"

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
        QVERIFY(!ed->isWindowModified());  // the run keeps it: closing it untouched asks nothing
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

    void memberOpensWithRoundedStatistics() {
        app::MainWindow mw;
        core::RuleSet rs = core::loadRuleSet(core::resourcePath("seeds/dodge-and-seek.rules"));
        rs.rules[0].stats[0].mu = 0.49986377997923764;
        rs.rules[0].stats[0].strength = 0.51234567890123;
        app::RuleEditorWindow* ed = mw.editRuleSet(rs, "g3-7");
        ed->setAskBeforeDiscarding(false);
        const QString text = ed->editor()->text();
        QVERIFY2(text.contains("mu=0.5,") && text.contains("strength=0.512)"), qPrintable(text));
        QVERIFY(!text.contains("0.4998637"));
        QCOMPARE(ed->editor()->errorCount(), 0);
        // Files the learner writes keep every digit.
        QVERIFY(QString::fromStdString(core::printRuleSet(rs)).contains("0.49986377997923764"));
        ed->close();
    }

    void testDriveNumbersTrialsFromOne() {
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        QVERIFY(w.openFile(QString::fromStdString(core::resourcePath("seeds/dodge-and-seek.rules")),
                           true));
        QSignalSpy finished(w.testDrivePanel(), &app::TestDrivePanel::finished);
        QVERIFY(w.testDrive(2));
        QVERIFY(finished.wait(30000));
        auto* trials = w.testDrivePanel()->findChild<QTableWidget*>("driveTrials");
        QVERIFY(trials);
        QCOMPARE(trials->item(0, 0)->text(), QString("1"));
        QCOMPARE(trials->item(1, 0)->text(), QString("2"));
    }

    void ruleReferenceComesFromTheAttributeTable() {
        const QString html = app::RuleReferenceDialog::html();
        for (const auto& a : core::defaultAttributes().attrs) {
            const QString row = QString(
                                    "<td><code>%1</code></td><td>%2</td><td align=right>%3</td>"
                                    "<td align=right>%4</td><td align=right>%5</td>")
                                    .arg(QString::fromUtf8(a.name.data(), qsizetype(a.name.size())),
                                         QString::fromUtf8(a.unit.data(), qsizetype(a.unit.size())))
                                    .arg(a.min)
                                    .arg(a.max)
                                    .arg(a.step);
            QVERIFY2(html.contains(row), qPrintable(row));
        }
        // Its example is a valid rule set.
        const int at = html.indexOf("ruleset \"careful\"");
        QVERIFY(at > 0);
        QString example = html.mid(at, html.indexOf("</pre>", at) - at);
        example.replace("&lt;", "<").replace("&gt;", ">");
        const core::ParseResult r = core::parseRuleSet(example.toStdString());
        QVERIFY(r.ok());
        QCOMPARE(r.ruleSet.rules.size(), std::size_t(4));
        if (const QByteArray shot = qgetenv("SAMUEL_SCREENSHOT"); !shot.isEmpty()) {
            app::RuleReferenceDialog d;
            d.show();
            QTest::qWait(200);
            d.grab().save(QString::fromLocal8Bit(shot));
        }
    }

    void testDriveRunsInTheBackgroundAndReplaysWithTheFiringRule() {
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        QVERIFY(w.openFile(QString::fromStdString(core::resourcePath("seeds/dodge-and-seek.rules")),
                           true));
        app::TestDrivePanel* drive = w.testDrivePanel();
        QSignalSpy finished(drive, &app::TestDrivePanel::finished);
        QVERIFY(w.testDrive(30));
        QVERIFY(drive->running());  // returned at once: the trials run on their own thread
        QVERIFY(finished.wait(30000));
        QCOMPARE(int(drive->results().size()), 30);
        // The same tally the protocol measures on the experiment's test trials.
        const core::Experiment e =
            core::loadExperiment(core::resourcePath("experiments/paper.experiment.json"));
        const core::Learner l(e, {w.document()->ruleSet()}, 1);
        const core::TrialSummary ref =
            l.test(w.document()->ruleSet(), core::Stream::TestLayout200, 30);
        QVERIFY2(drive->summary().contains(QString("%1 successes").arg(ref.successes)),
                 qPrintable(drive->summary()));
        // Watching a trial: the room view replays it and the editor marks the firing rule.
        QSignalSpy fired(drive, &app::TestDrivePanel::ruleFired);
        drive->watchTrial(4);
        QVERIFY(!drive->trace().steps.empty());
        QCOMPARE(drive->trace().result, drive->results()[4]);
        drive->showStep(3);
        const int rule = fired.last().at(0).toInt();
        QVERIFY(rule >= 0);
        QCOMPARE(w.editor()->highlightedAt(), w.document()->rangeOf(rule).begin);
        QCOMPARE(w.table()->currentRow(), rule);
        // Cancelling a long drive stops it; what ran stays.
        QVERIFY(w.testDrive(5000));
        QTest::qWait(50);
        drive->cancel();
        QVERIFY(!drive->running());
        const std::size_t kept = drive->results().size();
        QVERIFY(kept < 5000);
        QTest::qWait(100);
        QCOMPARE(drive->results().size(), kept);  // no late results of the cancelled drive
        // A rule set with errors is not driven.
        w.editor()->textEdit()->appendPlainText("IF nonsense");
        QVERIFY(!w.testDrive(10));
    }

    void authorInTheTableUseAsSeedRunGenerationZero() {
        QTemporaryDir tmp;
        app::MainWindow mw;
        // A small experiment of its own, so generation 0 takes a moment.
        const core::Experiment e = test::smallExperiment(8, 3, 0, 5, 2, 4, 6);
        const QString expPath = tmp.filePath("small.experiment.json");
        core::writeFileAtomic(expPath.toStdString(), core::experimentToJson(e).dump());
        QVERIFY(mw.openExperiment(expPath, true));

        app::RuleEditorWindow* w = mw.openRuleEditor();
        QVERIFY(w);
        w->setAskBeforeDiscarding(false);
        w->showView(1);
        editor::RuleTableView* view = w->table();
        editor::RuleTableModel* model = view->model();
        QTableView* table = view->tableView();
        // From empty: the new rule set's example rule goes, then rules are made in the table.
        view->selectRow(0);
        auto action = [&](const QString& text) {
            for (QAction* a : view->rowActions())
                if (a->text() == text) return a;
            return static_cast<QAction*>(nullptr);
        };
        action("Delete")->trigger();
        QCOMPARE(model->rowCount(), 0);
        action("Add rule")->trigger();
        action("Add rule")->trigger();
        QCOMPARE(model->rowCount(), 2);
        // Rule 1 through the cell editor: forward_sonar in [0, 24) on the sonar's 6-inch grid.
        const QModelIndex cell =
            model->index(0, editor::RuleTableModel::kFirstAttr + int(core::Attr::ForwardSonar));
        table->setCurrentIndex(cell);
        table->edit(cell);
        auto* iv = table->viewport()->findChild<editor::IntervalEditor*>();
        QVERIFY(iv);
        auto* hi = iv->findChild<QDoubleSpinBox*>("hi");
        hi->setValue(23);  // snaps to 24
        QVariantMap v = iv->value();
        v["hiOpen"] = true;
        iv->setValue(v);
        table->itemDelegate()->setModelData(iv, model, cell);
        table->closePersistentEditor(cell);
        QCOMPARE(model->data(cell, Qt::DisplayRole).toString(), QString("< 24"));
        const QModelIndex turn =
            model->index(0, editor::RuleTableModel::kFirstAct + int(core::Act::Turn));
        QVERIFY(model->setData(turn, -30.0, Qt::EditRole));
        // Rule 2 stays as added: straight on at full speed where nothing else matches.
        const QString text = w->editor()->text();
        QVERIFY2(text.contains("IF forward_sonar < 24 THEN speed = 5 AND turn = -30"),
                 qPrintable(text));
        QCOMPARE(w->document()->errorCount(), 0);
        QVERIFY(w->isWindowModified());
        // Saved, it reads back as the table shows it; it joins the experiment's seeds.
        const QString path = tmp.filePath("authored.rules");
        QVERIFY(w->saveTo(path));
        QVERIFY(!w->isWindowModified());
        const core::ParseResult back = core::parseRuleFile(path.toStdString());
        QVERIFY(back.ok());
        QCOMPARE(back.ruleSet, w->document()->ruleSet());
        emit w->useAsSeed(path);
        QCOMPARE(QString::fromStdString(mw.experiment().seedFiles.back()), path);
        QVERIFY(mw.seedProblems().isEmpty());
        // Generation 0 with it: its copy is a member of the population.
        QSignalSpy done(mw.controller(), &app::LearnerController::runFinished);
        QVERIFY(mw.startRun(tmp.filePath("run")));
        QVERIFY(done.wait(60000));
        QTRY_COMPARE(mw.populationModel()->rowCount(), 8);
        bool found = false;
        for (int r = 0; r < 8; ++r) {
            const core::MemberSummary* m = mw.populationModel()->member(r);
            bool same = m->origin == "seed new" && m->ruleSet.rules.size() == 2;
            for (std::size_t i = 0; same && i < 2; ++i)
                same = m->ruleSet.rules[i].sameBehaviour(back.ruleSet.rules[i]);
            found |= same;
        }
        QVERIFY(found);
        // Undo in the table's window still works after all that: back to the two fresh rules.
        w->document()->undoStack()->undo();
        QVERIFY(!w->editor()->text().contains("turn = -30"));
        w->close();
    }
};

QTEST_MAIN(TestRuleEditorWindow)
#include "test_rule_editor_window.moc"
