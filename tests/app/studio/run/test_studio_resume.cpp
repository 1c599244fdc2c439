// Resuming in the studio: the worker reads the checkpoint (not the GUI thread) and the window
// shows what the run is and how far it got; a finished run reopens at 100 %, a folder that is
// not a run and a damaged checkpoint are refused with what is wrong.
#include <QLabel>
#include <QProgressBar>
#include <QTemporaryDir>
#include <QtTest>

#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "tests/support/small_experiment.h"

using namespace samuel;

class TestStudioResume : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aFinishedRunReopensComplete() {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath("run");
        {
            app::LearnerController c;
            QSignalSpy done(&c, &app::LearnerController::runFinished);
            QString err;
            QVERIFY(c.start(test::smallExperiment(6, 3, 4), dir, &err));
            QVERIFY(done.wait(60000));
        }
        app::MainWindow w;
        QSignalSpy resumed(w.controller(), &app::LearnerController::resumed);
        QVERIFY(w.resumeRun(dir));
        QVERIFY(resumed.wait(30000));
        const auto run = resumed.first().first().value<app::ResumedRun>();
        QVERIFY(run.finished);
        QCOMPARE(int(run.curve.size()), 5);
        auto* progress = w.findChild<QProgressBar*>("runProgress");
        QVERIFY(progress);
        QCOMPARE(progress->value(), progress->maximum());
        QTRY_COMPARE_WITH_TIMEOUT(w.findChild<QLabel*>("generationLabel")->text(),
                                  QString("Finished: 4 generations"), 60000);
        QCOMPARE(w.chart()->figurePointCount(), 3);  // generations 0, 2 and 4
        QCOMPARE(w.runDir(), dir);
        // The title names the experiment; Qt adds the application's name once, itself.
        QVERIFY2(!w.windowTitle().contains("Samuel Studio"), qPrintable(w.windowTitle()));
        QVERIFY(w.windowTitle().startsWith(QString::fromStdString(run.experiment.name)));
    }

    void notARunOrADamagedCheckpointIsRefusedWithTheReason() {
        QTemporaryDir tmp;
        app::LearnerController c;
        QString err;
        QVERIFY(!c.resumeFrom(tmp.path(), &err));
        QVERIFY2(err.contains("no checkpoint.json"), qPrintable(err));
        core::writeFileAtomic(tmp.filePath("checkpoint.json").toStdString(), "{\"format\": 3,");
        QSignalSpy failed(&c, &app::LearnerController::failed);
        QVERIFY(c.resumeFrom(tmp.path(), &err));
        QVERIFY(failed.wait(30000));
        const QString why = failed.first().first().toString();
        QVERIFY2(why.contains("checkpoint.json"), qPrintable(why));
        QCOMPARE(c.state(), app::LearnerController::State::Idle);
    }
};

QTEST_MAIN(TestStudioResume)
#include "test_studio_resume.moc"
