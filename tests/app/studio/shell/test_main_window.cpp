// The main window: the paper experiment; help menu; fits 1024×640; start paused; watching
// baselines and rules; seed errors; the seed composer; settings that persist; a run fills the
// population table; a bad experiment keeps the current one.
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

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void opensOnThePapersExperiment() {
        app::MainWindow w;
        QCOMPARE(QString::fromStdString(w.experiment().name), QString("paper"));
        QCOMPARE(w.experiment().ga.populationSize, 50);
        QCOMPARE(w.experiment().ga.generations, 50);
        QVERIFY(w.experiment().seedFiles.size() >= 5);
        QCOMPARE(w.controller()->state(), app::LearnerController::State::Idle);
        QVERIFY(!w.player()->trace().steps.empty());  // the best seed is on show at once
    }

    void helpMenuHasGuideShortcutsAndAbout() {
        app::MainWindow w;
        QStringList help;
        for (QAction* a : w.menuBar()->actions())
            if (a->text().remove('&') == "Help")
                for (QAction* h : a->menu()->actions()) help << h->text().remove('&');
        for (const char* want :
             {"Rule language", "User guide", "Keyboard shortcuts", "About Samuel Studio"})
            QVERIFY2(help.contains(want), want);
    }

    void fitsA1024By640Screen() {
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QSize min = w.minimumSizeHint();
        QVERIFY2(min.width() <= 1024 && min.height() <= 640,
                 qPrintable(QString("minimum %1 x %2").arg(min.width()).arg(min.height())));
    }

    void saveAsAlwaysWritesAnExperimentFile() {
        QCOMPARE(app::MainWindow::experimentFileName("/t/x"), QString("/t/x.experiment.json"));
        QCOMPARE(app::MainWindow::experimentFileName("/t/x.json"), QString("/t/x.experiment.json"));
        QCOMPARE(app::MainWindow::experimentFileName("/t/x.experiment.json"),
                 QString("/t/x.experiment.json"));
    }

    void startPausedWaitsBeforeGenerationZeroAndTheStatusBarFollowsTheRun() {
        QTemporaryDir tmp;
        const QString exp = tmp.filePath("small.experiment.json");
        core::writeFileAtomic(exp.toStdString(), core::experimentToJson(small(3)).dump());
        app::MainWindow w;
        QVERIFY(w.openExperiment(exp, true));
        auto* startPaused = w.findChild<QAction*>("startPausedAction");
        QVERIFY(startPaused);
        startPaused->setChecked(true);
        QSignalSpy records(w.controller(), &app::LearnerController::generationFinished);
        QVERIFY(w.startRun(tmp.filePath("run")));
        QTRY_COMPARE_WITH_TIMEOUT(w.controller()->state(), app::LearnerController::State::Paused,
                                  30000);
        QTest::qWait(200);
        QCOMPARE(int(records.count()), 0);  // nothing evaluated yet: generation 0 is next
        // The worker began the run directory (baselines measured there, not on this thread).
        QVERIFY(QFile::exists(tmp.filePath("run/baselines.json")));
        QVERIFY(QFile::exists(tmp.filePath("run/checkpoint.json")));
        // The experiment's baselines reach the chart from their own thread.
        QTRY_VERIFY_WITH_TIMEOUT(!w.chart()->baselines().empty(), 30000);
        // The run directory is a link in the status bar that opens it.
        QCOMPARE(w.runDir(), tmp.filePath("run"));
        auto* link = w.findChild<QLabel*>("runLink");
        QVERIFY(link && link->openExternalLinks());
        QVERIFY(link->text().contains(QUrl::fromLocalFile(tmp.filePath("run")).toString()));
        w.controller()->stepOne();
        QTRY_COMPARE_WITH_TIMEOUT(int(records.count()), 1, 30000);
        QCOMPARE(records.first().first().value<app::GenerationUpdate>().record.generation, 0);
        w.controller()->stop();
        startPaused->setChecked(false);
        // A new experiment: nothing of the old run stays.
        QVERIFY(w.openExperiment(exp, true));
        QVERIFY(w.runDir().isEmpty());
        QVERIFY(link->text().isEmpty());
        QCOMPARE(w.statusBar()->currentMessage(), QString());
    }

    // The Watch box's choices and the --watch texts are one table: every choice's text reads
    // back as that choice; other baselines parse but are not in the box; unknown names fail.
    void watchTargetsReadBackTheirText() {
        using app::WatchTarget;
        for (const WatchTarget::Choice& c : WatchTarget::choices()) {
            QCOMPARE(WatchTarget::parse(c.target.id()), std::optional<WatchTarget>(c.target));
            QVERIFY(!c.label.isEmpty());
        }
        const auto heading = WatchTarget::parse("baseline:heading");
        QVERIFY(heading && heading->kind == WatchTarget::Kind::Baseline);
        QCOMPARE(heading->choiceIndex(), -1);
        QCOMPARE(WatchTarget::parse("champion")->choiceIndex(), 0);
        QVERIFY(!WatchTarget::parse("baseline:nosuch"));
        QVERIFY(!WatchTarget::parse("Champion"));
    }

    void watchingABaselinePlaysItsEpisode() {
        app::MainWindow w;
        const core::Trace seedTrace = w.player()->trace();
        emit w.player()->watchRequested(app::WatchTarget{app::WatchTarget::Kind::Baseline, "gap"});
        const core::Trace& t = w.player()->trace();
        QVERIFY(!t.steps.empty());
        QVERIFY(!(t == seedTrace));
        for (const auto& s : t.steps) QCOMPARE(s.decision.turnRule, -1);  // no rules behind it
        // The same trial as `samuel test --controller gap` trial 0 of stream User.
        const core::Experiment& e = w.experiment();
        const auto seeds = core::trialSeeds(e.masterSeed, core::Stream::User, {0});
        auto gap = core::makeBaseline("gap");
        const core::EpisodeResult r =
            core::runEpisode(e.task, e.testProfile, core::generateLayout(e.task, seeds.layout),
                             *gap, seeds.noise, seeds.decision);
        QCOMPARE(t.result, r);
        // Unknown names change nothing; opening an experiment puts its best seed back on show.
        QVERIFY(!w.watch("baseline:nosuch"));
        QVERIFY(!w.watch("nonsense"));
        QCOMPARE(w.player()->trace().result, r);
        QVERIFY(w.openExperiment(
            QString::fromStdString(core::resourcePath("experiments/paper.experiment.json"))));
        QVERIFY(w.player()->trace() == seedTrace);
    }

    void seedErrorsShowAtOpenAndStartStaysOff() {
        QTemporaryDir tmp;
        const QString rules = tmp.filePath("bad.rules");
        QFile r(rules);
        QVERIFY(r.open(QIODevice::WriteOnly));
        r.write("IF forward_sonr < 3 THEN turn = 20\n");
        r.close();
        const QString exp = tmp.filePath("bad.experiment.json");
        QFile e(exp);
        QVERIFY(e.open(QIODevice::WriteOnly));
        e.write(R"({"name": "bad", "seeds": ["bad.rules"]})");
        e.close();
        app::MainWindow w;
        QVERIFY(w.seedProblems().isEmpty());  // the paper's experiment
        QVERIFY(w.openExperiment(exp, true));
        QCOMPARE(w.seedProblems().size(), 1);
        QVERIFY(w.seedProblems().front().contains("bad.rules:1:4"));
        QAction* start = nullptr;
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text() == "&Start") start = a;
        QVERIFY(start);
        QVERIFY(!start->isEnabled());
        // A good experiment again: Start is back.
        QVERIFY(w.openExperiment(
            QString::fromStdString(core::resourcePath("experiments/paper.experiment.json")), true));
        QVERIFY(w.seedProblems().isEmpty());
        QVERIFY(start->isEnabled());
    }

    void aRuleOfTheWatchedSetOpensTheEditorThere() {
        app::MainWindow w;
        auto* rules = w.player()->findChild<QTableView*>("watchedRules");
        QVERIFY(rules && rules->model()->rowCount() >= 3);
        QSignalSpy asked(w.player(), &app::EpisodePlayer::editRequested);
        emit rules->doubleClicked(rules->model()->index(2, 1));
        QCOMPARE(asked.count(), 1);
        QCOMPARE(asked.first().at(2).toInt(), 2);
        app::RuleEditorWindow* ed = nullptr;
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* e = qobject_cast<app::RuleEditorWindow*>(top)) ed = e;
        QVERIFY(ed);
        ed->setAskBeforeDiscarding(false);
        QCOMPARE(ed->table()->currentRow(), 2);
        QCOMPARE(ed->document()->ruleCount(), rules->model()->rowCount());
        ed->close();
    }

    void seedComposerListsMeasuresWeighsAndReorders() {
        app::MainWindow w;
        app::SeedComposer* c = w.seedComposer();
        QAbstractItemModelTester tester(c->table()->model(),
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        QSignalSpy measured(c, &app::SeedComposer::measured);
        QTemporaryDir tmp;
        const QString path = tmp.filePath("small.experiment.json");
        core::writeFileAtomic(path.toStdString(), core::experimentToJson(small(2)).dump());
        QVERIFY(w.openExperiment(path, true));
        const int seeds = int(w.experiment().seedFiles.size());
        QCOMPARE(c->table()->rowCount(), seeds);
        // Each seed's success on the experiment's test trials, measured off the GUI thread.
        QVERIFY(measured.wait(30000));
        const core::RuleSet best = core::loadRuleSet(w.experiment().seedFiles.front());
        const double ref = core::testOnTrials(w.experiment(), best, core::Stream::TestLayout200,
                                              w.experiment().protocol.finalTrials)
                               .successRate();
        QCOMPARE(c->successOf(0), ref);
        // Generation 0 previewed: every member, seeds first.
        QCOMPARE(c->preview()->count(), 10);
        QVERIFY(c->preview()->item(0)->text().contains("seed dodge-and-seek"));
        // A weight gives the best seed most of the variants; the experiment keeps the weights.
        c->setWeight(0, 4);
        QCOMPARE(w.experiment().seedWeights.size(), std::size_t(seeds));
        const auto variants =
            core::variantsPerSeed(std::size_t(seeds), 10, w.experiment().seedWeights);
        QCOMPARE(c->table()->item(0, app::SeedComposer::Variants)->text().toInt(), variants[0]);
        int ofBest = 0;
        for (int i = 0; i < c->preview()->count(); ++i)
            ofBest += c->preview()->item(i)->text().contains("variant of dodge-and-seek");
        QCOMPARE(ofBest, variants[0]);
        QVERIFY(core::experimentToJson(w.experiment()).contains("seed_weights"));
        // Reorder: the list and the weights move together.
        const std::string first = w.experiment().seedFiles[0];
        c->moveRow(0, 2);
        QCOMPARE(w.experiment().seedFiles[2], first);
        QCOMPARE(w.experiment().seedWeights[2], 4.0);
        // A seed with an error: listed with its problem, and Start is off until it goes.
        const QString bad = tmp.filePath("bad.rules");
        core::writeFileAtomic(bad.toStdString(), "IF forward_sonr < 3 THEN turn = 5\n");
        c->addFiles({bad});
        QCOMPARE(c->table()->rowCount(), seeds + 1);
        QVERIFY(c->table()->item(seeds, app::SeedComposer::Problems)->text().contains("1:4"));
        QVERIFY(!w.seedProblems().isEmpty());
        c->removeRow(seeds);
        QVERIFY(w.seedProblems().isEmpty());
        QCOMPARE(int(w.experiment().seedFiles.size()), seeds);
    }

    void threadsAndPaceAreSettingsThatPersist() {
        QSettings().setValue("run/threads", 1);
        QSettings().setValue("run/paced", true);
        {
            app::MainWindow w;
            QCOMPARE(w.controller()->threads(), 1);
            QVERIFY(w.controller()->paced());
            auto* paced = w.findChild<QAction*>("pacedAction");
            QVERIFY(paced && paced->isChecked());
            QVERIFY(w.findChild<QAction*>("threadsAction"));
            paced->setChecked(false);
            QVERIFY(!w.controller()->paced());
        }
        QCOMPARE(QSettings().value("run/paced").toBool(), false);
        QSettings().remove("run/threads");
        QSettings().remove("run/paced");
    }

    void windowRunFillsThePopulationTable() {
        app::MainWindow w;
        w.show();
        QTemporaryDir tmp;
        QSignalSpy done(w.controller(), &app::LearnerController::runFinished);
        QVERIFY(w.openExperiment(QString::fromStdString(
            core::resourcePath("experiments/paper.experiment.json").string())));
        // Shrink the run through an experiment file of its own.
        const QString path = tmp.filePath("small.experiment.json");
        core::writeFileAtomic(path.toStdString(), core::experimentToJson(small(2)).dump());
        QVERIFY(w.openExperiment(path));
        QVERIFY(w.startRun(tmp.filePath("run")));
        QVERIFY(done.wait(60000));
        QTRY_COMPARE(w.populationModel()->rowCount(), 10);
        QTRY_COMPARE(w.chart()->figurePointCount(), 2);
        QAbstractItemModelTester tester(w.populationModel(),
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        // Any member saves as a rule file that reads back as that very rule set.
        const core::MemberSummary* m = w.populationModel()->member(3);
        const QString saved = tmp.filePath("member.rules");
        QVERIFY(w.saveRuleSetAs(m->ruleSet, QString::fromStdString(m->name), saved));
        const core::ParseResult back = core::parseRuleFile(saved.toStdString());
        QVERIFY(back.ok());
        QCOMPARE(back.ruleSet, m->ruleSet);
        QVERIFY(!w.player()->trace().steps.empty());
        w.close();
    }

    void badExperimentKeepsTheCurrentOne() {
        app::MainWindow w;
        QTemporaryDir tmp;
        const QString path = tmp.filePath("bad.experiment.json");
        core::writeFileAtomic(path.toStdString(), R"({"ga": {"populaton": 3}})");
        QVERIFY(!w.openExperiment(path, true));
        QCOMPARE(QString::fromStdString(w.experiment().name), QString("paper"));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
