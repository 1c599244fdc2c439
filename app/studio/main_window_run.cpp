// The main window's runs: start, resume, generations as they arrive, what the room view watches.
#include "app/studio/main_window.h"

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
#include <QMessageBox>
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
#include "app/studio/compare_learners_window.h"
#include "app/studio/episode_player.h"
#include "app/studio/experiment_dialog.h"
#include "app/studio/export_size_dialog.h"
#include "app/studio/instruments_panel.h"
#include "app/studio/learning_curve_chart.h"
#include "app/studio/past_run.h"
#include "app/studio/population_model.h"
#include "app/studio/robot_panel.h"
#include "app/studio/rule_editor_window.h"
#include "app/studio/rule_reference_dialog.h"
#include "app/studio/seed_composer.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "simview/room_view.h"

namespace samuel::app {

namespace {
QString clock(double s) {
    const int t = int(s + 0.5);
    return t >= 3600 ? QString("%1:%2:%3")
                           .arg(t / 3600)
                           .arg(t / 60 % 60, 2, 10, QChar('0'))
                           .arg(t % 60, 2, 10, QChar('0'))
                     : QString("%1:%2").arg(t / 60).arg(t % 60, 2, 10, QChar('0'));
}
}  // namespace

bool MainWindow::startRun(const QString& outDir) {
    if (!seedProblems_.isEmpty()) {
        QMessageBox::warning(
            this, "Cannot start the run",
            "The seed rule sets have errors:\n\n" + seedProblems_.mid(0, 12).join("\n"));
        return false;
    }
    const QString dir = outDir.isEmpty()
                            ? defaultRunDir() + "/" + QString::fromStdString(experiment_.name) +
                                  "-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss")
                            : outDir;
    QString error;
    chart_->setCurve({}, experiment_.ga.generations);
    chart_->setInterventions({});
    // Nothing of a run on show before stays: no population, no champion to deploy.
    haveUpdate_ = false;
    pastRun_ = pastFinished_ = failed_ = false;
    population_->setPopulation({}, 0);
    instruments_->clear();
    updateDeployable();
    if (!controller_->start(experiment_, dir, &error)) {
        QMessageBox::warning(this, "Cannot start the run", error);
        return false;
    }
    showRunDir(dir);
    statusBar()->showMessage("Running into " + dir, 5000);
    return true;
}

bool MainWindow::openRun(const QString& dir, bool thenContinue, bool quiet) {
    quietOpen_ = quiet;
    if (controller_->isActive()) {
        statusBar()->showMessage("Stop the run first: one run is on show at a time", 6000);
        return false;
    }
    generationLabel_->setText("Reading the run…");
    openJob_.start([this, dir, thenContinue](const std::atomic<bool>& cancel) {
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
            [this, p = std::move(p), error, thenContinue] {
                if (p) return showPastRun(*p, thenContinue);
                generationLabel_->setText("Ready");
                emit runOpenFailed(error);
                if (!quietOpen_) QMessageBox::warning(this, "Cannot open the run", error);
            },
            Qt::QueuedConnection);
    });
    return true;
}

void MainWindow::showPastRun(const PastRun& p, bool thenContinue) {
    if (controller_->isActive()) return;  // a run started while the files were read
    setExperiment(p.run.experiment, {});
    chart_->setCurve(p.run.curve, p.run.experiment.ga.generations);
    chart_->setInterventions(p.run.interventionGenerations);
    if (p.last) {
        last_ = *p.last;
        haveUpdate_ = true;
        showGeneration(last_);
        watch(WatchTarget{});  // the champion, as a live run would show it
    }
    pastRun_ = true;
    pastFinished_ = p.run.finished;
    failed_ = false;
    progress_->setRange(0, p.run.experiment.ga.generations + 1);
    progress_->setValue(p.run.generation);
    showRunDir(p.dir);
    updateDeployable();  // now that the run on show is this one, with its files
    showEndedState();
    timeLabel_->setText(
        p.run.elapsedSeconds > 0 ? QString("ran %1").arg(clock(p.run.elapsedSeconds)) : QString());
    statusBar()->showMessage(
        p.championLine.isEmpty()
            ? QString("Opened %1 read-only%2")
                  .arg(p.dir, p.run.finished ? "" : ": Run → Continue this run goes on with it")
            : "Read-only: " + p.championLine,
        0);
    updateActions();
    emit runShown(p.dir);
    if (thenContinue && !p.run.finished) resumeRun(p.dir);
}

void MainWindow::showEndedState() {
    if (controller_->isActive() || !haveUpdate_) return;
    const int g = last_.record.generation, of = last_.generations;
    QString text;
    if (failed_)
        text = QString("Failed after generation %1 / %2").arg(g).arg(of);
    else if (pastFinished_)
        text = QString("Finished: %1 generations").arg(of);
    else
        text = QString("Stopped at generation %1 / %2").arg(g).arg(of);
    generationLabel_->setText(text);
    // No estimate of a time left: nothing runs.
    if (timeLabel_->text().contains("left"))
        timeLabel_->setText(QString("ran %1").arg(clock(last_.elapsedSeconds)));
}

bool MainWindow::resumeRun(const QString& dir) {
    // The worker reads the checkpoint (a long run's is large) and reports back: onResumed.
    QString error;
    if (!controller_->resumeFrom(dir, &error)) {
        QMessageBox::warning(this, "Cannot resume", error);
        return false;
    }
    generationLabel_->setText("Reading the checkpoint…");
    return true;
}

void MainWindow::onResumed(const ResumedRun& r) {
    const QString dir = controller_->runDirectory();
    setExperiment(r.experiment, {});
    chart_->setCurve(r.curve, r.experiment.ga.generations);
    chart_->setInterventions(r.interventionGenerations);
    // A finished (or half-done) run shows how far it got.
    progress_->setValue(r.generation);
    generationLabel_->setText(r.finished ? "Finished"
                                         : QString("Resumed at generation %1").arg(r.generation));
    showRunDir(dir);
}

void MainWindow::showGeneration(const GenerationUpdate& u) {
    population_->setPopulation(u.population, u.record.generation);
    instruments_->setUpdate(u);
    updateDeployable();
}

void MainWindow::onGeneration(const GenerationUpdate& u) {
    const bool first = !haveUpdate_ || pastRun_;
    last_ = u;
    haveUpdate_ = true;
    pastRun_ = false;  // it runs
    chart_->addRecord(u.record, u.generations);
    showGeneration(u);
    if (u.champion.generation >= 0 && u.champion.generation != lastDeployedChampion_) {
        lastDeployedChampion_ = u.champion.generation;
        if (const auto d = deployableChampion()) robot_->championChanged(*d);
    }
    generationLabel_->setText(
        QString("Generation %1 / %2").arg(u.record.generation).arg(u.generations));
    progress_->setRange(0, u.generations + 1);
    progress_->setValue(u.record.generation + 1);
    if (first) firstGeneration_ = u.record.generation;
    // This session's pace (waits for the watched episode included, pauses not) times what
    // is left.
    const int done = u.record.generation - firstGeneration_ + 1;
    const double left = u.sessionSeconds / done * (u.generations - u.record.generation);
    timeLabel_->setText(
        QString("elapsed %1, about %2 left").arg(clock(u.elapsedSeconds), clock(left)));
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
        if (!quiet)
            QMessageBox::warning(this, "Cannot watch the policy", QString::fromStdString(e.what()));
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
    if (!problems.isEmpty())
        QMessageBox::warning(compare_, "Some runs could not be read", problems.join("\n"));
    return compare_;
}

void MainWindow::updateActions() {
    using S = LearnerController::State;
    const S s = controller_->state();
    const bool active = controller_->isActive();
    startAct_->setEnabled(!active && seedProblems_.isEmpty());
    pauseAct_->setEnabled(s == S::Running);
    resumeAct_->setEnabled(s == S::Paused);
    stepAct_->setEnabled(s == S::Paused);
    stopAct_->setEnabled(active);
    for (QAction* a : {newAct_, openAct_, settingsAct_, seedsAct_, resumeDirAct_, openRunAct_})
        a->setEnabled(!active);
    continueAct_->setEnabled(!active && pastRun_ && !pastFinished_ && !runDir_.isEmpty());
    recentMenu_->setEnabled(!active);
    static const char* names[] = {"Ready", "Running", "Paused", "Finished"};
    if (s == S::Paused)
        generationLabel_->setText(haveUpdate_ ? QString("Paused after generation %1 / %2")
                                                    .arg(last_.record.generation)
                                                    .arg(last_.generations)
                                              : QString("Paused before generation 0"));
    else if (!haveUpdate_)
        generationLabel_->setText(names[int(s)]);
    static const QString pausedText = "Paused between generations";
    if (s == S::Paused)
        statusBar()->showMessage(pausedText, 0);
    else if (s == S::Running || statusBar()->currentMessage() == pausedText)
        statusBar()->clearMessage();  // after Stop the pause is over too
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
