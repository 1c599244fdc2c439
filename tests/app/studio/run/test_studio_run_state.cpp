// One run state, told everywhere (issue 34): the four defects reported, each reproduced. The
// parts of the window that speak of the run (the status bar's words and time, the run actions,
// the progress, the robot panel's champion, the room view's caption, the population table) are
// checked against what holds: the controller's state and the run's own files.
#include <QAction>
#include <QLabel>
#include <QProcess>
#include <QProgressBar>
#include <QRandomGenerator>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "app/studio/robot/robot_panel.h"
#include "app/studio/run/population_model.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "tests/support/studio_parts.h"

using namespace samuel;
using namespace samuel::test;
using S = app::LearnerController::State;

class TestStudioRunState : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // Major 1: a report that arrives after Stop was taken for a new run's first.
    void afterStopTheBarSaysStopped() {
        QTemporaryDir tmp;
        app::MainWindow w;
        QSignalSpy gens(w.controller(), &app::LearnerController::generationFinished);
        const QString dir = tmp.filePath("run");
        startLongRun(w, tmp, dir, gens, 2);
        if (QTest::currentTestFailed()) return;
        busy(800);  // generations finish meanwhile; their reports wait in the queue
        action(w, "Stop")->trigger();
        QTest::qWait(300);  // the reports on their way arrive
        const OnDisk d = onDisk(dir);
        QVERIFY(d.generation >= 1 && !d.finished);
        QCOMPARE(statusWords(w), "Stopped at generation " + of(d.generation, 400));
        QVERIFY2(!timeWords(w).contains("left"), qPrintable(timeWords(w)));
        QVERIFY2(timeWords(w).startsWith("ran "), qPrintable(timeWords(w)));
        QTest::qWait(2000);
        QCOMPARE(statusWords(w), "Stopped at generation " + of(d.generation, 400));
        keepPicture(w, "studio-after-stop");
        QVERIFY(action(w, "Continue this run")->isEnabled());
        QVERIFY(!action(w, "Pause")->isEnabled() && !action(w, "Stop")->isEnabled());
        QCOMPARE(w.findChild<QProgressBar*>("runProgress")->value(), d.generation + 1);
    }

    // Major 2: a scripted run never waits for a person.
    void aScriptedRunIntoAFolderHoldingARunExitsWithTheError() {
        QTemporaryDir tmp;
        const QString exp = writeExperiment(tmp, "e.experiment.json", 3);
        const QString dir = tmp.filePath("run");
        {
            core::RunDirectory out(dir.toStdString(), false);
            core::Learner l(test::smallExperiment(6, 3, 3), {}, 1);
            core::startRun(out, l);
        }
        QProcess studio;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_CONFIG_HOME", tmp.filePath("config"));
        env.insert("XDG_DATA_HOME", tmp.filePath("data"));
        studio.setProcessEnvironment(env);
        studio.start(SAMUEL_STUDIO_BIN, {"--run", exp, "--out", dir, "--exit-when-done"});
        QVERIFY(studio.waitForStarted());
        const bool ended = studio.waitForFinished(30000);
        if (!ended) studio.kill();
        QVERIFY2(ended, "--exit-when-done waits for a person (a modal dialog)");
        QCOMPARE(studio.exitCode(), 1);
        const QString err = studio.readAllStandardError();
        QVERIFY2(err.contains("already holds a run"), qPrintable(err));
        // So does a screenshot of a run that cannot be read.
        studio.start(SAMUEL_STUDIO_BIN, {"--open", tmp.filePath("nothing-here"), "--screenshot",
                                         tmp.filePath("x.png")});
        QVERIFY(studio.waitForStarted());
        const bool ended2 = studio.waitForFinished(30000);
        if (!ended2) studio.kill();
        QVERIFY(ended2);
        QCOMPARE(studio.exitCode(), 1);
        QVERIFY(!QFile::exists(tmp.filePath("x.png")));
    }

    // Major 3: Continue goes on from where the run stopped, and says so.
    void continueContinuesWhatIsOnShow() {
        QTemporaryDir tmp;
        app::MainWindow w;
        QSignalSpy gens(w.controller(), &app::LearnerController::generationFinished);
        const QString dir = tmp.filePath("run");
        startLongRun(w, tmp, dir, gens, 3);
        if (QTest::currentTestFailed()) return;
        action(w, "Stop")->trigger();
        QTest::qWait(200);
        const OnDisk d = onDisk(dir);
        const int rows = w.populationModel()->rowCount();
        QCOMPARE(rows, 6);
        w.controller()->setStartPaused(true);
        action(w, "Continue this run")->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(w.controller()->state(), S::Paused, 30000);
        QCOMPARE(statusWords(w), "Paused after generation " + of(d.generation, 400));
        QCOMPARE(w.populationModel()->rowCount(), rows);
        QVERIFY2(roomCaption(w).startsWith("Champion from generation"), qPrintable(roomCaption(w)));
        QVERIFY(w.robotPanel()->deployable().has_value());
        QCOMPARE(w.findChild<QProgressBar*>("runProgress")->value(), d.generation + 1);
        keepPicture(w, "studio-after-continue");
        // Step: the next generation is the one after the stop.
        gens.clear();
        action(w, "Step one generation")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(gens.count() == 1, 30000);
        QCOMPARE(gens.first().first().value<app::GenerationUpdate>().record.generation,
                 d.generation + 1);
        QTRY_COMPARE_WITH_TIMEOUT(statusWords(w),
                                  "Paused after generation " + of(d.generation + 1, 400), 30000);
        action(w, "Stop")->trigger();
    }

    // Major 4: Start beside a finished, read-only run starts a new run and shows only it.
    void startBesideAFinishedRunShowsTheNewRunOnly() {
        QTemporaryDir tmp;
        const QString old = tmp.filePath("old");
        {
            core::RunDirectory out(old.toStdString(), false);
            core::Learner l(test::smallExperiment(6, 3, 4), {}, 2);
            core::startRun(out, l);
            double t = 0;
            while (!l.finished()) out.record(l, *l.step(), t += 2.0);
            out.finish(l, 10);
        }
        app::MainWindow w;
        QSignalSpy shown(&w, &app::MainWindow::runShown);
        QVERIFY(w.openRun(old, false, true));
        QVERIFY(shown.wait(30000));
        QVERIFY(statusWords(w).startsWith("Finished"));
        QVERIFY(timeWords(w).startsWith("ran "));
        QVERIFY(w.robotPanel()->deployable().has_value());
        w.controller()->setStartPaused(true);  // so the new run's start can be looked at
        const QString fresh = tmp.filePath("new");
        QVERIFY(action(w, "Start")->isEnabled());
        QVERIFY(w.startRun(fresh));
        QTRY_COMPARE_WITH_TIMEOUT(w.controller()->state(), S::Paused, 30000);
        QCOMPARE(statusWords(w), "Paused before generation " + of(0, 4));
        QCOMPARE(w.findChild<QProgressBar*>("runProgress")->value(), 0);
        QVERIFY2(!timeWords(w).startsWith("ran "), qPrintable(timeWords(w)));
        QVERIFY(!w.robotPanel()->deployable().has_value());
        QVERIFY2(w.robotPanel()->deployableText().contains("Nothing to deploy"),
                 qPrintable(w.robotPanel()->deployableText()));
        QVERIFY2(!roomCaption(w).startsWith("Champion"), qPrintable(roomCaption(w)));
        QCOMPARE(w.populationModel()->rowCount(), 0);
        QCOMPARE(w.runDir(), fresh);
        QVERIFY2(w.findChild<QLabel*>("runLink")->text().contains("new"),
                 qPrintable(w.findChild<QLabel*>("runLink")->text()));
        action(w, "Stop")->trigger();
        QCOMPARE(statusWords(w), "Stopped before generation " + of(0, 4));
    }

private:
    // A 400-generation run of the small experiment into dir, `generations` of them reported.
    static void startLongRun(app::MainWindow& w, const QTemporaryDir& tmp, const QString& dir,
                             QSignalSpy& gens, int generations) {
        QVERIFY(w.openExperiment(writeExperiment(tmp, "e.experiment.json", 400), true));
        QVERIFY(w.startRun(dir));
        QTRY_VERIFY_WITH_TIMEOUT(gens.count() >= generations, 60000);
    }
};

QTEST_MAIN(TestStudioRunState)
#include "test_studio_run_state.moc"
