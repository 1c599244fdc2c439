#pragma once
/// The host side of the robot link: a rosbridge v2 client (Qt WebSockets) that follows the
/// robot's topics, and runs a rule set on the robot at the decision rate, as in the paper
/// (velocity commands over the link, decided on the host). Used by the connection panel and
/// `samuel deploy`. GUI (or main) thread only: Qt's asynchronous sockets.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <QUrl>
#include <memory>
#include <optional>

#include "core/learn/interpreter.h"
#include "core/robot/messages.h"

class QWebSocket;

namespace samuel::app {

/// How one trial on the robot ended, as the robot's trial service reports it.
struct RobotTrial {
    std::uint64_t layoutSeed = 0;
    std::string outcome;  ///< "success", "collision", "timeout", or "stopped"
    int decisions = 0;
};

/// One connection to one robot.
class RobotClient : public QObject {
    Q_OBJECT
public:
    explicit RobotClient(const core::Task& task, QObject* parent = nullptr);
    ~RobotClient() override;

    /// With a secret, the client authenticates first (rosbridge `auth`, the rosauth MAC).
    void setSecret(const QString& secret) { secret_ = secret; }
    void connectTo(const QUrl& url);
    void disconnectFrom();
    bool isConnected() const { return connected_; }
    /// Runs `rs` for one trial on the robot's layout `layoutSeed`.
    void runTrial(const core::RuleSet& rs, std::uint64_t layoutSeed);
    bool trialRunning() const { return running_; }
    /// Stops at once: zero velocity, the e-stop, and the trial (if any) ends as "stopped".
    void stop();
    /// Clears the robot's e-stop.
    void clearEstop();

    const core::robot::RobotState& state() const { return state_; }
    /// The virtual sensors of the robot's last complete reading.
    core::SensorState sensors() const;
    /// Round trip of the last service call, in milliseconds (-1 before the first).
    double latencyMs() const { return latencyMs_; }
    core::robot::Topics topics;

signals:
    void connected();
    void disconnected();
    /// A refused message or a socket error, for the log.
    void problem(const QString& what);
    /// A new reading from the robot.
    void stateUpdated();
    void trialFinished(const samuel::app::RobotTrial& trial);

private:
    void onText(const QString& text);
    void decide();
    void send(const nlohmann::json& frame);
    std::string call(const std::string& service, nlohmann::json args);  // returns the id
    void publishCommand();

    core::Task task_;
    QWebSocket* socket_;
    bool connected_ = false;
    core::robot::RobotState state_;
    std::unique_ptr<core::RuleSet> rules_;
    std::unique_ptr<core::Interpreter> interpreter_;
    bool running_ = false;
    bool started_ = false;  // start_trial answered
    RobotTrial trial_;
    core::Action command_;
    QTimer repeat_;  // the watchdog wants commands more often than decisions
    QElapsedTimer callClock_;
    double latencyMs_ = -1;
    int nextId_ = 1;
    std::string statusId_;  // the trial_status call whose answer counts
    QString secret_;
};

}  // namespace samuel::app

Q_DECLARE_METATYPE(samuel::app::RobotTrial)
