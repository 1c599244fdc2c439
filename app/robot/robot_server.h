#pragma once
/// The rosbridge v2 server of `samuel-robotd`: serves a core::robot::StandIn over WebSocket
/// (docs/robot-protocol.md). Publishes the rings and bumper at the decision rate and the
/// odometry at its own rate (10 Hz by default) to subscribers, each stamped with the robot's
/// simulated clock, applies /cmd_vel (in trials and outside them) and /estop, and offers the
/// trial services. Everything runs on
/// the thread that owns it (Qt's asynchronous sockets); simulated time advances on a timer,
/// `timeScale` times faster than real time.

#include <QHostAddress>
#include <QObject>
#include <QSet>
#include <QTimer>
#include <map>
#include <memory>
#include <string>

#include "core/robot/stand_in.h"

class QWebSocket;
class QWebSocketServer;

namespace samuel::app {

/// One robot, any number of clients.
class RobotServer : public QObject {
    Q_OBJECT
public:
    RobotServer(const core::Task& task, const core::Profile& profile, double timeScale,
                QObject* parent = nullptr);
    ~RobotServer() override;

    /// Starts listening; false with the reason in `error` (e.g. the port is taken).
    bool listen(const QHostAddress& address, quint16 port, QString* error);
    quint16 port() const;
    /// With a secret, clients must authenticate (rosbridge `auth`, the rosauth MAC) before
    /// they can read or command anything; empty: open.
    void setSecret(const QString& secret) { secret_ = secret; }
    core::robot::StandIn& robot() { return robot_; }
    const core::robot::Topics& topics() const { return topics_; }
    /// The topic names it serves (`--topic`); set before clients connect.
    void setTopics(const core::robot::Topics& topics) { topics_ = topics; }
    /// Odometry messages per simulated second (`--odom-rate`, default 10).
    void setOdometryRate(double hz) { odomRate_ = hz; }
    double odometryRate() const { return odomRate_; }
    /// The layout `/cmd_vel` drives on outside trials (`--layout`), robot at the start.
    void setFreeDriveLayout(std::uint64_t layoutSeed);
    std::uint64_t freeDriveLayout() const { return freeLayout_; }
    /// Generic mode (`--generic`): a robot off the shelf. No /samuel services (a call is
    /// answered as rosbridge answers one to a service that does not exist), no rings, bumper or
    /// e-stop; a `/scan` of `beams` beams from angle_min -π (no return as null, as ROS 1's
    /// rosbridge sends it) and `/odom` from where the base started, both at the odometry rate
    /// with ROS 1 stamps; subscriptions with an empty or a wrong type refused as rosbridge does.
    void setGeneric(int beams);
    bool generic() const { return beams_ > 0; }
    /// Generic mode: the operator puts the robot at the start of `layoutSeed`'s room (the
    /// stand-in's own means; a host never uses it). Its odometry goes on from where it was, as
    /// a base's wheels do when it is carried.
    void place(std::uint64_t layoutSeed);

signals:
    /// A line for the log (stderr in samuel-robotd): connections, refusals, trials.
    void logLine(const QString& line);

private:
    void onConnection();
    void onText(QWebSocket* client, const QString& text);
    // onText's steps: whether the client may speak yet (auth), a publish, a service call.
    bool admitted(QWebSocket* client, const core::robot::Frame& f);
    void onPublish(const core::robot::Frame& f);
    void onServiceCall(QWebSocket* client, const core::robot::Frame& f);
    void startTrialService(QWebSocket* client, const core::robot::Frame& f);
    void tick();
    // The rings and the bumper (one burst, the sonar last: it closes the burst); with the
    // odometry too when `withOdometry`.
    void publishSensors(bool withOdometry);
    void publishOdometry();
    void publish(const std::vector<std::pair<std::string, nlohmann::json>>& messages);
    void send(QWebSocket* client, const nlohmann::json& frame);
    void answer(QWebSocket* client, const core::robot::Frame& f, bool ok,
                const nlohmann::json& values);

    // The profile's link: how long a message takes on the wire, in real milliseconds.
    int linkDelayMs();
    // True when the profile's link loses this message.
    bool lost();

    core::Task task_;
    core::Profile profile_;
    core::Rng link_{2};
    core::robot::StandIn robot_;
    core::robot::Topics topics_;
    double timeScale_;
    double sinceSensors_ = 0;
    double sinceOdom_ = 0;
    double odomRate_ = 10;
    double clock_ = 0;     // simulated seconds since the server started: the readings' stamps
    int beams_ = 0;        // generic mode's lidar beams; 0: samuel-robotd's own protocol
    core::Pose odomBase_;  // generic: the odometry where the robot was last placed
    core::Pose placedAt_;  // generic: the room pose it was placed at
    core::robot::Odometry genericOdometry() const;
    // Generic mode: true (and logged) when a subscription is refused as rosbridge refuses it.
    bool refusedSubscription(const core::robot::Frame& f);
    // rosapi's /rosapi/topics and /rosapi/services, as a standard rosbridge launch offers them.
    void answerRosapi(QWebSocket* client, const core::robot::Frame& f);
    // Generic mode: the answer rosbridge gives a call to a service that does not exist.
    void answerNoSuchService(QWebSocket* client, const core::robot::Frame& f);
    void publishGeneric();
    // The type a generic robot's topic has, empty for a topic it does not publish.
    std::string genericType(const std::string& topic) const;
    std::uint64_t freeLayout_ = 0;
    QWebSocketServer* server_;
    QTimer timer_;
    // Checks an `auth` frame's fields (Frame::args) against the secret.
    bool authenticate(const nlohmann::json& fields);
    std::map<QWebSocket*, QSet<QString>> subscriptions_;  // client → topics
    QSet<QWebSocket*> authenticated_;
    QSet<QString> usedRands_;  // rosauth nonces already accepted
    QString secret_;
};

}  // namespace samuel::app
