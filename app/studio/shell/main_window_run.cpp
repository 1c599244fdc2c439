// The main window's runs: start, resume, generations as they arrive, what the room view watches.
#include "app/studio/shell/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QThread>
#include <QToolBar>
#include <QUrl>
#include <QVBoxLayout>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/robot/robot_client.h"
#include "app/studio/common/export_size_dialog.h"
#include "app/studio/common/notice.h"
#include "app/studio/common/rule_reference_dialog.h"
#include "app/studio/edit/experiment_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/seed_composer.h"
#include "app/studio/measure/compare_learners_window.h"
#include "app/studio/player/episode_player.h"
#include "app/studio/robot/robot_panel.h"
#include "app/studio/run/instruments_panel.h"
#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/run/past_run.h"
#include "app/studio/run/population_model.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "simview/room_view.h"

namespace samuel::app {

bool MainWindow::showingPastRun() const {
    using P = RunState::Phase;
    return run_.phase == P::Stopped || run_.phase == P::Finished || run_.phase == P::Failed;
}

void MainWindow::setRunState(const RunState& s) {
    using P = RunState::Phase;
    // A message about how the run began ("A new run of …") is over once it ends.
    if (s.phase != run_.phase && (s.phase == P::Stopped || s.phase == P::Failed))
        statusBar()->clearMessage();
    run_ = s;
    render();
}

bool MainWindow::startRun(const QString& outDir) {
    if (!seedProblems_.isEmpty()) {
        warn(this, "Cannot start the run",
             "The seed rule sets have errors:\n\n" + seedProblems_.mid(0, 12).join("\n"));
        return false;
    }
    const QString dir = outDir.isEmpty()
                            ? defaultRunDir() + "/" + QString::fromStdString(experiment_.name) +
                                  "-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss")
                            : outDir;
    QString error;
    if (!controller_->start(experiment_, dir, &error)) {
        warn(this, "Cannot start the run", error);
        return false;
    }
    // A new run: nothing of a run on show before stays (no population, no champion to
    // deploy, no curve), and the room shows the seed until the run has a champion.
    runSession_ = controller_->session();
    chart_->setTestTrials(experiment_.protocol.finalTrials);
    chart_->setCurve({}, experiment_.ga.generations);
    chart_->setInterventions({});
    haveUpdate_ = false;
    population_->setPopulation({}, 0);
    instruments_->clear();
    if (!watchingBaseline_) showFirstSeed();
    showRunDir(dir);
    setRunState(runstate::started(dir, experiment_.ga.generations));
    statusBar()->showMessage(
        QString("A new run of '%1' into %2").arg(QString::fromStdString(experiment_.name), dir),
        8000);
    return true;
}

bool MainWindow::openRun(const QString& dir, bool thenContinue, bool quiet) {
    quietOpen_ = quiet;
    if (isLive(run_)) {
        statusBar()->showMessage("Stop the run first: one run is on show at a time", 6000);
        return false;
    }
    const RunState before = run_;
    RunState opening = run_;
    opening.phase = RunState::Phase::Opening;
    setRunState(opening);
    openJob_.start([this, dir, thenContinue, before](const std::atomic<bool>& cancel) {
        std::optional<PastRun> p;
        QString error;
        try {
            p = readPastRun(dir);
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        if (cancel) return;
        QMetaObject::invokeMethod(
            this,
            [this, p = std::move(p), error, thenContinue, before] {
                if (p) return showPastRun(*p, thenContinue);
                setRunState(before);  // what was on show stays
                emit runOpenFailed(error);
                if (!quietOpen_) warn(this, "Cannot open the run", error);
            },
            Qt::QueuedConnection);
    });
    return true;
}

void MainWindow::showPastRun(const PastRun& p, bool thenContinue) {
    if (isLive(run_)) return;  // a run started while the files were read
    setExperiment(p.run.experiment, {});
    chart_->setTestTrials(p.run.experiment.protocol.finalTrials);
    chart_->setCurve(p.run.curve, p.run.experiment.ga.generations);
    chart_->setInterventions(p.run.interventionGenerations);
    if (p.last) {
        last_ = *p.last;
        haveUpdate_ = true;
        showGeneration(last_);
        watch(WatchTarget{});  // the champion, as a live run would show it
    }
    showRunDir(p.dir);
    setRunState(runstate::opened(p.dir, p.run.generation - 1, p.run.experiment.ga.generations,
                                 p.run.finished, p.run.elapsedSeconds,
                                 p.last ? p.last->champion.generation : -1));
    statusBar()->showMessage(
        p.championLine.isEmpty()
            ? QString("Opened %1 read-only%2")
                  .arg(p.dir, p.run.finished ? "" : ": Run → Continue this run goes on with it")
            : "Read-only: " + p.championLine,
        0);
    emit runShown(p.dir);
    if (thenContinue && !p.run.finished) resumeRun(p.dir);
}

bool MainWindow::resumeRun(const QString& dir) {
    // The worker reads the checkpoint (a long run's is large) and reports back: onResumed.
    QString error;
    if (!controller_->resumeFrom(dir, &error)) {
        warn(this, "Cannot resume", error);
        return false;
    }
    runSession_ = controller_->session();
    // What is on show stays when it is this run (Continue this run); else nothing of
    // another run does.
    if (run_.runDir != dir) {
        haveUpdate_ = false;
        population_->setPopulation({}, 0);
        instruments_->clear();
        run_ = RunState{};
        run_.generations = experiment_.ga.generations;
    }
    showRunDir(dir);
    setRunState(runstate::continuing(run_, dir));
    return true;
}

void MainWindow::onResumed(const ResumedRun& r) {
    if (!haveUpdate_) {
        // Nothing of this run is on show yet: its experiment and curve.
        const RunState s = run_;
        setExperiment(r.experiment, {});
        run_ = s;
        showRunDir(controller_->runDirectory());
    }
    chart_->setTestTrials(r.experiment.protocol.finalTrials);
    chart_->setCurve(r.curve, r.experiment.ga.generations);
    chart_->setInterventions(r.interventionGenerations);
    setRunState(runstate::resumed(run_, r));
}

void MainWindow::pauseRun() {
    controller_->pause();
    setRunState(runstate::pauseAsked(run_));
}

void MainWindow::resumePausedRun() {
    controller_->resume();  // stateChanged(Running) folds in
}

void MainWindow::stepRun() {
    controller_->stepOne();
}

void MainWindow::stopRun() {
    controller_->stop();  // waits for the worker; stateChanged(Idle) folds in
    setRunState(runstate::stopped(run_));
}

void MainWindow::showGeneration(const GenerationUpdate& u) {
    population_->setPopulation(u.population, u.record.generation);
    instruments_->setUpdate(u);
}

void MainWindow::onGeneration(const GenerationUpdate& u) {
    // A report of a run no longer on show (another experiment or run was opened since).
    if (u.session != runSession_) return;
    const bool first = !haveUpdate_;
    last_ = u;
    haveUpdate_ = true;
    chart_->addRecord(u.record, u.generations);
    showGeneration(u);
    // After a stop this folds the last generation in: "Stopped at generation N".
    setRunState(runstate::generationDone(run_, u));
    if (isLive(run_) && u.champion.generation >= 0 &&
        u.champion.generation != lastDeployedChampion_) {
        lastDeployedChampion_ = u.champion.generation;
        if (const auto d = deployableChampion()) robot_->championChanged(*d);
    }
    // Follow the champion when it changes, unless the user is watching a chosen member;
    // an unchanged champion keeps playing where it is.
    if (!watchingBaseline_ &&
        (first || (selectedRow_ < 0 && u.champion.generation != watchedChampion_)))
        watch(WatchTarget{});
}

bool MainWindow::watch(const QString& what) {
    const std::optional<WatchTarget> target = WatchTarget::parse(what);
    if (target) watch(*target);
    return target.has_value();
}

void MainWindow::watch(const WatchTarget& what) {
    using Kind = WatchTarget::Kind;
    if (what.kind == Kind::Baseline) {
        const QString name = QString::fromStdString(what.baseline);
        // A fixed reference: it stays on show until the user picks something else.
        watchingBaseline_ = true;
        player_->setWatchChoice(what);
        player_->watchBaseline(
            what.baseline,
            QString("Baseline '%1': a hand-coded reactive controller, no rules").arg(name));
        return;
    }
    watchingBaseline_ = false;
    player_->setWatchChoice(what);
    if (!haveUpdate_) return;  // the seed stays on show; the first generation follows
    if (what.kind == Kind::Selected) {
        if (const core::MemberSummary* m = population_->member(selectedRow_))
            player_->watch(m->ruleSet, QString("%1 (fitness %2)")
                                           .arg(QString::fromStdString(m->name))
                                           .arg(m->fitness, 0, 'f', 3));
        return;
    }
    selectedRow_ = what.kind == Kind::Champion ? -1 : selectedRow_;
    if (what.kind == Kind::Champion && last_.champion.generation >= 0) {
        watchedChampion_ = last_.champion.generation;
        player_->watch(last_.champion.rules,
                       QString("Champion from generation %1 (%2 % on test trials)")
                           .arg(last_.champion.generation)
                           .arg(100 * last_.champion.successRate, 0, 'f', 1));
    } else if (!last_.population.empty()) {
        const auto& m = last_.population.front();
        player_->watch(m.ruleSet, QString("Best of generation %1: %2")
                                      .arg(last_.record.generation)
                                      .arg(QString::fromStdString(m.name)));
    }
}

bool MainWindow::watchPolicyFile(const QString& path, bool quiet) {
    try {
        const core::MlpPolicy p = core::loadPolicy(path.toStdString());
        watchingBaseline_ = true;  // a fixed reference, like a baseline
        QString name = QFileInfo(path).fileName();
        name.chop(name.endsWith(".policy.json") ? 12 : 0);
        player_->watchPolicy(p,
                             QString("Policy %1 (%2 inputs)")
                                 .arg(name)
                                 .arg(QString::fromUtf8(core::policyInputsName(p.inputs).data())));
        return true;
    } catch (const std::exception& e) {
        if (!quiet) warn(this, "Cannot watch the policy", QString::fromStdString(e.what()));
        return false;
    }
}

CompareLearnersWindow* MainWindow::compareLearners(const QStringList& dirs) {
    if (!compare_) {
        compare_ = new CompareLearnersWindow(this);
        compare_->setAttribute(Qt::WA_DeleteOnClose, false);
    }
    QStringList problems;
    for (const QString& d : dirs) {
        QString error;
        if (!compare_->addRun(d, &error)) problems << error;
    }
    compare_->show();
    compare_->raise();
    if (!problems.isEmpty()) warn(compare_, "Some runs could not be read", problems.join("\n"));
    return compare_;
}

void MainWindow::render() {
    const RunState& s = run_;
    generationLabel_->setText(statusText(s));
    timeLabel_->setText(timeText(s));
    progress_->setRange(0, s.generations + 1);
    progress_->setValue(progressValue(s));
    const RunActions a = runActions(s, seedProblems_.isEmpty());
    startAct_->setEnabled(a.start);
    pauseAct_->setEnabled(a.pause);
    resumeAct_->setEnabled(a.resume);
    stepAct_->setEnabled(a.step);
    stopAct_->setEnabled(a.stop);
    continueAct_->setEnabled(a.continueRun);
    for (QAction* x : {newAct_, openAct_, settingsAct_, seedsAct_, resumeDirAct_, openRunAct_})
        x->setEnabled(a.files);
    recentMenu_->setEnabled(a.files);
    composer_->setEditable(a.files);
    player_->setAutoPlay(isLive(s));
    // Qt appends the application's display name ("… — Samuel Studio") itself.
    setWindowTitle(titleText(s, QString::fromStdString(experiment_.name)) + "[*]");
    static const QString pausedText = "Paused between generations";
    if (s.phase == RunState::Phase::Paused)
        statusBar()->showMessage(pausedText, 0);
    else if (statusBar()->currentMessage() == pausedText)
        statusBar()->clearMessage();  // after Stop the pause is over too
    updateDeployable();
}

QString MainWindow::defaultRunDir() const {
    const QString base =
        QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/runs";
    QDir().mkpath(base);
    return base;
}

void MainWindow::showRunDir(const QString& dir) {
    runDir_ = dir;
    if (dir.isEmpty()) {
        robot_->setRunDirectory({});
        runLink_->clear();
        runLink_->setToolTip({});
        return;
    }
    // A link that opens the folder; the label shows its name, the tooltip the whole path.
    runLink_->setText(QString("<a href=\"%1\">%2</a>")
                          .arg(QUrl::fromLocalFile(dir).toString(), QFileInfo(dir).fileName()));
    runLink_->setToolTip("Open the run directory " + QDir::toNativeSeparators(dir));
    robot_->setRunDirectory(dir);  // deploys are saved with the run
}

}  // namespace samuel::app
