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
#include "app/studio/population_model.h"
#include "app/studio/robot_panel.h"
#include "app/studio/rule_editor_window.h"
#include "app/studio/rule_reference_dialog.h"
#include "app/studio/seed_composer.h"
#include "resources.h"
#include "rules/rule_text.h"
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
QString paperExperimentPath() {
    return QString::fromStdString(core::resourcePath("experiments/paper.experiment.json").string());
}
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), controller_(new LearnerController(this)) {
    setWindowTitle("Samuel Studio");
    buildActions();
    buildLayout();
    connect(controller_, &LearnerController::generationFinished, this, &MainWindow::onGeneration);
    connect(player_, &EpisodePlayer::episodeEnded, controller_, &LearnerController::episodeShown);
    connect(controller_, &LearnerController::resumed, this, &MainWindow::onResumed);
    connect(controller_, &LearnerController::stateChanged, this, [this] {
        updateActions();
        composer_->setEditable(!controller_->isActive());
        player_->setAutoPlay(controller_->isActive());
    });
    connect(controller_, &LearnerController::failed, this,
            [this](const QString& m) { QMessageBox::critical(this, "Run failed", m); });
    connect(controller_, &LearnerController::runFinished, this, [this](const QString& line) {
        statusBar()->showMessage(
            "Run finished — " + line + " — results in " + controller_->runDirectory(), 0);
    });
    connect(player_, &EpisodePlayer::watchRequested, this, &MainWindow::watch);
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
            resize(size().boundedTo(avail));
    // Splitters where the user left them (saved on close, by object name).
    for (QSplitter* sp : findChildren<QSplitter*>())
        if (const QByteArray st = settings.value("splitters/" + sp->objectName()).toByteArray();
            !sp->objectName().isEmpty() && !st.isEmpty())
            sp->restoreState(st);
    overlayAct_->setChecked(settings.value("chart/paperOverlay", true).toBool());
    baselinesAct_->setChecked(settings.value("chart/baselines", true).toBool());
    // setChecked emits nothing when the state does not change: apply both explicitly.
    chart_->setPaperOverlay(overlayAct_->isChecked());
    chart_->setBaselinesShown(baselinesAct_->isChecked());
    rebuildRecentMenu();
    if (!openExperiment(paperExperimentPath(), true)) setExperiment(core::Experiment{}, {});
    updateActions();
}

MainWindow::~MainWindow() {
    baselineJob_.stop();  // before anything it reports to goes
    // The run's worker too, and without telling this half-destroyed window about it.
    controller_->disconnect(this);
    controller_->stop();
}

void MainWindow::deployFromEditor(const core::RuleSet& rs, const QString& name) {
    robotDockAct_->setChecked(true);  // show the panel
    if (!robot_->client()->isConnected()) {
        statusBar()->showMessage("Connect to a robot first (View → Robot connection)", 6000);
        return;
    }
    robot_->deployRuleSet(rs, name, 1);
}

void MainWindow::addSeed(const QString& path) {
    if (controller_->isActive()) {
        statusBar()->showMessage("Seeds can change when no run is going", 5000);
        return;
    }
    composer_->addFiles({path});
    statusBar()->showMessage(QString("%1 is now seed %2 of the experiment (Save experiment as… "
                                     "keeps the list)")
                                 .arg(QFileInfo(path).fileName())
                                 .arg(experiment_.seedFiles.size()),
                             8000);
}

void MainWindow::setSeeds(const QStringList& files, const std::vector<double>& weights) {
    if (controller_->isActive()) return;
    core::Experiment e = experiment_;
    e.seedFiles.clear();
    for (const QString& f : files) e.seedFiles.push_back(f.toStdString());
    e.seedWeights = weights;
    setExperiment(e, experimentPath_);
    setWindowModified(true);
}

bool MainWindow::saveRuleSetAs(const core::RuleSet& rs, const QString& name, const QString& path) {
    QString p = path;
    if (p.isEmpty())
        p = QFileDialog::getSaveFileName(
            this, "Save rule set", dialogDir("rules", defaultRunDir()) + "/" + name + ".rules",
            "Rule sets (*.rules)");
    if (p.isEmpty()) return false;
    rememberDialogDir("rules", p);
    if (!p.endsWith(".rules")) p += ".rules";
    try {
        // Statistics included: the file reads back as this very rule set.
        core::writeFileAtomic(p.toStdString(), "# " + name.toStdString() + " of experiment '" +
                                                   experiment_.name + "'\n" +
                                                   core::printRuleSet(rs));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, "Save rule set", QString::fromUtf8(e.what()));
        return false;
    }
    statusBar()->showMessage("Saved " + p, 5000);
    return true;
}

RuleEditorWindow* MainWindow::newEditor() {
    auto* w = new RuleEditorWindow(this);
    w->setAttribute(Qt::WA_DeleteOnClose);
    connect(w, &RuleEditorWindow::useAsSeed, this, &MainWindow::addSeed);
    connect(w, &RuleEditorWindow::deployRequested, this, &MainWindow::deployFromEditor);
    connect(w, &RuleEditorWindow::putIntoRun, controller_, &LearnerController::intervene);
    w->setRunActive(controller_->isActive());
    w->setExperimentSource([this] { return experiment_; });
    connect(controller_, &LearnerController::stateChanged, w,
            [this, w] { w->setRunActive(controller_->isActive()); });
    return w;
}

RuleEditorWindow* MainWindow::openRuleEditor(const QString& path) {
    RuleEditorWindow* w = newEditor();
    if (path.isEmpty()) {
        w->setUnsavedText(RuleEditorWindow::newRuleSetText(), "new");
    } else if (!w->openFile(path)) {
        delete w;
        return nullptr;
    }
    w->show();
    return w;
}

RuleEditorWindow* MainWindow::editRuleSet(const core::RuleSet& rs, const QString& name) {
    RuleEditorWindow* w = newEditor();
    w->setUnsavedText(QString::fromStdString(core::printRuleSet(rs)), name);
    w->show();
    return w;
}

void MainWindow::buildActions() {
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
    file->addSeparator();
    seedsAct_ = file->addAction("Add &seed rule sets…", this, &MainWindow::chooseSeeds);
    resumeDirAct_ = file->addAction("Resume a run &directory…", this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, "Resume run", defaultRunDir());
        if (!d.isEmpty()) resumeRun(d);
    });
    file->addSeparator();
    file->addAction("Watch a reference &policy…", this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, "Watch a policy", QString::fromStdString(core::resourcePath("policies")),
            "Policies (*.policy.json);;JSON (*.json)");
        if (!p.isEmpty()) watchPolicyFile(p);
    });
    file->addAction("Compare &learners…", this, [this] { compareLearners(); });
    file->addSeparator();
    exportChartAct_ = file->addAction("Export chart (PNG or SVG)…", this, &MainWindow::exportChart);
    exportCsvAct_ = file->addAction("Export curve data (CSV)…", this, &MainWindow::exportCsv);
    file->addSeparator();
    file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);

    QMenu* run = menuBar()->addMenu("&Run");
    startAct_ = run->addAction("&Start", QKeySequence(Qt::Key_F5), this, [this] { startRun(); });
    QAction* startPaused = run->addAction("Start &paused");
    startPaused->setObjectName("startPausedAction");
    startPaused->setCheckable(true);
    startPaused->setToolTip(
        "Start and Resume wait before the first generation, so a run can be "
        "stepped (F8) and watched from generation 0");
    startPaused->setChecked(QSettings().value("run/startPaused", false).toBool());
    controller_->setStartPaused(startPaused->isChecked());
    connect(startPaused, &QAction::toggled, this, [this](bool on) {
        controller_->setStartPaused(on);
        QSettings().setValue("run/startPaused", on);
    });
    QAction* paced = run->addAction("&Wait for the watched episode");
    paced->setObjectName("pacedAction");
    paced->setCheckable(true);
    paced->setToolTip(
        "Each generation waits until the episode in the room view has been played to its end, "
        "so a run goes no faster than it can be watched (set the pace with the player's speed)");
    paced->setChecked(QSettings().value("run/paced", false).toBool());
    controller_->setPaced(paced->isChecked());
    connect(paced, &QAction::toggled, this, [this](bool on) {
        controller_->setPaced(on);
        QSettings().setValue("run/paced", on);
    });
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
    pauseAct_ =
        run->addAction("&Pause", QKeySequence(Qt::Key_F6), controller_, &LearnerController::pause);
    resumeAct_ = run->addAction("&Resume", QKeySequence(Qt::Key_F7), controller_,
                                &LearnerController::resume);
    stepAct_ = run->addAction("Step one &generation", QKeySequence(Qt::Key_F8), controller_,
                              &LearnerController::stepOne);
    stopAct_ = run->addAction("S&top", QKeySequence(Qt::SHIFT | Qt::Key_F5), controller_,
                              &LearnerController::stop);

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
    viewMenu_ = view;
    QAction* regions = view->addAction("Obstacle regions in the room");
    regions->setCheckable(true);
    connect(regions, &QAction::toggled, this,
            [this](bool on) { player_->roomView()->setShowRegions(on); });

    QMenu* help = menuBar()->addMenu("&Help");
    help->addAction("&Rule language", QKeySequence::HelpContents, this, [this] {
        auto* d = new RuleReferenceDialog(this);
        d->setAttribute(Qt::WA_DeleteOnClose);
        d->show();
    });
    help->addAction("&User guide", this, [this] {
        // Installed: share/doc/samuel-studio; from a build tree: the repository's docs/.
        const std::filesystem::path res = core::resourceDir();
        std::filesystem::path guide = res.parent_path() / "doc" / "samuel-studio" / "user-guide.md";
        if (!std::filesystem::exists(guide)) guide = res.parent_path() / "docs" / "user-guide.md";
        if (!std::filesystem::exists(guide) ||
            !QDesktopServices::openUrl(QUrl::fromLocalFile(QString::fromStdString(guide.string()))))
            QMessageBox::information(
                this, "User guide",
                "The user guide is docs/user-guide.md in the source tree, "
                "or /usr/share/doc/samuel-studio/user-guide.md when installed" +
                    QString(std::filesystem::exists(guide)
                                ? " (no program here opens it)."
                                : "; it was not found on this machine."));
    });
    help->addAction("&Keyboard shortcuts", this, [this] {
        // Listed from the menus themselves, so the list is never out of date.
        QString rows;
        for (QAction* menuAction : menuBar()->actions()) {
            const QMenu* m = menuAction->menu();
            if (!m) continue;
            for (QAction* a : m->actions())
                if (!a->shortcut().isEmpty())
                    rows += QString("<tr><td>%1 → %2</td><td>&nbsp;&nbsp;<b>%3</b></td></tr>")
                                .arg(menuAction->text().remove('&'), a->text().remove('&'),
                                     a->shortcut().toString(QKeySequence::NativeText));
        }
        QMessageBox box(this);
        box.setWindowTitle("Keyboard shortcuts");
        box.setTextFormat(Qt::RichText);
        box.setText("<table>" + rows + "</table>");
        box.exec();
    });
    help->addAction("&About Samuel Studio", this, [this] {
        QMessageBox::about(
            this, "About Samuel Studio",
            QString("<b>Samuel Studio %1</b><br>Learning robot behaviours with SAMUEL's genetic "
                    "algorithm: a population of stimulus-response rule sets evolves in a "
                    "simulation of a Nomad 200 crossing a room of random boxes, and the best is "
                    "deployed to a robot.<p>It re-implements the system of A. C. Schultz and "
                    "J. J. Grefenstette, <i>Learning Robot Behaviors Using Genetic Algorithms</i> "
                    "(Naval Research Laboratory), with the operators of Grefenstette's SAMUEL-97."
                    "<p>Built with Qt %2, Box2D, Eigen, oneTBB, pagmo2, nlohmann-json and CLI11."
                    "<p>Free software under the MIT licence (see /usr/share/doc/samuel-studio/"
                    "copyright).")
                .arg(SAMUEL_VERSION, qVersion()));
    });

    QToolBar* bar = addToolBar("Run");
    bar->setObjectName("runToolbar");
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    bar->setMovable(false);
    for (QAction* a : {startAct_, pauseAct_, resumeAct_, stepAct_, stopAct_}) bar->addAction(a);
    bar->addSeparator();
    experimentLabel_ = new QLabel;
    experimentLabel_->setContentsMargins(8, 0, 8, 0);
    bar->addWidget(experimentLabel_);
}

void MainWindow::buildLayout() {
    player_ = new EpisodePlayer;
    chart_ = new LearningCurveChart;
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
                watch("selected");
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
        menu.addAction("Watch " + name, this, [this] { watch("selected"); });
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

    // The robot: connect, deploy the champion, tally, stop (docs/robot-protocol.md).
    robot_ = new RobotPanel(experiment_.task, [this]() -> std::pair<core::RuleSet, QString> {
        if (haveUpdate_ && last_.champion.generation >= 0)
            return {last_.champion.rules,
                    QString("the champion of generation %1").arg(last_.champion.generation)};
        if (!experiment_.seedFiles.empty())
            return {
                core::loadRuleSet(experiment_.seedFiles.front()),
                "the seed " +
                    QFileInfo(QString::fromStdString(experiment_.seedFiles.front())).fileName()};
        return {core::RuleSet{}, "an empty rule set"};
    });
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
    robotDockAct_ = dock->toggleViewAction();
    robotDockAct_->setText("&Robot connection");
    if (viewMenu_) viewMenu_->addAction(robotDockAct_);

    generationLabel_ = new QLabel("Ready");
    generationLabel_->setObjectName("generationLabel");
    progress_ = new QProgressBar;
    progress_->setObjectName("runProgress");
    progress_->setMaximumWidth(240);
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
    // The preferred size, but never more than the screen offers (a saved geometry wins).
    QSize size(1500, 950);
    if (const QScreen* screen = QGuiApplication::primaryScreen())
        size = size.boundedTo(screen->availableGeometry().size());
    resize(size);
}

bool MainWindow::openExperiment(const QString& path, bool quiet) {
    try {
        const core::Experiment e = core::loadExperiment(path.toStdString());
        if (e.learner == core::LearnerKind::CmaesMlp)
            throw std::runtime_error(
                path.toStdString() +
                " runs the reference learner (\"learner\": \"cmaes-mlp\"), which the studio "
                "does not run live. Train it with\n  samuel learn --experiment " +
                path.toStdString() +
                " --out DIR\nthen watch DIR/champion.policy.json (File → Watch a reference "
                "policy) and put DIR beside SAMUEL's runs (File → Compare learners).");
        setExperiment(e, path);
        addRecent(path);
        if (!seedProblems_.isEmpty() && !quiet)
            QMessageBox::warning(
                this, "Seed rule sets with errors",
                QString("The experiment opened, but its seed rule sets have errors; Start stays "
                        "off until they are fixed (File → Open rule set in the editor):\n\n%1")
                    .arg(seedProblems_.mid(0, 12).join("\n")));
        return true;
    } catch (const std::exception& ex) {
        if (!quiet)
            QMessageBox::warning(this, "Cannot open experiment", QString::fromStdString(ex.what()));
        return false;
    }
}

void MainWindow::setExperiment(const core::Experiment& e, const QString& path) {
    experiment_ = e;
    experimentPath_ = path;
    // Seeds are checked when the experiment opens, not when a run starts.
    seedProblems_.clear();
    for (const std::string& f : e.seedFiles) {
        const core::ParseResult r = core::parseRuleFile(f);
        for (const core::Diagnostic& d : r.diagnostics)
            if (!d.warning) seedProblems_ << QString::fromStdString(d.format(f));
    }
    statusBar()->clearMessage();
    generationLabel_->setText("Ready");
    experimentLabel_->setText(
        QString("Experiment <b>%1</b> — population %2, %3 trials, %4 generations, master seed %5%6")
            .arg(QString::fromStdString(e.name))
            .arg(e.ga.populationSize)
            .arg(e.ga.trialsPerEvaluation)
            .arg(e.ga.generations)
            .arg(e.masterSeed)
            .arg(seedProblems_.isEmpty()
                     ? QString()
                     : QString(" — <span style='color:#b01010'><b>%1 error(s) in the seed rule "
                               "sets</b></span>")
                           .arg(seedProblems_.size())));
    experimentLabel_->setToolTip(seedProblems_.join("\n"));
    // Qt appends the application's display name ("… — Samuel Studio") itself.
    setWindowTitle(QString::fromStdString(e.name) + "[*]");
    setWindowModified(false);
    chart_->setCurve({}, e.ga.generations);
    composer_->setExperiment(e);
    // The same for every run of e, measured off the GUI thread (hundreds of episodes); the
    // chart gains its baseline lines when they are in. A newer experiment cancels the job.
    chart_->setBaselines({});
    baselineJob_.start([this, e](const std::atomic<bool>& cancel) {
        auto scores = core::measureBaselines(e, 0, &cancel);
        if (cancel) return;
        QMetaObject::invokeMethod(
            this, [this, scores = std::move(scores)] { chart_->setBaselines(scores); },
            Qt::QueuedConnection);
    });
    population_->setPopulation({}, 0);
    instruments_->clear();
    haveUpdate_ = false;
    watchingBaseline_ = false;
    player_->setWatchChoice("champion");  // the seed on show until the champion exists
    player_->setExperiment(e);
    // Show the best seed straight away, so the room is never empty.
    if (!e.seedFiles.empty()) {
        try {
            player_->watch(
                core::loadRuleSet(e.seedFiles.front()),
                "Seed: " + QFileInfo(QString::fromStdString(e.seedFiles.front())).fileName(), 0);
        } catch (const std::exception&) {
        }
    }
    progress_->setRange(0, e.ga.generations + 1);
    progress_->setValue(0);
    // A new experiment starts clean: nothing of the previous run stays in the status bar.
    showRunDir({});
    timeLabel_->clear();
    statusBar()->clearMessage();
    updateActions();
    if (!controller_->isActive()) generationLabel_->setText("Ready");
}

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
    if (!controller_->start(experiment_, dir, &error)) {
        QMessageBox::warning(this, "Cannot start the run", error);
        return false;
    }
    showRunDir(dir);
    statusBar()->showMessage("Running into " + dir, 5000);
    return true;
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

void MainWindow::onGeneration(const GenerationUpdate& u) {
    const bool first = !haveUpdate_;
    last_ = u;
    haveUpdate_ = true;
    chart_->addRecord(u.record, u.generations);
    population_->setPopulation(u.population, u.record.generation);
    instruments_->setUpdate(u);
    if (u.champion.generation >= 0 && u.champion.generation != lastDeployedChampion_) {
        lastDeployedChampion_ = u.champion.generation;
        robot_->championChanged(u.champion.rules, u.champion.generation);
    }
    generationLabel_->setText(
        QString("Generation %1 / %2").arg(u.record.generation).arg(u.generations));
    progress_->setRange(0, u.generations + 1);
    progress_->setValue(u.record.generation + 1);
    if (first) firstGeneration_ = u.record.generation;
    const int done = u.record.generation - firstGeneration_ + 1;
    const double left = u.elapsedSeconds / done * (u.generations - u.record.generation);
    timeLabel_->setText(
        QString("elapsed %1, about %2 left").arg(clock(u.elapsedSeconds), clock(left)));
    // Follow the champion when it changes, unless the user is watching a chosen member;
    // an unchanged champion keeps playing where it is.
    if (!watchingBaseline_ &&
        (first || (selectedRow_ < 0 && u.champion.generation != watchedChampion_)))
        watch("champion");
}

bool MainWindow::watch(const QString& what) {
    if (!EpisodePlayer::watchChoices().contains(what)) return false;
    if (what.startsWith("baseline:")) {
        const QString name = what.mid(9);
        // A fixed reference: it stays on show until the user picks something else.
        watchingBaseline_ = true;
        player_->setWatchChoice(what);
        player_->watchBaseline(
            name.toStdString(),
            QString("Baseline '%1': a hand-coded reactive controller, no rules").arg(name));
        return true;
    }
    watchingBaseline_ = false;
    player_->setWatchChoice(what);
    if (!haveUpdate_) return true;  // the seed stays on show; the first generation follows
    if (what == "selected") {
        if (const core::MemberSummary* m = population_->member(selectedRow_))
            player_->watch(m->ruleSet, QString("%1 (fitness %2)")
                                           .arg(QString::fromStdString(m->name))
                                           .arg(m->fitness, 0, 'f', 3));
        return true;
    }
    selectedRow_ = what == "champion" ? -1 : selectedRow_;
    if (what == "champion" && last_.champion.generation >= 0) {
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
    return true;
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
    for (QAction* a : {newAct_, openAct_, settingsAct_, seedsAct_, resumeDirAct_})
        a->setEnabled(!active);
    recentMenu_->setEnabled(!active);
    static const char* names[] = {"Ready", "Running", "Paused", "Finished"};
    if (!haveUpdate_ || s == S::Paused) generationLabel_->setText(names[int(s)]);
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

QString MainWindow::experimentFileName(const QString& chosen) {
    // The Open dialog lists *.experiment.json: a name without that suffix gets it, so the
    // file saved is the file found again ("x" and "x.json" both become "x.experiment.json").
    if (chosen.endsWith(".experiment.json")) return chosen;
    QString base = chosen;
    if (base.endsWith(".json")) base.chop(5);
    return base + ".experiment.json";
}

QString MainWindow::dialogDir(const QString& kind, const QString& fallback) {
    const QString d = QSettings().value("dialogs/" + kind).toString();
    return !d.isEmpty() && QDir(d).exists() ? d : fallback;
}

void MainWindow::rememberDialogDir(const QString& kind, const QString& file) {
    QSettings().setValue("dialogs/" + kind, QFileInfo(file).absolutePath());
}

QString MainWindow::exportFallbackDir() const {
    // The run on show, if any, else the runs folder.
    return !runDir_.isEmpty() && QDir(runDir_).exists() ? runDir_ : defaultRunDir();
}

void MainWindow::showRunDir(const QString& dir) {
    runDir_ = dir;
    if (dir.isEmpty()) {
        runLink_->clear();
        runLink_->setToolTip({});
        return;
    }
    // A link that opens the folder; the label shows its name, the tooltip the whole path.
    runLink_->setText(QString("<a href=\"%1\">%2</a>")
                          .arg(QUrl::fromLocalFile(dir).toString(), QFileInfo(dir).fileName()));
    runLink_->setToolTip("Open the run directory " + QDir::toNativeSeparators(dir));
}

void MainWindow::saveExperimentAs() {
    QString p = QFileDialog::getSaveFileName(
        this, "Save experiment", dialogDir("experiments", QFileInfo(experimentPath_).path()),
        "Experiments (*.experiment.json)");
    if (p.isEmpty()) return;
    p = experimentFileName(p);
    rememberDialogDir("experiments", p);
    try {
        core::writeFileAtomic(p.toStdString(), core::experimentToJson(experiment_).dump(2) + "\n");
        experimentPath_ = p;
        setWindowModified(false);
        addRecent(p);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, "Cannot save", QString::fromStdString(e.what()));
    }
}

void MainWindow::editExperiment() {
    if (controller_->isActive()) return;
    const std::filesystem::path base =
        experimentPath_.isEmpty()
            ? std::filesystem::current_path()
            : std::filesystem::path(experimentPath_.toStdString()).parent_path();
    ExperimentDialog d(experiment_, base, this);
    if (d.exec() != QDialog::Accepted) return;
    setExperiment(d.experiment(), experimentPath_);
    setWindowModified(true);  // until Save experiment as… writes it
    statusBar()->showMessage("Experiment changed: Save experiment as… keeps it", 6000);
}

void MainWindow::chooseSeeds() {
    if (auto* tabs = findChild<QTabWidget*>("populationTabs")) tabs->setCurrentWidget(composer_);
    const QStringList files = QFileDialog::getOpenFileNames(
        this, "Add seed rule sets", QString::fromStdString(core::resourcePath("seeds").string()),
        "Rule sets (*.rules)");
    if (!files.isEmpty()) composer_->addFiles(files);
}

void MainWindow::exportChart() {
    const QString p = QFileDialog::getSaveFileName(
        this, "Export chart", dialogDir("exports", exportFallbackDir()) + "/learning-curve.png",
        "Images (*.png *.svg)");
    if (p.isEmpty()) return;
    rememberDialogDir("exports", p);
    // The size and resolution of the image, remembered between exports.
    QSettings settings;
    ExportSizeDialog size(settings.value("export/size", chart_->size()).toSize(),
                          settings.value("export/scale", 1.0).toDouble(),
                          !p.endsWith(".svg", Qt::CaseInsensitive), this);
    if (size.exec() != QDialog::Accepted) return;
    settings.setValue("export/size", size.size());
    settings.setValue("export/scale", size.scale());
    if (!chart_->exportImage(p, size.size(), size.scale()))
        QMessageBox::warning(this, "Export failed", "Cannot write " + p);
}

void MainWindow::exportCsv() {
    const QString p = QFileDialog::getSaveFileName(
        this, "Export curve", dialogDir("exports", exportFallbackDir()) + "/curve.csv",
        "CSV (*.csv)");
    if (!p.isEmpty()) rememberDialogDir("exports", p);
    if (!p.isEmpty() && !chart_->exportCsv(p))
        QMessageBox::warning(this, "Export failed", "Cannot write " + p);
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
