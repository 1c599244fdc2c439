// Rough edges of the window, each reproduced: Stop ends "Paused between generations" in the
// status bar; paused time is not run time; file dialogs start in the folder last used.
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "app/studio/shell/main_window.h"
#include "core/resources.h"
#include "tests/support/small_experiment.h"

using namespace samuel;

class TestStudioStatus : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void stopEndsThePausedMessage() {
        QTemporaryDir tmp;
        const QString exp = tmp.filePath("small.experiment.json");
        core::writeFileAtomic(exp.toStdString(),
                              core::experimentToJson(test::smallExperiment(6, 3, 30)).dump());
        app::MainWindow w;
        QVERIFY(w.openExperiment(exp, true));
        QVERIFY(w.startRun(tmp.filePath("run")));
        w.controller()->pause();
        QTRY_COMPARE_WITH_TIMEOUT(w.controller()->state(), app::LearnerController::State::Paused,
                                  30000);
        QCOMPARE(w.statusBar()->currentMessage(), QString("Paused between generations"));
        // Cut or not by the bar's width, the whole message is the bar's tooltip.
        QCOMPARE(w.statusBar()->toolTip(), w.statusBar()->currentMessage());
        w.controller()->stop();
        QCOMPARE(w.controller()->state(), app::LearnerController::State::Idle);
        QCOMPARE(w.statusBar()->currentMessage(), QString());
    }

    void pausedTimeIsNotRunTime() {
        app::LearnerController c;
        c.setStartPaused(true);
        QSignalSpy records(&c, &app::LearnerController::generationFinished);
        QTemporaryDir tmp;
        QString err;
        QVERIFY(c.start(test::smallExperiment(6, 3, 5), tmp.filePath("run"), &err));
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), app::LearnerController::State::Paused, 30000);
        QElapsedTimer clock;
        clock.start();
        QTest::qWait(1500);  // paused before generation 0
        c.stepOne();
        QVERIFY(records.wait(30000));
        QTest::qWait(1500);  // paused after it
        c.stepOne();
        QTRY_COMPARE_WITH_TIMEOUT(int(records.count()), 2, 30000);
        const double wall = clock.elapsed() / 1000.0;
        const double run = records.last().first().value<app::GenerationUpdate>().elapsedSeconds;
        QVERIFY2(wall > 3.0 && run < wall - 2.5,
                 qPrintable(QString("run time %1 s of %2 s on the clock").arg(run).arg(wall)));
        c.stop();
    }

    void fileDialogsStartWhereTheLastOneEnded() {
        QTemporaryDir tmp;
        QVERIFY(QDir(tmp.path()).mkpath("exports-here"));
        QCOMPARE(app::MainWindow::dialogDir("test-kind", "/fallback"), QString("/fallback"));
        app::MainWindow::rememberDialogDir("test-kind", tmp.filePath("exports-here/chart.png"));
        QCOMPARE(app::MainWindow::dialogDir("test-kind", "/fallback"),
                 QDir(tmp.filePath("exports-here")).absolutePath());
        QVERIFY(QDir(tmp.filePath("exports-here")).removeRecursively());
        // A folder that is gone falls back.
        QCOMPARE(app::MainWindow::dialogDir("test-kind", "/fallback"), QString("/fallback"));
        QSettings().remove("dialogs/test-kind");
    }
};

QTEST_MAIN(TestStudioStatus)
#include "test_studio_status.moc"
