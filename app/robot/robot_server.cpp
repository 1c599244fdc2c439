// samuel-robotd's rosbridge v2 server over the robot stand-in.
#include "app/robot/robot_server.h"

#include <QDateTime>
#include <QPointer>
#include <QWebSocket>
#include <QWebSocketServer>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "app/robot/rosauth.h"
#include "core/sim/sensors.h"

namespace samuel::app {

namespace {
using nlohmann::json;
constexpr int kTickMs = 20;               // real time between simulation steps
constexpr qint64 kAuthSkewS = 60;         // how far a client's clock may be from ours
constexpr qint64 kAuthLifeS = 24 * 3600;  // the longest validity an auth may claim
const char* outcomeText(core::Outcome o) {
    return o == core::Outcome::Success     ? "success"
           : o == core::Outcome::Collision ? "collision"
                                           : "timeout";
}
}  // namespace

RobotServer::RobotServer(const core::Task& task, const core::Profile& profile, double timeScale,
                         QObject* parent)
    : QObject(parent),
      task_(task),
      profile_(profile),
      robot_(task, profile, 1),
      timeScale_(timeScale),
      server_(new QWebSocketServer("samuel-robotd", QWebSocketServer::NonSecureMode, this)) {
    connect(server_, &QWebSocketServer::newConnection, this, &RobotServer::onConnection);
    connect(&timer_, &QTimer::timeout, this, &RobotServer::tick);
    timer_.setTimerType(Qt::PreciseTimer);
}

RobotServer::~RobotServer() {
    // abort() emits disconnected at once, whose handler edits the map: walk a copy.
    auto clients = std::move(subscriptions_);
    subscriptions_.clear();
    for (auto& [c, topics] : clients) {
        c->disconnect(this);
        c->abort();
    }
}

bool RobotServer::listen(const QHostAddress& address, quint16 port, QString* error) {
    if (!server_->listen(address, port)) {
        if (error) *error = server_->errorString();
        return false;
    }
    timer_.start(kTickMs);
    return true;
}

void RobotServer::setFreeDriveLayout(std::uint64_t layoutSeed) {
    freeLayout_ = layoutSeed;
    robot_.startFreeDrive(layoutSeed);
}

quint16 RobotServer::port() const {
    return server_->serverPort();
}

void RobotServer::onConnection() {
    while (QWebSocket* c = server_->nextPendingConnection()) {
        c->setParent(this);
        // Nothing larger than a frame may even be buffered, logged in or not.
        c->setMaxAllowedIncomingMessageSize(core::robot::kMaxFrameBytes);
        c->setMaxAllowedIncomingFrameSize(core::robot::kMaxFrameBytes);
        subscriptions_[c];
        emit logLine("client connected from " + c->peerAddress().toString());
        connect(c, &QWebSocket::textMessageReceived, this,
                [this, c](const QString& t) { onText(c, t); });
        connect(c, &QWebSocket::binaryMessageReceived, this, [this, c](const QByteArray&) {
            emit logLine("refused a binary frame (rosbridge JSON only)");
            (void)c;
        });
        connect(c, &QWebSocket::disconnected, this, [this, c] {
            subscriptions_.erase(c);
            authenticated_.remove(c);
            c->deleteLater();
            // A client that goes away commands nothing: the watchdog stops the wheels.
            emit logLine("client disconnected");
        });
    }
}

void RobotServer::send(QWebSocket* client, const json& frame) {
    client->sendTextMessage(QString::fromStdString(frame.dump()));
}

void RobotServer::answer(QWebSocket* client, const core::robot::Frame& f, bool ok,
                         const json& values) {
    json r = {
        {"op", "service_response"}, {"service", f.service}, {"values", values}, {"result", ok}};
    if (!f.id.empty()) r["id"] = f.id;
    send(client, r);
}

void RobotServer::onText(QWebSocket* client, const QString& text) {
    const std::string bytes = text.toStdString();
    const auto decoded = core::robot::decodeFrame(bytes);
    if (!decoded.ok()) {
        emit logLine("refused a frame: " + QString::fromStdString(decoded.error));
        send(client, {{"op", "status"}, {"level", "error"}, {"msg", decoded.error}});
        // Before authentication, one bad frame is enough.
        if (!secret_.isEmpty() && !authenticated_.contains(client))
            client->close(QWebSocketProtocol::CloseCodePolicyViolated, "authentication required");
        return;
    }
    const core::robot::Frame& f = *decoded.value;
    if (!admitted(client, f)) return;
    if (f.op == "auth") return;  // an open server has nothing to check
    if (f.op == "subscribe") {
        if (generic() && refusedSubscription(f)) return;
        subscriptions_[client].insert(QString::fromStdString(f.topic));
    } else if (f.op == "unsubscribe") {
        subscriptions_[client].remove(QString::fromStdString(f.topic));
    } else if (f.op == "advertise" || f.op == "unadvertise") {
        // Nothing to set up: the topics are set when the server starts.
    } else if (f.op == "publish") {
        onPublish(f);
    } else if (f.op == "call_service") {
        onServiceCall(client, f);
    } else {
        send(client, {{"op", "status"}, {"level", "warning"}, {"msg", "unsupported op " + f.op}});
    }
}

bool RobotServer::admitted(QWebSocket* client, const core::robot::Frame& f) {
    if (secret_.isEmpty() || authenticated_.contains(client)) return true;
    // Nothing but `auth` until the client proves it knows the secret.
    if (f.op == "auth" && authenticate(f.args)) {
        authenticated_.insert(client);
        emit logLine("client authenticated");
        return false;
    }
    emit logLine(f.op == "auth"
                     ? "refused a bad auth; closing"
                     : "refused '" + QString::fromStdString(f.op) + "' before auth; closing");
    send(client, {{"op", "status"}, {"level", "error"}, {"msg", "authentication required"}});
    client->close(QWebSocketProtocol::CloseCodePolicyViolated, "authentication required");
    return false;
}

void RobotServer::onPublish(const core::robot::Frame& f) {
    if (f.topic == topics_.cmdVel) {
        const auto a = core::robot::decodeTwist(f.msg, task_);
        if (!a.ok()) {
            emit logLine("refused /cmd_vel: " + QString::fromStdString(a.error));
            return;
        }
        // The command reaches the wheels after the link's delay, or is lost (the e-stop does
        // neither: it is the base's own).
        if (lost()) return;
        const core::Action cmd = *a.value;
        const int ms = linkDelayMs();
        if (ms <= 0)
            robot_.command(cmd);
        else
            QTimer::singleShot(ms, this, [this, cmd] { robot_.command(cmd); });
    } else if (!generic() && f.topic == topics_.estop) {
        const auto b = core::robot::decodeBool(f.msg);
        if (b.ok() && *b.value) {
            robot_.engageEstop();
            emit logLine("e-stop engaged (latched)");
        }
    } else {
        emit logLine("ignored a publish on " + QString::fromStdString(f.topic));
    }
}

void RobotServer::onServiceCall(QWebSocket* client, const core::robot::Frame& f) {
    if (f.service == "/rosapi/topics" || f.service == "/rosapi/services")
        return answerRosapi(client, f);
    if (generic()) return answerNoSuchService(client, f);
    if (f.service == "/samuel/start_trial") {
        startTrialService(client, f);
    } else if (f.service == "/samuel/trial_status") {
        const core::robot::TrialStatus s = robot_.status();
        answer(client, f, true,
               {{"running", s.running},
                {"outcome", s.running ? "running" : outcomeText(s.outcome)},
                {"elapsed", s.elapsed},
                {"distance_m", s.distance * 0.0254},
                {"layout_seed", s.layoutSeed},
                {"steps", s.steps}});
    } else if (f.service == "/samuel/clear_estop") {
        robot_.clearEstop();
        emit logLine("e-stop cleared");
        answer(client, f, true, json::object());
    } else {
        answer(client, f, false, {{"error", "unknown service " + f.service}});
    }
}

void RobotServer::startTrialService(QWebSocket* client, const core::robot::Frame& f) {
    std::uint64_t seed = 0;
    if (f.args.is_object() && f.args.contains("layout_seed") &&
        f.args.at("layout_seed").is_number_unsigned())
        seed = f.args.at("layout_seed").get<std::uint64_t>();
    else if (f.args.is_object() && f.args.contains("layout_seed")) {
        answer(client, f, false, {{"error", "layout_seed must be a whole number >= 0"}});
        return;
    }
    robot_.startTrial(seed);
    sinceSensors_ = 0;
    sinceOdom_ = 0;
    emit logLine(QString("trial started on layout %1").arg(seed));
    // The start's stamp: a host tells this trial's readings from ones still on the wire.
    json started = {{"layout_seed", seed}};
    core::robot::setStamp(started, clock_);
    started["stamp"] = started["header"]["stamp"];
    started.erase("header");
    answer(client, f, true, started);
    publishSensors(true);
}

bool RobotServer::authenticate(const nlohmann::json& j) {
    // rosauth (rosauth.h); a MAC whose validity has ended is refused.
    if (!j.is_object()) return false;
    auto str = [&](const char* k) {
        return j.contains(k) && j.at(k).is_string()
                   ? QString::fromStdString(j.at(k).get<std::string>())
                   : QString();
    };
    auto num = [&](const char* k) -> std::optional<std::int64_t> {
        if (!j.contains(k) || !j.at(k).is_number_integer()) return std::nullopt;
        return j.at(k).get<std::int64_t>();
    };
    const auto t = num("t"), end = num("end");
    const QString mac = str("mac");
    if (!t || !end || mac.isEmpty()) return false;
    const QString want =
        rosauthMac(secret_, str("client"), str("dest"), str("rand"), *t, str("level"), *end);
    if (want != mac.toLower()) return false;
    // Fresh, bounded and used once: a recorded frame cannot be replayed.
    const qint64 now = QDateTime::currentSecsSinceEpoch();
    if (std::llabs(now - *t) > kAuthSkewS || *end < now || *end - *t > kAuthLifeS) return false;
    if (usedRands_.contains(str("rand"))) return false;
    usedRands_.insert(str("rand"));
    return true;
}

void RobotServer::tick() {
    const bool wasRunning = robot_.status().running;
    // Simulated time advances to each decision boundary (and odometry boundary) exactly, so
    // the readings a host decides on are taken at the whole periods an episode decides at,
    // and the odometry keeps its rate, whatever the tick.
    const double odomPeriod = odomRate_ > 0 ? 1.0 / odomRate_ : 1e9;
    double left = timeScale_ * kTickMs / 1000.0;
    while (left > 1e-12) {
        const double step =
            std::min({left, task_.decisionPeriod - sinceSensors_, odomPeriod - sinceOdom_});
        robot_.advance(step);
        clock_ += step;
        sinceSensors_ += step;
        sinceOdom_ += step;
        left -= step;
        const bool odomDue = sinceOdom_ >= odomPeriod - 1e-9;
        if (odomDue) sinceOdom_ = 0;
        if (generic()) {  // no decision bursts: the lidar and the odometry at their rate
            sinceSensors_ = 0;
            if (odomDue) publishGeneric();
            continue;
        }
        if (sinceSensors_ >= task_.decisionPeriod - 1e-9) {
            sinceSensors_ = 0;
            publishSensors(true);
        } else if (odomDue) {
            publishOdometry();
        }
    }
    if (wasRunning && !robot_.status().running)
        emit logLine(QString("trial ended: %1 after %2 steps")
                         .arg(outcomeText(robot_.status().outcome))
                         .arg(robot_.status().steps));
}

void RobotServer::publishSensors(bool withOdometry) {
    const core::RawSensors raw = robot_.sense();
    std::vector<std::pair<std::string, json>> messages;
    if (withOdometry)
        messages.emplace_back(topics_.odom, core::robot::odometryMessage(robot_.odometry()));
    messages.emplace_back(topics_.estop, core::robot::boolMessage(robot_.estopped()));
    messages.emplace_back(topics_.bumper, core::robot::uint32Message(raw.tactile));
    messages.emplace_back(topics_.ir, core::robot::ringMessage(raw.ir, 0, core::kIrMax, "ir"));
    messages.emplace_back(topics_.sonar, core::robot::ringMessage(raw.sonar, core::kSonarMin,
                                                                  core::kSonarMax, "sonar"));
    publish(messages);
}

void RobotServer::publishOdometry() {
    publish({{topics_.odom, core::robot::odometryMessage(robot_.odometry())}});
}

void RobotServer::publish(const std::vector<std::pair<std::string, json>>& messages) {
    // One delay for the whole burst, so its order holds on the wire.
    const int ms = linkDelayMs();
    for (auto& [client, topics] : subscriptions_)
        for (const auto& [topic, m] : messages)
            if (topics.contains(QString::fromStdString(topic))) {
                if (lost()) continue;
                json msg = m;
                if (msg.contains("header")) core::robot::setStamp(msg, clock_);
                const json frame = core::robot::publishFrame(topic, std::move(msg));
                if (ms <= 0) {
                    send(client, frame);
                } else {
                    // Guarded: a client may leave meanwhile (and its address be reused).
                    QPointer<QWebSocket> c = client;
                    QTimer::singleShot(ms, this, [this, c, frame] {
                        if (c && subscriptions_.count(c.data())) send(c.data(), frame);
                    });
                }
            }
}

bool RobotServer::lost() {
    return profile_.linkLoss > 0 && link_.chance(profile_.linkLoss);
}

int RobotServer::linkDelayMs() {
    if (profile_.delay <= 0) return 0;
    double d = profile_.delay;
    if (profile_.delayJitter > 0) d += link_.uniform(-profile_.delayJitter, profile_.delayJitter);
    return int(std::max(0.0, d) / timeScale_ * 1000.0);
}

}  // namespace samuel::app
