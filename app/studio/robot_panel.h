#pragma once
/// The connection panel: connect to a robot over rosbridge, see its sensors live, deploy a
/// rule set for one trial or a series with a running tally, and stop it at any moment.

#include <QWidget>
#include <functional>

#include "core/rules/rule_set.h"
#include "core/sim/episode.h"
#include "core/sim/task.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace samuel::simview {
class RoomView;
}

namespace samuel::app {

class RobotClient;
struct RobotTrial;

/// A dock's content; GUI thread only.
class RobotPanel : public QWidget {
    Q_OBJECT
public:
    /// `ruleSetToDeploy` gives the rule set (and its name) the Deploy button sends.
    RobotPanel(const core::Task& task,
               std::function<std::pair<core::RuleSet, QString>()> ruleSetToDeploy,
               QWidget* parent = nullptr);
    ~RobotPanel() override;

    void setUrl(const QString& url);
    void connectToRobot();
    /// Runs the rule set on `trials` new layouts.
    void deploy(int trials);
    /// Runs a given rule set (e.g. the one open in the editor) on `trials` new layouts.
    void deployRuleSet(const core::RuleSet& rs, const QString& name, int trials);
    /// A new champion exists: with "Deploy each new champion" on and the robot idle, one trial.
    void championChanged(const core::RuleSet& rs, int generation);
    /// One-way link delay in seconds from the measured round trip (-1 before a measurement).
    double measuredDelay() const;
    /// Zero velocity and the e-stop, now.
    void stopRobot();

    RobotClient* client() const { return client_; }
    /// "successes / trials" of the current series.
    QString tally() const;
    QString stateText() const;
    /// The room view of the robot's reported pose and sensors on the current trial's layout.
    simview::RoomView* roomView() const { return room_; }

signals:
    void seriesFinished(int successes, int trials);
    /// "Use measured latency": the one-way delay (s) for the training profile's lag model.
    void useLatency(double seconds);

private:
    void onTrial(const RobotTrial& t);
    void updateState();
    /// Starts trial `index` of the series on its layout, with a fresh path in the room view.
    void startTrial(int index);
    void updateRoom();
    /// Reads the topic fields into the client's topics; false (and a log line) when refused.
    bool applyTopics();

    std::function<std::pair<core::RuleSet, QString>()> source_;
    RobotClient* client_;
    QLineEdit* url_;
    QLineEdit* secret_;
    QPushButton* connect_;
    QLabel* state_;
    QLabel* sensors_;
    QSpinBox* trials_;
    QPushButton* deploy_;
    QPushButton* stop_;
    QListWidget* log_;
    QPushButton* latency_;
    QCheckBox* eachChampion_;
    QLabel* tally_;
    std::vector<std::pair<std::string, QLineEdit*>> topicFields_;
    simview::RoomView* room_;
    core::Task task_;
    std::vector<core::Box> boxes_;  // the current trial's layout, as the robot was given it
    std::vector<core::Pose> path_;
    core::RuleSet deploying_;
    int wanted_ = 0, done_ = 0, successes_ = 0;
    // Trial t of a series runs on the layout `samuel test --seed 1` gives trial t.
    static std::uint64_t layoutOf(int trial);
};

}  // namespace samuel::app
