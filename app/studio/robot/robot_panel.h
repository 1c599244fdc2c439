#pragma once
/// The connection panel: connect to a robot over rosbridge, see its sensors live, deploy a
/// rule set for one trial or a series with a running tally beside the simulation's on the same
/// layouts, stop it at any moment, and resume a series the link cut short.

#include <QDateTime>
#include <QWidget>
#include <functional>
#include <optional>
#include <utility>

#include "app/robot/deploy_record.h"
#include "core/rules/rule_set.h"
#include "core/sim/episode.h"
#include "core/sim/task.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace samuel::simview {
class RoomView;
}

namespace samuel::app {

class RobotClient;
class RobotOperatorBar;
class RobotProbe;
struct RobotTrial;

/// What *Deploy* sends, and what the panel says about it.
struct Deployable {
    core::RuleSet rules;  ///< sent exactly as given
    QString name;         ///< e.g. "champion of generation 35"; empty: said from generation
    QString file;         ///< the file it was read from or saved as, if any
    int generation = -1;  ///< the generation it is the champion of, or -1
    double simulatedSuccess = -1;  ///< success rate in simulation (0–1), or -1: not measured
    int simulatedTrials = 0;       ///< the trials that rate was measured on
};

/// A dock's content; GUI thread only.
class RobotPanel : public QWidget {
    Q_OBJECT
public:
    explicit RobotPanel(const core::Task& task, QWidget* parent = nullptr);
    ~RobotPanel() override;

    void setUrl(const QString& url);
    void connectToRobot();

    /// What Deploy sends from now on; nothing (the default) disables Deploy and says so.
    void setDeployable(const std::optional<Deployable>& deployable);
    const std::optional<Deployable>& deployable() const { return deployable_; }
    /// The panel's line about it: "Deploy sends: champion of generation 35 (champion.rules,
    /// 81.5 % on 200 simulated trials)", or "Nothing to deploy yet: no champion".
    QString deployableText() const;
    /// Where each deploy is saved, as DIR/deploys/YYYYMMDD-HHMMSS.json (the run directory);
    /// empty: deploys are not saved.
    void setRunDirectory(const QString& dir);
    /// The file the last series was saved to (empty when none).
    QString lastDeployFile() const { return lastFile_; }

    /// Runs the deployable on `trials` new layouts; nothing when there is none.
    void deploy(int trials);
    /// Runs a given rule set (e.g. the one open in the editor) on `trials` new layouts, named
    /// as `name` in the log; `generation`: the champion it is, or -1.
    void deployRuleSet(const core::RuleSet& rs, const QString& name, int trials,
                       int generation = -1);
    /// A new champion: it becomes the deployable, and with "Deploy each new champion" on and
    /// the robot idle it runs one trial.
    void championChanged(const Deployable& champion);
    /// Runs the trials a lost link left of the last series, on the layouts they would have had.
    void resumeSeries();
    /// True when a series was cut short and trials of it remain.
    bool canResume() const;
    /// One-way link delay in seconds from the measured round trip (-1 before a measurement).
    double measuredDelay() const;
    /// Zero velocity and the e-stop, now.
    void stopRobot();

    RobotClient* client() const { return client_; }
    /// The robot's tally of the current series: "successes / trials" when every trial ended on
    /// its own, else "successes / completed completed, I interrupted, N not run" (and stopped).
    QString tally() const;
    /// The simulation's tally on the completed trials' layouts, "successes / trials".
    QString simulatedTally() const;
    QString stateText() const;
    /// The room view of the robot's reported pose and sensors on the current trial's layout.
    simview::RoomView* roomView() const { return room_; }
    /// Chooses the robot file (a shipped name or a path); false, with the reason logged, when
    /// it does not load. Takes effect at the next connection.
    bool setRobotFile(const QString& nameOrPath);
    /// The operator's row (trials the host judges).
    RobotOperatorBar* operatorBar() const { return operator_; }
    /// Probes the robot at the URL: its topics through rosapi, a robot file guessed from them
    /// written under the application's data folder and chosen (said in the log).
    void probe() { probeRobot(); }

signals:
    void seriesFinished(int successes, int trials);
    /// "Use measured latency": the one-way delay (s) for the training profile's lag model.
    void useLatency(double seconds);

private:
    void onTrial(const RobotTrial& t);
    void onInterrupted(const RobotTrial& t);
    void updateState();
    void updateSensors();
    void updateTally();
    /// Starts trial `index` of the series on its layout, with a fresh path in the room view.
    void startTrial(int index);
    void beginSeries(const core::RuleSet& rs, const QString& name, const QString& file,
                     int generation, int trials);
    void endSeries();
    /// Trial `next` of the series, or its end when none is left.
    void continueSeries(int next);
    void saveSeries();
    void updateRoom();
    void addLog(const QString& line);
    /// The chosen robot file, with the topic fields when it is samuel-robotd's, into the
    /// client; false (and a log line) when refused.
    bool applyRobot();
    // Trials the host judges: the operator sets the room up first (robot_panel_operator.cpp).
    bool hostTrials() const;
    void askOperator(int index);
    void operatorStart();
    void operatorSkip();
    void correctLast(const QString& outcome);
    void exportRoom();
    void setUpOperator();
    // The constructor's steps: the widgets, the topic fields (a box and its toggle), the
    // layout, and the signals.
    void makeWidgets();
    std::pair<QWidget*, QToolButton*> makeTopicFields();
    void layOut(QWidget* topicsBox, QToolButton* topicsToggle);
    void connectSignals();
    // Probe: asks the robot's rosapi what it offers, writes the guessed robot file, chooses it.
    void probeRobot();

    RobotClient* client_;
    QLineEdit* url_;
    QLineEdit* secret_;
    QPushButton* connect_;
    QLabel* state_;
    QLabel* sensors_;
    QLabel* sends_;
    QSpinBox* trials_;
    QPushButton* deploy_;
    QPushButton* resume_;
    QPushButton* stop_;
    QListWidget* log_;
    QPushButton* latency_;
    QCheckBox* eachChampion_;
    QLabel* tally_;
    std::vector<std::pair<std::string, QLineEdit*>> topicFields_;
    QWidget* topicsRow_ = nullptr;
    QComboBox* robotFile_;
    QPushButton* probe_;
    RobotProbe* probing_;
    RobotOperatorBar* operator_;
    int awaiting_ = -1;  // the trial the operator is asked to set up, or -1
    simview::RoomView* room_;
    core::Task task_;
    std::vector<core::Box> boxes_;  // the current trial's layout, as the robot was given it
    std::vector<core::Pose> path_;
    // The path starts once the robot stands at this trial's start (a reading from where the
    // last trial ended is no part of it); after a few readings elsewhere it starts anyway.
    int readingsBeforePath_ = 0;
    QLabel* roomNote_ = nullptr;  // which room the view shows: a trial's layout, or none
    // A champion that came while the robot was busy (Deploy each new champion): the newest
    // is deployed once it is free.
    bool championQueued_ = false;
    std::optional<Deployable> deployable_;
    core::Profile simProfile_;  // the simulation's verdict on the robot's layouts
    QString runDir_, lastFile_;
    // The series: what runs, its record so far, and where it stands.
    core::RuleSet deploying_;
    DeployRecord series_;
    bool active_ = false;  // trials of the series are still to run in this go
    int next_ = 0;         // the index of the next trial to start
    // Trial t of a series runs on the layout `samuel test --seed 1` gives trial t.
    static std::uint64_t layoutOf(int trial);
};

}  // namespace samuel::app
