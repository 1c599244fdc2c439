// The Studio says what holds: a past run opens whole and read-only, a stopped run says it
// stopped, its time survives a resume, the time left counts the waits for the watched episode,
// flags beat remembered toggles, --help needs no display, a small screen keeps all parts
// usable, saved seeds stay.
#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QProcess>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/player/episode_player.h"
#include "app/studio/robot/robot_panel.h"
#include "app/studio/run/expectation.h"
#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/run/population_model.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "editor/rule_set_document.h"
#include "tests/support/small_experiment.h"

using namespace samuel;

namespace {
// A finished run made headless, as `samuel learn` makes it; `elapsedPer` seconds of run time
// are logged for each generation.
void makeRun(const QString& dir, const core::Experiment& e, double elapsedPer = 0.01,
             int stopAfter = -1) {
    core::RunDirectory out(dir.toStdString(), false);
    core::Learner l(e, {}, 2);
    core::startRun(out, l);
    double t = 0;
    while (!l.finished() && l.generation() != stopAfter) {
        const auto rec = l.step();
        t += elapsedPer;
        out.record(l, *rec, t);
    }
    out.flush(l);
    if (l.finished()) out.finish(l, 20);
}

QLabel* label(app::MainWindow& w, const char* name) {
    return w.findChild<QLabel*>(name);
}

// The legend holds the run's own series, each name whole in its share of the row.
void legendNamesFit(app::MainWindow& w) {
    QLegend* legend = w.chart()->chart()->legend();
    const QFontMetrics fm(legend->font());
    QList<QLegendMarker*> shown;
    auto visibleMarkers = [&] {
        shown.clear();
        for (QLegendMarker* m : legend->markers())
            if (m->isVisible()) shown << m;
        return !shown.isEmpty();
    };
    // Laid out on a posted event: under load it may not have run yet.
    QTRY_VERIFY2_WITH_TIMEOUT(visibleMarkers(),
                              qPrintable(QString("%1 markers, legend shown: %2")
                                             .arg(legend->markers().size())
                                             .arg(legend->isVisible())),
                              10000);
    for (QLegendMarker* m : shown)
        QVERIFY2(fm.horizontalAdvance(m->label()) + 2 * fm.height() <=
                     legend->geometry().width() / shown.size(),
                 qPrintable(QString("'%1' in %2 px")
                                .arg(m->label())
                                .arg(legend->geometry().width() / shown.size())));
}
}  // namespace

class TestStudioTruth : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aFinishedRunOpensWholeAndReadOnly() {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath("run");
        makeRun(dir, test::smallExperiment(6, 3, 4));
        app::MainWindow w;
        QSignalSpy shown(&w, &app::MainWindow::runShown);
        QSignalSpy failed(&w, &app::MainWindow::runOpenFailed);
        QVERIFY(w.openRun(dir, false, true));
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() + failed.count() > 0, 30000);
        QVERIFY2(failed.isEmpty(), qPrintable(failed.value(0).value(0).toString()));
        // Not resumed: nothing runs, and the run's files are as they were.
        QVERIFY(!w.controller()->isActive());
        QVERIFY(w.showingPastRun());
        // The last generation's population with its statistics.
        QCOMPARE(w.populationModel()->rowCount(), 6);
        QVERIFY(w.populationModel()->member(0)->trials == 3);
        // The champion on disk is the one watched and opened in the editor.
        const core::RuleSet champion = core::loadRuleSet((dir + "/champion.rules").toStdString());
        bool watchingChampion = false;
        for (QLabel* l : w.player()->findChildren<QLabel*>())
            watchingChampion |= l->text().startsWith("Champion from generation");
        QVERIFY2(watchingChampion, "the room view plays the champion");
        // And it is what Deploy sends, named with its file, generation and simulated score.
        const auto& d = w.robotPanel()->deployable();
        QVERIFY2(d.has_value(), "a past run's champion is deployable");
        QCOMPARE(core::printRuleSet(d->rules), core::printRuleSet(champion));
        QCOMPARE(QFileInfo(d->file).fileName(), QString("champion.rules"));
        QVERIFY2(
            w.robotPanel()->deployableText().contains(QString("generation %1").arg(d->generation)),
            qPrintable(w.robotPanel()->deployableText()));
        QAction* edit = nullptr;
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text().remove('&') == "Open the champion in the editor") edit = a;
        QVERIFY(edit);
        edit->trigger();
        app::RuleEditorWindow* ed = nullptr;
        for (auto* e : w.findChildren<app::RuleEditorWindow*>()) ed = e;
        QVERIFY2(ed, "the champion opens in the editor");
        QCOMPARE(ed->document()->ruleSet().rules.size(), champion.rules.size());
        QVERIFY2(!ed->isWindowModified(), "an untouched champion is no unsaved change");
        ed->close();
        QVERIFY(label(w, "generationLabel")->text().startsWith("Finished"));
        QVERIFY2(w.statusBar()->currentMessage().contains("champion from generation"),
                 qPrintable(w.statusBar()->currentMessage()));
        // A finished run has nothing to continue.
        QAction* cont = w.findChild<QAction*>("continueRunAction");
        QVERIFY(cont && !cont->isEnabled());
    }

    void withoutAChampionNothingIsDeployed() {
        app::MainWindow w;  // the paper's experiment, no run yet
        QVERIFY(!w.robotPanel()->deployable().has_value());
        QVERIFY2(w.robotPanel()->deployableText().contains("Nothing to deploy"),
                 qPrintable(w.robotPanel()->deployableText()));
    }

    void aStoppedRunSaysSoAndContinuesOnRequest() {
        QTemporaryDir tmp;
        const QString exp = tmp.filePath("small.experiment.json");
        core::writeFileAtomic(exp.toStdString(),
                              core::experimentToJson(test::smallExperiment(6, 3, 40)).dump());
        app::MainWindow w;
        QVERIFY(w.openExperiment(exp, true));
        QSignalSpy gens(w.controller(), &app::LearnerController::generationFinished);
        QVERIFY(w.startRun(tmp.filePath("run")));
        QTRY_VERIFY_WITH_TIMEOUT(gens.count() >= 2, 30000);
        w.controller()->stop();
        const QString state = label(w, "generationLabel")->text();
        QVERIFY2(state.startsWith("Stopped at generation"), qPrintable(state));
        for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
            QVERIFY2(!l->text().contains("left"), qPrintable(l->text()));
        QAction* cont = w.findChild<QAction*>("continueRunAction");
        QVERIFY(cont && cont->isEnabled());
        cont->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(w.controller()->state(), app::LearnerController::State::Finished,
                                  60000);
        QTRY_VERIFY(label(w, "generationLabel")->text().startsWith("Finished"));
    }

    void runTimeSurvivesAResume() {
        QTemporaryDir tmp;
        const QString dir = tmp.filePath("run");
        // Ten generations logged at 100 s each: a resume goes on from 1000 s.
        makeRun(dir, test::smallExperiment(6, 3, 14), 100.0, 10);
        QCOMPARE(core::RunDirectory::loggedElapsed(dir.toStdString(), 9), 1000.0);
        app::LearnerController c;
        QSignalSpy gens(&c, &app::LearnerController::generationFinished);
        QString err;
        QVERIFY(c.resumeFrom(dir, &err));
        QVERIFY(gens.wait(30000));
        const auto u = gens.first().first().value<app::GenerationUpdate>();
        QCOMPARE(u.record.generation, 10);
        QVERIFY2(u.elapsedSeconds >= 1000.0 && u.elapsedSeconds < 1100.0,
                 qPrintable(QString::number(u.elapsedSeconds)));
        QVERIFY(u.sessionSeconds < 100.0);  // this session's own time
        c.stop();
    }

    void waitsForTheWatchedEpisodeCountInTheTimeLeft() {
        app::LearnerController c;
        c.setPaced(true);
        QSignalSpy gens(&c, &app::LearnerController::generationFinished);
        QTemporaryDir tmp;
        QString err;
        QVERIFY(c.start(test::smallExperiment(6, 3, 3), tmp.filePath("run"), &err));
        QVERIFY(gens.wait(30000));
        QTest::qWait(1500);  // the watched episode takes its time
        c.episodeShown();
        QVERIFY(gens.wait(30000));
        const auto u = gens.last().first().value<app::GenerationUpdate>();
        // The wait is no run time, but it is what the next generations will take too.
        QVERIFY2(
            u.sessionSeconds > 1.4 && u.elapsedSeconds < u.sessionSeconds - 1.2,
            qPrintable(
                QString("%1 s run, %2 s session").arg(u.elapsedSeconds).arg(u.sessionSeconds)));
        c.stop();
    }

    void runFromTheCommandLineIgnoresARememberedStartPaused() {
        QTemporaryDir tmp;
        QVERIFY(QDir(tmp.path()).mkpath("config/SamuelStudio"));
        {
            std::ofstream conf(
                tmp.filePath("config/SamuelStudio/samuel-studio.conf").toStdString());
            conf << "[run]\nstartPaused=true\npaced=true\n";
        }
        const QString exp = tmp.filePath("small.experiment.json");
        core::writeFileAtomic(exp.toStdString(),
                              core::experimentToJson(test::smallExperiment(6, 3, 3)).dump());
        QProcess studio;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("XDG_CONFIG_HOME", tmp.filePath("config"));
        env.insert("XDG_DATA_HOME", tmp.filePath("data"));
        env.insert("QT_QPA_PLATFORM", "offscreen");
        studio.setProcessEnvironment(env);
        studio.start(SAMUEL_STUDIO_BIN,
                     {"--run", exp, "--out", tmp.filePath("run"), "--exit-when-done"});
        QVERIFY(studio.waitForStarted());
        const bool ended = studio.waitForFinished(90000);
        if (!ended) studio.kill();
        QVERIFY2(ended, "--exit-when-done waited for a person");
        QCOMPARE(studio.exitCode(), 0);
        QVERIFY(QFile::exists(tmp.filePath("run/summary.json")));
        // The remembered toggle is still there for the next session.
        QSettings s(tmp.filePath("config/SamuelStudio/samuel-studio.conf"), QSettings::IniFormat);
        QCOMPARE(s.value("run/startPaused").toBool(), true);
    }

    void helpNeedsNoDisplay() {
        QProcess studio;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.remove("QT_QPA_PLATFORM");
        studio.setProcessEnvironment(env);
        studio.start(SAMUEL_STUDIO_BIN, {"--help"});
        QVERIFY(studio.waitForFinished(30000));
        QCOMPARE(studio.exitStatus(), QProcess::NormalExit);
        QCOMPARE(studio.exitCode(), 0);
        const QString out = studio.readAllStandardOutput();
        QVERIFY2(out.contains("--open") && out.contains("--paused"), qPrintable(out));
    }

    void everyPartIsUsableAt1024x700() {
        app::MainWindow w;
        w.resize(1024, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.showRobotPanel();
        QTest::qWait(300);
        // The panel never pushes the window past the screen: it gets a window of its own.
        QCOMPARE(w.width(), 1024);
        QVERIFY(w.robotDock()->isVisible());
        QVERIFY(w.robotDock()->isFloating());
        QVERIFY(w.minimumSizeHint().width() <= 1024);
        // Nothing on the panel, the tool bar or the status bar is cut.
        QList<QWidget*> parts = w.robotDock()->findChildren<QWidget*>();
        for (QToolBar* t : w.findChildren<QToolBar*>()) parts += t->findChildren<QWidget*>();
        for (QWidget* p : parts) {
            auto* l = qobject_cast<QLabel*>(p);
            auto* b = qobject_cast<QAbstractButton*>(p);
            if (!p->isVisible() || !(l || b) || (l && (l->wordWrap() || l->text().isEmpty())))
                continue;
            QVERIFY2(p->width() >= p->sizeHint().width() - 2,
                     qPrintable(QString("'%1' is %2 px of the %3 it needs")
                                    .arg(l ? l->text() : b->text())
                                    .arg(p->width())
                                    .arg(p->sizeHint().width())));
        }
        w.robotDock()->hide();
    }

    void theChartNamesWhatItDrawsAndTheMeasuredBand() {
        app::MainWindow w;  // opens the paper's experiment
        w.resize(1024, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(w.chart()->expectation().has_value(), "the paper's experiment has a band");
        QVERIFY(w.chart()->expectation()->runs >= 5);
        QVERIFY(w.chart()->referenceLabels().join(" ").contains("93.5"));
        legendNamesFit(w);
        // And after a past run opens (its interventions, curve and baselines redone).
        QTemporaryDir tmp;
        makeRun(tmp.filePath("run"), test::smallExperiment(6, 3, 4));
        QSignalSpy shown(&w, &app::MainWindow::runShown);
        QVERIFY(w.openRun(tmp.filePath("run"), false, true));
        QVERIFY(shown.wait(30000));
        QTest::qWait(100);
        legendNamesFit(w);
        // A changed experiment is not the one measured.
        core::Experiment e = w.experiment();
        e.ga.populationSize = 7;
        QVERIFY(!app::findExpectation(e).has_value());
    }

    void savedExperimentsKeepTheirSeedsBesideThem() {
        QTemporaryDir tmp;
        QVERIFY(QDir(tmp.path()).mkpath("exp/seeds"));
        const std::string seed = tmp.filePath("exp/seeds/mine.rules").toStdString();
        core::writeFileAtomic(seed, "IF range < 100 THEN speed = 5\n");
        core::Experiment e = test::smallExperiment(6, 3, 3);
        e.seedFiles = {seed};
        const nlohmann::json j = core::experimentToJson(e, tmp.filePath("exp").toStdString());
        QCOMPARE(j.at("seeds").at(0).get<std::string>(), std::string("seeds/mine.rules"));
        core::writeFileAtomic(tmp.filePath("exp/x.experiment.json").toStdString(), j.dump());
        const core::Experiment back =
            core::loadExperiment(tmp.filePath("exp/x.experiment.json").toStdString());
        QCOMPARE(std::filesystem::path(back.seedFiles.at(0)), std::filesystem::path(seed));
    }
};

QTEST_MAIN(TestStudioTruth)
#include "test_studio_truth.moc"
