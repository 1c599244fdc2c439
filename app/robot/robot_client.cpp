// The host side of the robot link: topics in, a rule set's commands out.
#include "app/robot/robot_client.h"

#include "app/robot/rosauth.h"

#include <QDateTime>
#include <QRandomGenerator>
#include <QWebSocket>

namespace samuel::app {

namespace {
using nlohmann::json;
constexpr int kRepeatMs = 20;  // command repeat: keeps a 0.5 s watchdog fed up to 25x time
}  // namespace

RobotClient::RobotClient(const core::Task& task, QObject* parent)
    : QObject(parent),
      task_(task),
      socket_(new QWebSocket(QString(), QWebSocketProtocol::VersionLatest, this)) {
    qRegisterMetaType<RobotTrial>();
    connect(socket_, &QWebSocket::connected, this, [this] {
        connected_ = true;
        if (!secret_.isEmpty()) {
            // rosauth: mac = sha512(secret + client + dest + rand + t + level + end).
            const qint64 t = QDateTime::currentSecsSinceEpoch(), end = t + 24 * 3600;
            const QString rand = QString::number(QRandomGenerator::system()->generate64(), 16);
            const QString client = "samuel-studio", dest = "robot", level = "admin";
            const QString mac = rosauthMac(secret_, client, dest, rand, t, level, end);
            send({{"op", "auth"},
                  {"mac", mac.toStdString()},
                  {"client", client.toStdString()},
                  {"dest", dest.toStdString()},
                  {"rand", rand.toStdString()},
                  {"t", t},
                  {"level", level.toStdString()},
                  {"end", end}});
        }
        for (const std::string* t :
             {&topics.sonar, &topics.ir, &topics.bumper, &topics.odom, &topics.estop})
            send(core::robot::subscribeFrame(*t, ""));
        send(core::robot::advertiseFrame(topics.cmdVel, "geometry_msgs/Twist"));
        send(core::robot::advertiseFrame(topics.estop, "std_msgs/Bool"));
        emit connected();
    });
    connect(socket_, &QWebSocket::disconnected, this, [this] {
        const bool was = connected_;
        connected_ = false;
        repeat_.stop();
        // The connection first, then the trial it cut short.
        if (was) emit disconnected();
        if (running_) {
            running_ = false;
            trial_.outcome = "stopped";
            emit trialFinished(trial_);
        }
    });
    connect(socket_, &QWebSocket::textMessageReceived, this, &RobotClient::onText);
    connect(socket_, qOverload<QAbstractSocket::SocketError>(&QWebSocket::error), this,
            [this](QAbstractSocket::SocketError) { emit problem(socket_->errorString()); });
    repeat_.setInterval(kRepeatMs);
    connect(&repeat_, &QTimer::timeout, this, &RobotClient::publishCommand);
}

RobotClient::~RobotClient() = default;

void RobotClient::connectTo(const QUrl& url) {
    socket_->open(url);
}

void RobotClient::disconnectFrom() {
    if (running_) stop();
    socket_->close();
}

void RobotClient::send(const json& frame) {
    if (socket_->state() == QAbstractSocket::ConnectedState)
        socket_->sendTextMessage(QString::fromStdString(frame.dump()));
}

std::string RobotClient::call(const std::string& service, json args) {
    callClock_.restart();
    std::string id = "c" + std::to_string(nextId_++);
    send(core::robot::callServiceFrame(service, std::move(args), id));
    return id;
}

void RobotClient::publishCommand() {
    send(core::robot::publishFrame(topics.cmdVel, core::robot::twistMessage(command_, task_)));
}

core::SensorState RobotClient::sensors() const {
    return core::robot::virtualSensorsOf(state_, task_, trial_.decisions);
}

void RobotClient::runTrial(const core::RuleSet& rs, std::uint64_t layoutSeed) {
    rules_ = std::make_unique<core::RuleSet>(rs);
    interpreter_ = std::make_unique<core::Interpreter>(*rules_);
    interpreter_->beginEpisode(layoutSeed);
    trial_ = {};
    trial_.layoutSeed = layoutSeed;
    command_ = {};
    running_ = true;
    started_ = false;
    state_ = {};
    call("/samuel/start_trial", {{"layout_seed", layoutSeed}});
}

void RobotClient::stop() {
    command_ = {};
    publishCommand();
    send(core::robot::publishFrame(topics.estop, core::robot::boolMessage(true)));
    repeat_.stop();
    if (running_) {
        running_ = false;
        trial_.outcome = "stopped";
        emit trialFinished(trial_);
    }
}

void RobotClient::clearEstop() {
    call("/samuel/clear_estop", json::object());
}

void RobotClient::onText(const QString& text) {
    const auto f = core::robot::decodeFrame(text.toStdString());
    if (!f.ok()) {
        emit problem("refused a frame from the robot: " + QString::fromStdString(f.error));
        return;
    }
    if (f.value->op == "publish") {
        const std::string why =
            core::robot::applyMessage(state_, topics, f.value->topic, f.value->msg);
        if (!why.empty()) {
            emit problem("refused a message: " + QString::fromStdString(why));
            return;
        }
        // The odometry closes each burst of readings: decide then.
        if (f.value->topic == topics.odom) {
            emit stateUpdated();
            if (running_ && started_ && state_.complete()) decide();
        }
    } else if (f.value->op == "service_response") {
        latencyMs_ = double(callClock_.nsecsElapsed()) / 1e6;
        const json& v = f.value->values;
        if (f.value->service == "/samuel/start_trial" && running_) {
            if (!f.value->result) {
                running_ = false;
                trial_.outcome = "refused";
                emit problem("the robot refused the trial");
                emit trialFinished(trial_);
                return;
            }
            started_ = true;
            repeat_.start();
        } else if (f.value->service == "/samuel/trial_status" && running_ && started_ &&
                   f.value->id == statusId_ && v.is_object()) {
            // Only the answer to this trial's last question counts; a malformed one is ignored.
            if (!v.contains("running") || !v.at("running").is_boolean()) return;
            if (v.at("running").get<bool>()) return;
            running_ = false;
            command_ = {};
            repeat_.stop();
            publishCommand();
            trial_.outcome = v.contains("outcome") && v.at("outcome").is_string()
                                 ? v.at("outcome").get<std::string>()
                                 : "timeout";
            emit trialFinished(trial_);
        }
    }
}

void RobotClient::decide() {
    const core::Decision d = interpreter_->decide(sensors(), command_);
    command_ = d.action;
    ++trial_.decisions;
    publishCommand();
    statusId_ = call("/samuel/trial_status", json::object());
}

}  // namespace samuel::app
