#pragma once
/// Samuel Studio's main window: opens on the paper's experiment, runs it on a worker thread,
/// and shows the room, the learning curve and the population as generations evolve.

#include <QMainWindow>
#include <QString>
#include <functional>
#include <optional>

#include "app/studio/common/background_thread.h"
#include "app/studio/player/watch_target.h"
#include "app/studio/run/learner_controller.h"
#include "app/studio/run/run_state.h"
#include "core/learn/run/experiment.h"

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QTableView;

namespace samuel::app {

class CompareLearnersWindow;
class SweepWindow;
class TransferWindow;
class EpisodePlayer;
class LearningCurveChart;
class PopulationModel;
class InstrumentsPanel;
class RobotPanel;
class SeedComposer;
class RuleEditorWindow;
struct PastRun;
struct Deployable;

/// The application window. GUI thread only.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Loads an experiment file; shows an error dialog (or returns false quietly when
    /// `quiet`) if it is bad. The current experiment stays when loading fails.
    bool openExperiment(const QString& path, bool quiet = false);
    /// Starts a run of the current experiment into outDir (a fresh folder when empty).
    bool startRun(const QString& outDir = {});
    /// Continues the run in dir.
    bool resumeRun(const QString& dir);
    /// Shows the run in dir as it stands, read-only, without running it: the curve, the last
    /// evaluated population with its statistics, the instruments, the interventions and the
    /// champion (watch, edit, deploy). The files are read off the GUI thread; runShown()
    /// follows, or a message saying what is wrong. `thenContinue`: go on running it after
    /// (Run → Continue this run), when it is not finished.
    /// `quiet`: no message box when it cannot be read (runOpenFailed() says why).
    bool openRun(const QString& dir, bool thenContinue = false, bool quiet = false);
    /// True while a past run (opened, stopped, failed or finished) is on show and nothing runs.
    bool showingPastRun() const;
    /// Where the run on show stands: everything the window says of the run is drawn from it.
    const RunState& runState() const { return run_; }
    /// Run → Pause, Resume, Step one generation, Stop.
    void pauseRun();
    void resumePausedRun();
    void stepRun();
    void stopRun();
    /// Shows the champion, the best of the last generation, the population row chosen or a
    /// baseline in the room view.
    void watch(const WatchTarget& what);
    /// watch() of a `--watch` text (WatchTarget::parse); false, changing nothing, when unknown.
    bool watch(const QString& what);
    /// Watches a reference learner's policy file (*.policy.json) in the room view, until
    /// something else is chosen. False, with a message unless quiet, when it cannot be read.
    bool watchPolicyFile(const QString& path, bool quiet = false);
    /// Opens the learner comparison (File → Compare learners) with these run directories;
    /// directories that cannot be read are reported.
    CompareLearnersWindow* compareLearners(const QStringList& dirs = {});
    /// The sweep window on a sweep directory (asks for one when dir is empty); nullptr when
    /// none was opened: the reason goes to *error when given, else to a message box.
    SweepWindow* openSweep(const QString& dir = {}, QString* error = nullptr);
    /// The transfer view (Run → Measure transfer…) on the champion on show, when there is
    /// one, with these profiles ticked when given (names or paths); nullptr, the reason in
    /// *error, when a profile cannot be read.
    TransferWindow* openTransfer(const QStringList& profiles = {}, QString* error = nullptr);

    /// Opens a rule-set file in a new editor window (an empty path: a new rule set).
    RuleEditorWindow* openRuleEditor(const QString& path = {});
    /// Adds a rule-set file to the current experiment's seeds (checked like every seed).
    void addSeed(const QString& path);
    /// Replaces the experiment's seeds and their weights (the seed composer's edits).
    void setSeeds(const QStringList& files, const std::vector<double>& weights);
    SeedComposer* seedComposer() const { return composer_; }
    /// Shows the robot connection panel (View → Robot connection): docked beside the room
    /// when the window is wide enough, else in a window of its own.
    void showRobotPanel();
    /// The robot panel's dock (floating on a small screen).
    QDockWidget* robotDock() const { return robotDock_; }
    /// The window as a person sees it: with the robot panel's own window, when it has one,
    /// where it stands beside it.
    QImage snapshot();
    /// Runs a rule set from the editor for one trial on the connected robot.
    void deployFromEditor(const core::RuleSet& rs, const QString& name);
    /// Saves a member's or the champion's rules (statistics included) as a .rules file; asks
    /// for the file when `path` is empty. False when not saved.
    bool saveRuleSetAs(const core::RuleSet& rs, const QString& name, const QString& path = {});
    /// Opens a member's or the champion's rules in a new editor window, not yet saved.
    RuleEditorWindow* editRuleSet(const core::RuleSet& rs, const QString& name);

    const core::Experiment& experiment() const { return experiment_; }
    /// Errors in the current experiment's seed files ("file:line:column: message"); while
    /// there are any, Start is disabled.
    const QStringList& seedProblems() const { return seedProblems_; }
    LearnerController* controller() const { return controller_; }
    LearningCurveChart* chart() const { return chart_; }
    EpisodePlayer* player() const { return player_; }
    PopulationModel* populationModel() const { return population_; }
    RobotPanel* robotPanel() const { return robot_; }
    /// The run directory on show in the status bar (empty when none).
    const QString& runDir() const { return runDir_; }
    /// The file Save experiment as… writes for a chosen name: always *.experiment.json.
    static QString experimentFileName(const QString& chosen);
    /// Where a file dialog of this kind ("experiments", "exports", …) starts: the folder of the
    /// file last chosen in one (QSettings), else fallback.
    static QString dialogDir(const QString& kind, const QString& fallback);
    /// Remembers file's folder for the next dialog of this kind.
    static void rememberDialogDir(const QString& kind, const QString& file);

signals:
    /// A run opened with openRun() is on show.
    void runShown(const QString& dir);
    /// openRun() could not read the run: why.
    void runOpenFailed(const QString& why);

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    static QString paperExperimentPath();
    // A checkable menu action that is a remembered boolean setting (QSettings key), applied
    // when made and on every toggle.
    QAction* addSettingToggle(QMenu* menu, const QString& text, const QString& name,
                              const QString& key, const QString& tip,
                              const std::function<void(bool)>& apply);
    void buildActions();  // the menus and the toolbar, in this order:
    void buildFileMenu();
    void addRunFileActions(QMenu* file);  // seeds, runs, policies, sweeps, export, quit
    void buildRunMenu();
    void buildViewMenu();
    void buildRunToolbar();
    void buildHelpMenu();  // main_window_help.cpp
    void buildLayout();
    QWidget* buildPopulationView();  // the population's table, with its title
    void buildRobotDock();
    void buildStatusBar();
    void setExperiment(const core::Experiment& e, const QString& path);
    // Draws the run's state in the status bar, the actions, the title and the robot panel:
    // the one place that writes them.
    void render();
    // The new run state, drawn.
    void setRunState(const RunState& s);
    // The experiment's first seed in the room view (before a run has a champion).
    void showFirstSeed();
    void onGeneration(const GenerationUpdate& u);
    // What a generation's news changes beside the chart: population, instruments, the
    // champion (the robot panel's, the room view's).
    void showGeneration(const GenerationUpdate& u);
    void showPastRun(const PastRun& p, bool thenContinue);
    // The robot panel's rule set to deploy: the champion on show, or nothing.
    void updateDeployable();
    std::optional<Deployable> deployableChampion() const;
    void onResumed(const ResumedRun& r);
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void saveExperimentAs();
    void editExperiment();  // the experiment panel (File → Experiment settings…)
    void chooseSeeds();
    void exportChart();
    void exportCsv();
    QString defaultRunDir() const;
    QString exportFallbackDir() const;
    void showRunDir(const QString& dir);

    core::Experiment experiment_;
    QString experimentPath_;
    LearnerController* controller_;
    EpisodePlayer* player_;
    LearningCurveChart* chart_;
    PopulationModel* population_;
    InstrumentsPanel* instruments_;
    SeedComposer* composer_ = nullptr;
    // An editor window wired to this window (seeds, deploy); it deletes itself on close.
    RuleEditorWindow* newEditor();
    RobotPanel* robot_ = nullptr;
    int lastDeployedChampion_ = -1;  // generation of the champion last offered to the robot
    QAction* robotDockAct_ = nullptr;
    class QDockWidget* robotDock_ = nullptr;
    // Docks the robot panel when the window leaves the room view, chart and population
    // their width beside it, else gives it a window of its own (a small screen).
    void placeRobotPanel();
    QMenu* viewMenu_ = nullptr;
    QStringList seedProblems_;  // errors in the experiment's seed files; Start is off while any
    QTableView* populationView_;
    QLabel* experimentLabel_;
    QLabel* generationLabel_;
    QLabel* timeLabel_;
    QProgressBar* progress_;
    QMenu* recentMenu_;
    QAction* settingsAct_ = nullptr;
    QAction *newAct_, *openAct_, *saveAct_, *seedsAct_, *resumeDirAct_, *exportChartAct_,
        *exportCsvAct_;
    QAction *startAct_, *pauseAct_, *resumeAct_, *stepAct_, *stopAct_, *overlayAct_;
    QAction* baselinesAct_ = nullptr;
    GenerationUpdate last_;
    bool haveUpdate_ = false;
    int selectedRow_ = -1;
    int watchedChampion_ = -1;  // generation of the champion on show
    CompareLearnersWindow* compare_ = nullptr;
    SweepWindow* sweep_ = nullptr;
    TransferWindow* transfer_ = nullptr;
    QLabel* runLink_ = nullptr;     // the run directory, a link that opens it
    BackgroundThread baselineJob_;  // measures the experiment's baselines for the chart
    BackgroundThread openJob_;      // reads a past run's files
    RunState run_;                  // the run on show; render() draws it
    int runSession_ = -1;           // the controller's session of the run on show (-1: none)
    QAction* openRunAct_ = nullptr;
    bool quietOpen_ = false;
    QAction* continueAct_ = nullptr;
    QString runDir_;
    bool watchingBaseline_ = false;
};

}  // namespace samuel::app
