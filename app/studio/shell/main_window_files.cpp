// The main window's files: experiments, rule sets, seeds, exports, and where dialogs start.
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
#include <QPainter>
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
#include "app/studio/run/expectation.h"
#include "app/studio/run/instruments_panel.h"
#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/run/population_model.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "simview/room_view.h"

namespace samuel::app {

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
        warn(this, "Save rule set", QString::fromUtf8(e.what()));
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
    // The run keeps it: closing the copy untouched asks nothing.
    w->setUnsavedText(QString::fromStdString(core::printRuleSet(rs)), name, true);
    w->show();
    return w;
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
            warn(this, "Seed rule sets with errors",
                 QString("The experiment opened, but its seed rule sets have errors; Start stays "
                         "off until they are fixed (File → Open rule set in the editor):\n\n%1")
                     .arg(seedProblems_.mid(0, 12).join("\n")));
        return true;
    } catch (const std::exception& ex) {
        if (!quiet) warn(this, "Cannot open experiment", QString::fromStdString(ex.what()));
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
    setWindowModified(false);
    chart_->setTestTrials(e.protocol.finalTrials);
    chart_->setCurve({}, e.ga.generations);
    chart_->setExpectation(findExpectation(e));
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
    player_->setExperiment(e);
    showFirstSeed();
    // A new experiment starts clean: nothing of the previous run stays in the status bar
    // (a live run, whose experiment this is, stays where it is).
    if (!isLive(run_)) {
        showRunDir({});
        runSession_ = -1;
        RunState idle;
        idle.generations = e.ga.generations;
        run_ = idle;
    }
    statusBar()->clearMessage();
    render();
}

void MainWindow::showFirstSeed() {
    player_->setWatchChoice(WatchTarget{});  // the seed on show until the champion exists
    // The best seed straight away, so the room is never empty.
    if (experiment_.seedFiles.empty()) return;
    const QString file = QString::fromStdString(experiment_.seedFiles.front());
    try {
        player_->watch(core::loadRuleSet(file.toStdString()), "Seed: " + QFileInfo(file).fileName(),
                       0);
    } catch (const std::exception&) {
    }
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

void MainWindow::saveExperimentAs() {
    QString p = QFileDialog::getSaveFileName(
        this, "Save experiment", dialogDir("experiments", QFileInfo(experimentPath_).path()),
        "Experiments (*.experiment.json)");
    if (p.isEmpty()) return;
    p = experimentFileName(p);
    rememberDialogDir("experiments", p);
    try {
        core::writeFileAtomic(p.toStdString(),
                              core::experimentToJson(
                                  experiment_, std::filesystem::path(p.toStdString()).parent_path())
                                      .dump(2) +
                                  "\n");
        experimentPath_ = p;
        setWindowModified(false);
        addRecent(p);
    } catch (const std::exception& e) {
        warn(this, "Cannot save", QString::fromStdString(e.what()));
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
        warn(this, "Export failed", "Cannot write " + p);
}

void MainWindow::exportCsv() {
    const QString p = QFileDialog::getSaveFileName(
        this, "Export curve", dialogDir("exports", exportFallbackDir()) + "/curve.csv",
        "CSV (*.csv)");
    if (!p.isEmpty()) rememberDialogDir("exports", p);
    if (!p.isEmpty() && !chart_->exportCsv(p)) warn(this, "Export failed", "Cannot write " + p);
}

}  // namespace samuel::app
