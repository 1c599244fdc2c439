// The main window's menus and tool bar, and the recent-experiments list.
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
#include "app/studio/common/export_size_dialog.h"
#include "app/studio/common/rule_reference_dialog.h"
#include "app/studio/edit/experiment_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/seed_composer.h"
#include "app/studio/measure/compare_learners_window.h"
#include "app/studio/player/episode_player.h"
#include "app/studio/robot/robot_panel.h"
#include "app/studio/run/instruments_panel.h"
#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/run/population_model.h"
#include "app/studio/shell/user_guide_window.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "simview/room_view.h"

namespace samuel::app {

QAction* MainWindow::addSettingToggle(QMenu* menu, const QString& text, const QString& name,
                                      const QString& key, const QString& tip,
                                      const std::function<void(bool)>& apply) {
    // A checkable action that is a remembered setting: applied now, and on every toggle.
    QAction* a = menu->addAction(text);
    a->setObjectName(name);
    a->setCheckable(true);
    a->setToolTip(tip);
    a->setChecked(QSettings().value(key, false).toBool());
    apply(a->isChecked());
    connect(a, &QAction::toggled, this, [key, apply](bool on) {
        apply(on);
        QSettings().setValue(key, on);
    });
    return a;
}

void MainWindow::buildActions() {
    buildFileMenu();
    buildRunMenu();
    buildViewMenu();
    buildHelpMenu();
    buildRunToolbar();
}

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu("&File");
    newAct_ = file->addAction("&New experiment (paper defaults)", this, [this] {
        if (!openExperiment(paperExperimentPath())) setExperiment(core::Experiment{}, {});
    });
    newAct_->setShortcut(QKeySequence::New);
    openAct_ = file->addAction("&Open experiment…", this, [this] {
        const QString p =
            QFileDialog::getOpenFileName(this, "Open experiment", QFileInfo(experimentPath_).path(),
                                         "Experiments (*.experiment.json *.json)");
        if (!p.isEmpty()) openExperiment(p);
    });
    openAct_->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu("Open &recent");
    settingsAct_ = file->addAction("Experiment se&ttings…", this, &MainWindow::editExperiment);
    settingsAct_->setObjectName("experimentSettingsAction");
    settingsAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    saveAct_ = file->addAction("&Save experiment as…", this, &MainWindow::saveExperimentAs);
    saveAct_->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    file->addAction("New &rule set", this, [this] { openRuleEditor(); });
    file->addAction("Open rule set in the &editor…", this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, "Open rule set", QString::fromStdString(core::resourcePath("seeds")),
            "Rule sets (*.rules)");
        if (!p.isEmpty()) openRuleEditor(p);
    });
    file->addAction("Open the &champion in the editor", this, [this] {
        if (!haveUpdate_ || last_.champion.generation < 0) {
            statusBar()->showMessage("No champion yet: run at least one checkpoint", 4000);
            return;
        }
        editRuleSet(last_.champion.rules, QString("champion-g%1").arg(last_.champion.generation));
    });
    file->addAction("Save the c&hampion as…", this, [this] {
        if (!haveUpdate_ || last_.champion.generation < 0) {
            statusBar()->showMessage("No champion yet: run at least one checkpoint", 4000);
            return;
        }
        saveRuleSetAs(last_.champion.rules, QString("champion-g%1").arg(last_.champion.generation));
    });
    addRunFileActions(file);
}

void MainWindow::addRunFileActions(QMenu* file) {
    file->addSeparator();
    seedsAct_ = file->addAction("Add &seed rule sets…", this, &MainWindow::chooseSeeds);
    openRunAct_ = file->addAction("Open r&un…", this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, "Open run (read-only)",
                                                            dialogDir("runs", defaultRunDir()));
        if (d.isEmpty()) return;
        rememberDialogDir("runs", d);  // its parent: where runs are
        openRun(d);
    });
    openRunAct_->setObjectName("openRunAction");
    openRunAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    openRunAct_->setToolTip("Show a run directory as it stands, without running it");
    resumeDirAct_ = file->addAction("Resume a run &directory…", this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, "Resume run",
                                                            dialogDir("runs", defaultRunDir()));
        if (d.isEmpty()) return;
        rememberDialogDir("runs", d);  // its parent: where runs are
        openRun(d, true);              // a finished run only opens
    });
    file->addSeparator();
    file->addAction("Watch a reference &policy…", this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, "Watch a policy", QString::fromStdString(core::resourcePath("policies")),
            "Policies (*.policy.json);;JSON (*.json)");
        if (!p.isEmpty()) watchPolicyFile(p);
    });
    file->addAction("Compare &learners…", this, [this] { compareLearners(); });
    file->addAction("Open s&weep…", this, [this] { openSweep(); })
        ->setToolTip(
            "A samuel sweep directory: each configuration's Figure-2 median and "
            "interquartile band across master seeds");
    file->addSeparator();
    exportChartAct_ = file->addAction("Export chart (PNG or SVG)…", this, &MainWindow::exportChart);
    exportCsvAct_ = file->addAction("Export curve data (CSV)…", this, &MainWindow::exportCsv);
    file->addSeparator();
    file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildRunMenu() {
    QMenu* run = menuBar()->addMenu("&Run");
    startAct_ = run->addAction("&Start", QKeySequence(Qt::Key_F5), this, [this] { startRun(); });
    startAct_->setToolTip("Start a new run of the experiment, into a new run directory");
    addSettingToggle(run, "Start &paused", "startPausedAction", "run/startPaused",
                     "Start and Resume wait before the first generation, so a run can be "
                     "stepped (F8) and watched from generation 0",
                     [this](bool on) { controller_->setStartPaused(on); });
    addSettingToggle(run, "&Wait for the watched episode", "pacedAction", "run/paced",
                     "Each generation waits until the episode in the room view has been played "
                     "to its end, so a run goes no faster than it can be watched (set the pace "
                     "with the player's speed)",
                     [this](bool on) { controller_->setPaced(on); });
    QAction* threads = run->addAction("Worker &threads…");
    threads->setObjectName("threadsAction");
    controller_->setThreads(QSettings().value("run/threads", 0).toInt());
    connect(threads, &QAction::triggered, this, [this] {
        bool ok = false;
        const int n = QInputDialog::getInt(
            this, "Worker threads",
            QString("Threads that evaluate rule sets (0 = all %1 cores). Results are the same "
                    "for any number; a running experiment changes between generations.")
                .arg(QThread::idealThreadCount()),
            controller_->threads(), 0, 256, 1, &ok);
        if (!ok) return;
        controller_->setThreads(n);
        QSettings().setValue("run/threads", n);
    });
    run->addSeparator();
    pauseAct_ = run->addAction("&Pause", QKeySequence(Qt::Key_F6), this, &MainWindow::pauseRun);
    resumeAct_ =
        run->addAction("&Resume", QKeySequence(Qt::Key_F7), this, &MainWindow::resumePausedRun);
    stepAct_ = run->addAction("Step one &generation", QKeySequence(Qt::Key_F8), this,
                              &MainWindow::stepRun);
    stopAct_ =
        run->addAction("S&top", QKeySequence(Qt::SHIFT | Qt::Key_F5), this, &MainWindow::stopRun);
    startAct_->setObjectName("startAction");
    pauseAct_->setObjectName("pauseAction");
    resumeAct_->setObjectName("resumeAction");
    stepAct_->setObjectName("stepAction");
    stopAct_->setObjectName("stopAction");
    run->addSeparator();
    QAction* measureTransfer =
        run->addAction("Measure &transfer…", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T), this,
                       [this] { openTransfer(); });
    measureTransfer->setObjectName("transferAction");
    measureTransfer->setToolTip(
        "The champion (or any rule set, policy or controller) on the same "
        "trials under several profiles: paper against reality, paired");
    run->addSeparator();
    continueAct_ = run->addAction("&Continue this run", this, [this] {
        if (runActions(run_, true).continueRun) resumeRun(run_.runDir);
    });
    continueAct_->setObjectName("continueRunAction");
    continueAct_->setToolTip(
        "Go on running the stopped or opened run from its checkpoint, in its own directory");
}

void MainWindow::buildViewMenu() {
    QMenu* view = menuBar()->addMenu("&View");
    overlayAct_ = view->addAction("Paper's reference figures on the chart");
    overlayAct_->setCheckable(true);
    connect(overlayAct_, &QAction::toggled, this, [this](bool on) {
        chart_->setPaperOverlay(on);
        QSettings().setValue("chart/paperOverlay", on);
    });
    baselinesAct_ = view->addAction("Hand-coded baselines on the chart");
    baselinesAct_->setCheckable(true);
    baselinesAct_->setToolTip(
        "Success of two reactive controllers on the same test trials as the Figure-2 points");
    connect(baselinesAct_, &QAction::toggled, this, [this](bool on) {
        chart_->setBaselinesShown(on);
        QSettings().setValue("chart/baselines", on);
    });
    QAction* transfer = view->addAction("Figure-2 points under reality on the chart");
    transfer->setCheckable(true);
    transfer->setObjectName("transferLineAction");
    transfer->setToolTip(
        "Each Figure-2 point's rule set on the same 200 test layouts under the "
        "experiment's transfer profile (reality unless it names another)");
    connect(transfer, &QAction::toggled, this, [this](bool on) {
        chart_->setTransferShown(on);
        QSettings().setValue("chart/transfer", on);
    });
    viewMenu_ = view;
    QAction* regions = view->addAction("Obstacle regions in the room");
    regions->setCheckable(true);
    connect(regions, &QAction::toggled, this,
            [this](bool on) { player_->roomView()->setShowRegions(on); });
}

void MainWindow::buildRunToolbar() {
    QToolBar* bar = addToolBar("Run");
    bar->setObjectName("runToolbar");
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    bar->setMovable(false);
    // Continue beside Start: after a stop both are there, each saying what it does.
    continueAct_->setIconText("Continue");
    for (QAction* a : {startAct_, continueAct_, pauseAct_, resumeAct_, stepAct_, stopAct_})
        bar->addAction(a);
    bar->addSeparator();
    experimentLabel_ = new QLabel;
    experimentLabel_->setContentsMargins(8, 0, 8, 0);
    bar->addWidget(experimentLabel_);
}

void MainWindow::addRecent(const QString& path) {
    QSettings s;
    QStringList list = s.value("recentExperiments").toStringList();
    const QString abs = QFileInfo(path).absoluteFilePath();
    list.removeAll(abs);
    list.prepend(abs);
    while (list.size() > 8) list.removeLast();
    s.setValue("recentExperiments", list);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList list = QSettings().value("recentExperiments").toStringList();
    for (const QString& p : list)
        recentMenu_->addAction(QFileInfo(p).fileName(), this, [this, p] { openExperiment(p); })
            ->setToolTip(p);
    if (list.isEmpty()) recentMenu_->addAction("(none)")->setEnabled(false);
}

}  // namespace samuel::app
