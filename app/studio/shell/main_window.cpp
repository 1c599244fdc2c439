// The main window: its parts, their wiring, and closing.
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
#include <QShortcut>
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
#include "app/studio/common/window_size.h"
#include "app/studio/edit/experiment_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/seed_composer.h"
#include "app/studio/measure/compare_learners_window.h"
#include "app/studio/player/episode_player.h"
#include "app/studio/robot/robot_panel.h"
#include "app/studio/run/instruments_panel.h"
#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/run/population_model.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "simview/room_view.h"

namespace samuel::app {

QString MainWindow::paperExperimentPath() {
    return QString::fromStdString(core::resourcePath("experiments/paper.experiment.json").string());
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), controller_(new LearnerController(this)) {
    setWindowTitle("Samuel Studio");
    buildActions();
    buildLayout();
    connect(controller_, &LearnerController::generationFinished, this, &MainWindow::onGeneration);
    connect(player_, &EpisodePlayer::episodeEnded, controller_, &LearnerController::episodeShown);
    connect(controller_, &LearnerController::resumed, this, &MainWindow::onResumed);
    // The controller's states fold into the run on show; the window draws only that.
    connect(controller_, &LearnerController::stateChanged, this,
            [this](LearnerController::State s) {
                using S = LearnerController::State;
                if (s == S::Paused) setRunState(runstate::paused(run_));
                if (s == S::Running) setRunState(runstate::running(run_));
                if (s == S::Idle) setRunState(runstate::stopped(run_));
                if (s == S::Finished) setRunState(runstate::finished(run_));
            });
    connect(controller_, &LearnerController::failed, this, [this](const QString& m) {
        setRunState(runstate::failed(run_));
        critical(this, "Run failed", m);
    });
    connect(controller_, &LearnerController::runFinished, this, [this](const QString& line) {
        // The run directory is the link beside the progress bar.
        statusBar()->showMessage("Run finished — " + line, 0);
    });
    // A message longer than the bar's room is cut by the widgets on its right: the whole of
    // it is always the bar's tooltip.
    connect(statusBar(), &QStatusBar::messageChanged, statusBar(), &QWidget::setToolTip);
    connect(player_, &EpisodePlayer::watchRequested, this,
            qOverload<const WatchTarget&>(&MainWindow::watch));
    connect(player_, &EpisodePlayer::editRequested, this,
            [this](const core::RuleSet& rs, const QString& who, int rule) {
                RuleEditorWindow* w = editRuleSet(rs, who);
                w->showView(1);
                w->highlightRule(rule);
            });
    connect(controller_, &LearnerController::intervened, this, [this](int g, const QString& what) {
        chart_->markIntervention(g);
        statusBar()->showMessage(what + " (recorded in interventions.json)", 8000);
    });

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    // A geometry saved on a bigger screen is cut down to this one.
    if (const QScreen* screen = QGuiApplication::primaryScreen())
        if (const QSize avail = screen->availableGeometry().size();
            width() > avail.width() || height() > avail.height())
            fitToScreen(this, size(), avail);
    // Splitters where the user left them (saved on close, by object name).
    for (QSplitter* sp : findChildren<QSplitter*>())
        if (const QByteArray st = settings.value("splitters/" + sp->objectName()).toByteArray();
            !sp->objectName().isEmpty() && !st.isEmpty())
            sp->restoreState(st);
        else if (sp->objectName() == "mainSplit")
            sp->setSizes({11, 9});  // in proportion: the tabs beside the chart need their rows
        else if (sp->objectName() == "playerSensorsSplit")
            sp->setSizes({1, 1});  // the sensors scroll; the rule that fired stays in sight
    overlayAct_->setChecked(settings.value("chart/paperOverlay", true).toBool());
    baselinesAct_->setChecked(settings.value("chart/baselines", true).toBool());
    // setChecked emits nothing when the state does not change: apply both explicitly.
    chart_->setPaperOverlay(overlayAct_->isChecked());
    chart_->setBaselinesShown(baselinesAct_->isChecked());
    auto* transfer = findChild<QAction*>("transferLineAction");
    transfer->setChecked(settings.value("chart/transfer", true).toBool());
    chart_->setTransferShown(transfer->isChecked());
    rebuildRecentMenu();
    if (!openExperiment(paperExperimentPath(), true)) setExperiment(core::Experiment{}, {});
    render();
}

MainWindow::~MainWindow() {
    baselineJob_.stop();  // before anything it reports to goes
    openJob_.stop();
    // The run's worker too, and without telling this half-destroyed window about it.
    controller_->disconnect(this);
    controller_->stop();
}

void MainWindow::buildLayout() {
    player_ = new EpisodePlayer;
    chart_ = new LearningCurveChart;
    QWidget* popBox = buildPopulationView();
    // The instruments sit beside the population: what the operators did to it.
    instruments_ = new InstrumentsPanel;
    // The seeds the experiment starts from, beside what became of them.
    composer_ = new SeedComposer;
    connect(composer_, &SeedComposer::seedsEdited, this, &MainWindow::setSeeds);
    connect(composer_, &SeedComposer::openInEditor, this,
            [this](const QString& p) { openRuleEditor(p); });
    connect(composer_, &SeedComposer::newSeedRequested, this, [this] { openRuleEditor(); });
    auto* tabs = new QTabWidget;
    tabs->setObjectName("populationTabs");
    tabs->addTab(popBox, "Population");
    tabs->addTab(instruments_, "Instruments");
    tabs->addTab(composer_, "Seeds");
    auto* bottom = new QSplitter(Qt::Horizontal);
    bottom->setObjectName("bottomSplit");
    bottom->addWidget(chart_);
    bottom->addWidget(tabs);
    bottom->setStretchFactor(0, 1);
    bottom->setStretchFactor(1, 1);
    auto* main = new QSplitter(Qt::Vertical);
    main->setObjectName("mainSplit");
    main->addWidget(player_);
    main->addWidget(bottom);
    main->setStretchFactor(0, 3);
    main->setStretchFactor(1, 2);
    setCentralWidget(main);
    buildRobotDock();
    buildStatusBar();
    // The preferred size, but never more than the screen offers (a saved geometry wins).
    fitToScreen(this, QSize(1500, 950));
}

QWidget* MainWindow::buildPopulationView() {
    population_ = new PopulationModel(this);
    populationView_ = new QTableView;
    populationView_->setModel(population_);
    populationView_->setSelectionBehavior(QAbstractItemView::SelectRows);
    populationView_->setSelectionMode(QAbstractItemView::SingleSelection);
    populationView_->verticalHeader()->hide();
    populationView_->verticalHeader()->setDefaultSectionSize(22);
    populationView_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    populationView_->horizontalHeader()->setSectionResizeMode(PopulationModel::Origin,
                                                              QHeaderView::Stretch);
    connect(populationView_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& i) {
                selectedRow_ = i.row();
                watch(WatchTarget{WatchTarget::Kind::Selected, {}});
            });
    // Double-click a member: its rules in the editor, to study, change and save as a seed.
    connect(populationView_, &QAbstractItemView::doubleClicked, this, [this](const QModelIndex& i) {
        if (const core::MemberSummary* m = population_->member(i.row()))
            editRuleSet(m->ruleSet, QString::fromStdString(m->name));
    });
    populationView_->setToolTip(
        "Choose a row to watch it; double-click to open it in the editor; right-click for more");
    populationView_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(populationView_, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
        const core::MemberSummary* m = population_->member(populationView_->indexAt(at).row());
        if (!m) return;
        const core::RuleSet rs = m->ruleSet;
        const QString name = QString::fromStdString(m->name);
        QMenu menu;
        menu.addAction("Watch " + name, this, [this] {
            watch(WatchTarget{WatchTarget::Kind::Selected, {}});
        });
        menu.addAction("Open in the editor", this, [this, rs, name] { editRuleSet(rs, name); });
        menu.addAction("Save as…", this, [this, rs, name] { saveRuleSetAs(rs, name); });
        menu.exec(populationView_->viewport()->mapToGlobal(at));
    });

    auto* popBox = new QWidget;
    auto* popLayout = new QVBoxLayout(popBox);
    popLayout->setContentsMargins(0, 0, 0, 0);
    auto* popTitle =
        new QLabel("<b>Population</b> — last evaluated generation; choose a row to watch it");
    popLayout->addWidget(popTitle);
    popLayout->addWidget(populationView_);
    return popBox;
}

void MainWindow::buildRobotDock() {
    // The robot: connect, deploy the champion, tally, stop (docs/robot-protocol.md).
    // It deploys what updateDeployable() names: the champion on show, or nothing.
    robot_ = new RobotPanel(experiment_.task);
    connect(robot_, &RobotPanel::useLatency, this, [this](double s) {
        core::Experiment e = experiment_;
        e.trainingProfile.delay = std::min(s, 0.9);
        setExperiment(e, experimentPath_);
        statusBar()->showMessage(QString("The training profile now waits %1 s on the link (Save "
                                         "experiment as… keeps it)")
                                     .arg(e.trainingProfile.delay, 0, 'f', 3),
                                 8000);
    });
    auto* dock = new QDockWidget("Robot", this);
    dock->setObjectName("robotDock");
    dock->setWidget(robot_);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    dock->hide();  // View → Robot connection shows it
    robotDock_ = dock;
    // Not the dock's own toggle action: where the panel goes (docked, or a window of its own
    // on a small screen) is decided before it shows, so it never pushes the window wider.
    robotDockAct_ = new QAction("&Robot connection", this);
    robotDockAct_->setObjectName("robotPanelAction");
    robotDockAct_->setCheckable(true);
    connect(robotDockAct_, &QAction::triggered, this, [this](bool on) {
        if (on) placeRobotPanel();
        robotDock_->setVisible(on);
    });
    // Esc stops the robot from anywhere in the window. The panel's own Esc serves while it
    // is docked and shown (two in one window would cancel each other); this one otherwise,
    // e.g. while the panel floats in a window of its own or is hidden mid-deploy.
    auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    esc->setContext(Qt::WindowShortcut);
    connect(esc, &QShortcut::activated, robot_, &RobotPanel::stopRobot);
    auto escWhere = [this, esc] {
        esc->setEnabled(!(robotDock_->isVisible() && !robotDock_->isFloating()));
    };
    connect(dock, &QDockWidget::topLevelChanged, this, escWhere);
    connect(dock, &QDockWidget::visibilityChanged, this, [this, escWhere](bool) {
        robotDockAct_->setChecked(robotDock_->isVisible());
        escWhere();
    });
    if (viewMenu_) viewMenu_->addAction(robotDockAct_);
}

void MainWindow::buildStatusBar() {
    generationLabel_ = new QLabel("Ready");
    generationLabel_->setObjectName("generationLabel");
    progress_ = new QProgressBar;
    progress_->setObjectName("runProgress");
    progress_->setMaximumWidth(130);  // leaves the status line its room at 1024 px
    progress_->setTextVisible(true);
    timeLabel_ = new QLabel;
    runLink_ = new QLabel;
    runLink_->setObjectName("runLink");
    runLink_->setTextFormat(Qt::RichText);
    runLink_->setOpenExternalLinks(true);
    statusBar()->addPermanentWidget(runLink_);
    statusBar()->addPermanentWidget(generationLabel_);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(timeLabel_);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    // Open editors ask about their unsaved rule sets first; one that is kept open keeps us.
    for (RuleEditorWindow* ed : findChildren<RuleEditorWindow*>())
        if (ed->isVisible() && !ed->close()) {
            e->ignore();
            return;
        }
    // Stopping keeps the run directory and its checkpoint: the run can be resumed later.
    controller_->stop();
    QSettings().setValue("window/geometry", saveGeometry());
    for (const QSplitter* sp : findChildren<QSplitter*>())
        if (!sp->objectName().isEmpty())
            QSettings().setValue("splitters/" + sp->objectName(), sp->saveState());
    e->accept();
}

}  // namespace samuel::app
