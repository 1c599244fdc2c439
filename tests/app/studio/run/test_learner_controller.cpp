// The learner controller (the GUI's worker thread): a small run emits its generation records
// and the chart gains points; pause, step, resume and stop, which leaves no thread; a paced run
// waits for the watched episode; edits to a paused run replay from its run directory; the GUI
// run writes the same curve as the learner.
#include <QAbstractItemModelTester>
#include <QListWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QUrl>

#include <nlohmann/json.hpp>
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/seed_composer.h"
#include "app/studio/player/episode_player.h"
#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/run/population_model.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "core/sim/baselines.h"
#include "editor/rule_set_document.h"
#include "editor/rule_table_view.h"
#include "tests/support/small_experiment.h"

using namespace samuel;

namespace {
core::Experiment small(int generations) {
    return test::smallExperiment(10, 4, generations);
}
}  // namespace

class TestLearnerController : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void editedRuleSetsInAPausedRunReplayFromTheRunDirectory() {
        QTemporaryDir tmp;
        const core::Experiment e = small(4);
        app::LearnerController c;
        QSignalSpy records(&c, &app::LearnerController::generationFinished);
        QSignalSpy done(&c, &app::LearnerController::runFinished);
        QSignalSpy edited(&c, &app::LearnerController::intervened);
        // The chart as the main window wires it: records, and a mark per intervention.
        app::LearningCurveChart chart;
        connect(&c, &app::LearnerController::generationFinished, &chart,
                [&](const app::GenerationUpdate& u) { chart.addRecord(u.record, u.generations); });
        connect(&c, &app::LearnerController::intervened, &chart,
                [&](int g, const QString&) { chart.markIntervention(g); });
        QString err;
        QVERIFY2(c.start(e, tmp.filePath("live"), &err), qPrintable(err));
        QVERIFY(records.wait(30000));  // generation 0 done
        c.pause();
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), app::LearnerController::State::Paused, 30000);
        const int next = records.count();  // the generation evaluated after the resume
        // The best member of the last generation, edited; and a rule set of one's own, added.
        const auto u = records.last().at(0).value<app::GenerationUpdate>();
        const core::MemberSummary& best = u.population.front();
        const QString text = QString::fromStdString(core::printRuleSet(best.ruleSet)) +
                             "IF rear_ir < 5 THEN speed = 5\n";
        c.intervene(text, QString::fromStdString(best.name), "replace");
        c.intervene("IF true THEN speed = 5 AND turn = 0\n", "by hand", "add");
        c.resume();
        QVERIFY(done.wait(60000));
        QCOMPARE(edited.count(), 2);
        QCOMPARE(edited.first().at(0).toInt(), next);
        QCOMPARE(chart.interventions(), (std::vector<int>{next, next}));
        if (const QByteArray shot = qgetenv("SAMUEL_SCREENSHOT"); !shot.isEmpty()) {
            chart.resize(900, 420);
            chart.show();
            QTest::qWait(300);
            chart.grab().save(QString::fromLocal8Bit(shot));
        }
        const auto record =
            core::loadInterventions(tmp.filePath("live/interventions.json").toStdString());
        QCOMPARE(int(record.size()), 2);
        QCOMPARE(record[0].generation, next);
        QCOMPARE(QString::fromStdString(record[0].text), text);
        // Replayed from the run directory's record: the same curve.csv, byte for byte.
        auto replay = [&](const QString& out, bool withEdits) {
            core::Learner l(e, {}, 1);
            if (withEdits)
                for (const auto& iv : record) l.planIntervention(iv);
            core::RunDirectory dir(out.toStdString(), false);
            core::startRun(dir, l);
            while (!l.finished()) dir.record(l, *l.step(), 0);
            QFile f(out + "/curve.csv");
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        };
        QFile live(tmp.filePath("live/curve.csv"));
        QVERIFY(live.open(QIODevice::ReadOnly));
        const QByteArray liveCsv = live.readAll();
        QCOMPARE(replay(tmp.filePath("replay"), true), liveCsv);
        QVERIFY(replay(tmp.filePath("plain"), false) != liveCsv);  // the edits mattered
    }

    void smallRunEmitsRecordsAndTheChartGainsPoints() {
        app::LearnerController c;
        QSignalSpy records(&c, &app::LearnerController::generationFinished);
        QSignalSpy done(&c, &app::LearnerController::runFinished);
        app::LearningCurveChart chart;
        connect(&c, &app::LearnerController::generationFinished, &chart,
                [&](const app::GenerationUpdate& u) { chart.addRecord(u.record, u.generations); });
        QTemporaryDir tmp;
        QString err;
        QVERIFY2(c.start(small(4), tmp.filePath("run"), &err), qPrintable(err));
        QVERIFY(done.wait(60000));
        QCOMPARE(records.count(), 5);  // generations 0..4
        const auto u = records.last().at(0).value<app::GenerationUpdate>();
        QCOMPARE(u.record.generation, 4);
        QCOMPARE(int(u.population.size()), 10);
        QTRY_COMPARE(int(chart.curve().size()), 5);
        QTRY_COMPARE(chart.figurePointCount(), 3);  // generations 0, 2, 4
        QCOMPARE(c.state(), app::LearnerController::State::Finished);
        QVERIFY(QFile::exists(tmp.filePath("run/curve.csv")));
        QVERIFY(QFile::exists(tmp.filePath("run/champion.rules")));
    }

    void pauseResumeAndStop() {
        app::LearnerController c;
        QSignalSpy records(&c, &app::LearnerController::generationFinished);
        QTemporaryDir tmp;
        QString err;
        QVERIFY(c.start(small(40), tmp.filePath("run"), &err));
        QVERIFY(records.wait(30000));
        c.pause();
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), app::LearnerController::State::Paused, 30000);
        const int atPause = int(records.count());
        QTest::qWait(300);
        QCOMPARE(int(records.count()), atPause);  // nothing runs while paused
        c.stepOne();
        QTRY_COMPARE_WITH_TIMEOUT(int(records.count()), atPause + 1, 30000);
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), app::LearnerController::State::Paused, 30000);
        c.resume();
        QCOMPARE(c.state(), app::LearnerController::State::Running);
        QVERIFY(records.wait(30000));
        c.stop();
        QCOMPARE(c.state(), app::LearnerController::State::Idle);
        QVERIFY(!c.hasWorker());
        // The run directory keeps its checkpoint and can be resumed.
        QVERIFY(QFile::exists(tmp.filePath("run/checkpoint.json")));
        const int before = int(records.count());
        QVERIFY2(c.resumeFrom(tmp.filePath("run"), &err), qPrintable(err));
        QVERIFY(records.wait(30000));
        QVERIFY(records.count() > before);
        c.stop();
        QVERIFY(!c.hasWorker());
    }

    void aPacedRunWaitsForTheWatchedEpisode() {
        app::LearnerController c;
        c.setPaced(true);
        QSignalSpy records(&c, &app::LearnerController::generationFinished);
        QSignalSpy done(&c, &app::LearnerController::runFinished);
        QTemporaryDir tmp;
        QString err;
        QVERIFY(c.start(small(4), tmp.filePath("run"), &err));
        QVERIFY(records.wait(30000));
        QTest::qWait(400);
        QCOMPARE(int(records.count()), 1);  // generation 1 waits for the episode
        QCOMPARE(c.state(), app::LearnerController::State::Running);
        c.episodeShown();
        QTRY_COMPARE_WITH_TIMEOUT(int(records.count()), 2, 30000);
        QTest::qWait(400);
        QCOMPARE(int(records.count()), 2);
        c.setPaced(false);  // off again: the run goes on by itself
        QVERIFY(done.wait(60000));
        QCOMPARE(int(records.count()), 5);
    }

    void guiRunWritesTheSameCurveAsTheLearner() {
        QTemporaryDir tmp;
        app::LearnerController c;
        QSignalSpy done(&c, &app::LearnerController::runFinished);
        QString err;
        QVERIFY(c.start(small(3), tmp.filePath("gui"), &err));
        QVERIFY(done.wait(60000));
        core::Learner direct(small(3), {}, 1);
        while (!direct.finished()) direct.step();
        QFile f(tmp.filePath("gui/curve.csv"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll().toStdString(), core::RunDirectory::curveCsv(direct.curve()));
    }
};

QTEST_MAIN(TestLearnerController)
#include "test_learner_controller.moc"
