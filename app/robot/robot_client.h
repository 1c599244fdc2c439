#pragma once
/// The host side of the robot link: a rosbridge v2 client (Qt WebSockets) that follows the
/// topics its robot file names, and runs a rule set on the robot at the decision rate, as in the
/// paper (velocity commands over the link, decided on the host). A trial is run by the robot's
/// trial services (samuel-robotd) or judged by the host (a real robot: core::robot::HostTrial).
/// Used by the connection panel and `samuel deploy`. GUI (or main) thread only.

#include <QElapsedTimer>
#include <QObject>
#include <QSet>
#include <QStringList>
#include <QTimer>
#include <QUrl>
#include <memory>
#include <optional>

#include "core/learn/ga/interpreter.h"
#include "core/robot/host_trial.h"
#include "core/robot/messages.h"
#include "core/robot/robot_state.h"

class QWebSocket;

namespace samuel::app {

/// How one trial on the robot ended, as the robot's trial service or the host's judge says.
struct RobotTrial {
    std::uint64_t layoutSeed = 0;
    /// "success", "collision", "timeout", "stopped" (STOP or the host's time limit),
    /// "refused" (the robot would not start it) or "interrupted" (the link went down).
    std::string outcome;
    /// Decision periods the trial lasted: the robot's own step count when it reports one (a
    /// timeout is then exactly the task's maxSteps, as in simulation), else the decisions made.
    int decisions = 0;
    /// Of those, periods whose reading never arrived here (lost on the link): the last command
    /// held through them.
    int missed = 0;
    /// Why a trial was refused or interrupted, in the robot's words where it gave any.
    std::string reason;
};

/// Empty when `url` is a rosbridge URL (ws://HOST:PORT, or wss:// behind TLS), else the reason.
QString checkRobotUrl(const QUrl& url);

/// One connection to one robot.
class RobotClient : public QObject {
    Q_OBJECT
public:
    explicit RobotClient(const core::Task& task, QObject* parent = nullptr);
    ~RobotClient() override;

    /// With a secret, the client authenticates first (rosbridge `auth`, the rosauth MAC).
    void setSecret(const QString& secret) { secret_ = secret; }
    /// Connects; with `follow` false the client subscribes to nothing and advertises nothing
    /// (a probe that only asks the robot's rosapi).
    void connectTo(const QUrl& url, bool follow = true);
    /// Calls any service of the robot's; the answer comes as serviceAnswered() with the id.
    QString callService(const QString& service, const nlohmann::json& args);
    void disconnectFrom();
    bool isConnected() const { return connected_; }
    /// Runs `rs` for one trial on the robot's layout `layoutSeed`; false (and nothing sent)
    /// when not connected or a trial already runs.
    bool runTrial(const core::RuleSet& rs, std::uint64_t layoutSeed);
    bool trialRunning() const { return running_; }
    /// The trial running now, or the last one.
    const RobotTrial& currentTrial() const { return trial_; }
    /// Stops at once: zero velocity, the e-stop (when the robot has one), and the trial (if any)
    /// ends as "stopped".
    void stop();
    /// Clears the robot's e-stop through its service, when the robot file names one.
    void clearEstop();
    /// The robot: its topics and types, how readings become sensors, who runs trials. Set
    /// before connectTo().
    void setRobot(const core::robot::RobotSpec& robot) { robot_ = robot; }
    const core::robot::RobotSpec& robot() const { return robot_; }
    /// The robot's pose in the room (its odometry in the robot file's frame).
    core::Pose roomPose() const;
    /// Subscribed topics that have delivered nothing since the connection: "/scan
    /// (sensor_msgs/LaserScan)" each.
    QStringList silentTopics() const;
    /// True when the robot refused this client's authentication (or demanded one it lacked)
    /// since the last connectTo(): the only case where a secret is the fix.
    bool authenticationRefused() const { return authRefused_; }

    const core::robot::RobotState& state() const { return state_; }
    /// The virtual sensors of the robot's last complete reading.
    core::SensorState sensors() const;
    /// Round trip of the last service call, in milliseconds (-1 before the first).
    double latencyMs() const { return latencyMs_; }

signals:
    void connected();
    /// The link is down (closed by either side, or lost); the state has been cleared.
    void disconnected();
    /// The link went down while `trial` ran (emitted after disconnected()): it neither
    /// succeeded nor failed, and trialFinished() does not follow.
    void trialInterrupted(const samuel::app::RobotTrial& trial);
    /// The robot refused authentication; the link closes.
    void authenticationFailed(const QString& why);
    /// A refused message or a socket error, for the log.
    void problem(const QString& what);
    /// A new reading from the robot.
    void stateUpdated();
    void trialFinished(const samuel::app::RobotTrial& trial);
    /// The answer to callService(): its id, whether the call succeeded, and its values.
    void serviceAnswered(const QString& id, bool ok, const nlohmann::json& values);

private:
    void onText(const QString& text);
    // A fresh sonar ring (it closes each burst of readings): decide when it is this trial's
    // next step, else only ask how the trial stands.
    void onReading();
    // A reading in a trial the host judges: begin, decide or end.
    void onHostReading();
    void decide(int step);
    void finish(const std::string& outcome, std::optional<int> robotSteps);
    void refuse(const std::string& reason);
    // The wheels stopped and the trial's timers with them.
    void halt();
    // The clock a host-judged trial runs on: the robot's, else the host's (s).
    double now() const;
    void checkSilence();
    void send(const nlohmann::json& frame);
    std::string call(const std::string& service, nlohmann::json args);  // returns the id
    void publishCommand();
    void noteAuthRefused(const QString& why);

    core::Task task_;
    core::robot::RobotSpec robot_ = core::robot::standInRobot();
    QWebSocket* socket_;
    bool connected_ = false;
    core::robot::RobotState state_;
    std::unique_ptr<core::RuleSet> rules_;
    std::unique_ptr<core::Interpreter> interpreter_;
    bool running_ = false;
    bool started_ = false;  // start_trial answered
    RobotTrial trial_;
    int made_ = 0;                      // decisions made in this trial
    std::vector<int> decided_;          // the robot steps they were made at
    int step_ = -1;                     // the robot step of the last decision
    std::optional<double> startStamp_;  // the robot's clock at the trial's start
    core::Action command_;
    QTimer repeat_;  // the watchdog wants commands more often than decisions
    QElapsedTimer callClock_;
    double latencyMs_ = -1;
    int nextId_ = 1;
    std::string statusId_;                        // the trial_status call whose answer counts
    std::optional<core::robot::HostTrial> host_;  // a trial the host judges
    QElapsedTimer hostClock_;  // since the trial started: the clock when the robot stamps nothing
    QTimer silence_;           // a while after connecting: say which topics gave nothing
    QTimer ready_;             // a host trial whose readings never come is refused
    QSet<QString> heard_;      // topics that delivered since the connection
    QString secret_;
    bool authRefused_ = false;
    bool follow_ = true;
};

}  // namespace samuel::app

Q_DECLARE_METATYPE(samuel::app::RobotTrial)
