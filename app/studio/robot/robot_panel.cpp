// The connection panel: connect, watch the robot's sensors, deploy, tally, stop.
#include "app/studio/robot/robot_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QSpinBox>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>
#include <cmath>

#include "app/robot/robot_client.h"
#include "app/studio/robot/robot_operator_bar.h"
#include "core/learn/measure/trials.h"
#include "core/robot/messages.h"
#include "core/robot/robot_spec.h"
#include "core/rules/rule_text.h"
#include "core/sim/layout.h"
#include "core/sim/profile.h"
#include "simview/room_view.h"

namespace samuel::app {

RobotPanel::RobotPanel(const core::Task& task, QWidget* parent)
    : QWidget(parent),
      client_(new RobotClient(task, this)),
      task_(task),
      simProfile_(core::loadProfile("reality")) {
    makeWidgets();
    const auto [topicsBox, topicsToggle] = makeTopicFields();
    setUpOperator();
    layOut(topicsBox, topicsToggle);
    connectSignals();
    setDeployable(std::nullopt);
    updateState();
}

void RobotPanel::makeWidgets() {
    url_ = new QLineEdit(QSettings().value("robot/url", "ws://127.0.0.1:9090").toString());
    url_->setToolTip("The robot's rosbridge WebSocket (samuel-robotd, or rosbridge on a robot)");
    secret_ = new QLineEdit(QSettings().value("robot/secret").toString());
    secret_->setEchoMode(QLineEdit::Password);
    secret_->setPlaceholderText("none");
    secret_->setToolTip("The robot's rosbridge secret, when it requires authentication");
    connect_ = new QPushButton("Connect");
    state_ = new QLabel("Not connected");
    state_->setWordWrap(true);
    sensors_ = new QLabel("—");
    sensors_->setObjectName("sensors");
    sensors_->setWordWrap(true);
    sensors_->setTextFormat(Qt::RichText);
    trials_ = new QSpinBox;
    trials_->setRange(1, 1000);
    trials_->setValue(15);  // the paper's series
    sends_ = new QLabel;
    sends_->setObjectName("deploySends");
    sends_->setWordWrap(true);
    deploy_ = new QPushButton("Deploy");
    deploy_->setToolTip(
        "Runs the rule set named above on the robot, decided here at 1 Hz, one trial per new "
        "layout");
    resume_ = new QPushButton("Resume series");
    resume_->setToolTip(
        "Runs the trials the lost connection left, on the layouts they would have had");
    resume_->setVisible(false);
    stop_ = new QPushButton("STOP (Esc)");
    stop_->setStyleSheet(
        "QPushButton { background: #c62828; color: white; font-weight: bold; }"
        "QPushButton:disabled { background: #d9a0a0; color: #f4e4e4; }");
    log_ = new QListWidget;
    log_->setWordWrap(true);  // a narrow dock still shows whole lines
    eachChampion_ = new QCheckBox("Deploy each new champion");
    eachChampion_->setToolTip(
        "While learning goes on, run one trial with every new champion "
        "when the robot is idle (the paper's Figure 1: the on-line system "
        "uses the current best behaviour)");
    latency_ = new QPushButton("Use measured latency");
    latency_->setToolTip(
        "Write half the measured round trip into the training profile's link "
        "delay, so the next run learns with the delay the robot has");
    tally_ = new QLabel("No trials yet");
    tally_->setObjectName("tally");
    tally_->setWordWrap(true);
    tally_->setTextFormat(Qt::RichText);
    room_ = new simview::RoomView;
    room_->setMinimumSize(240, 190);
    room_->setToolTip(
        "The robot as it reports itself: odometry pose, sonar and IR, on the layout of the "
        "current trial");
    room_->setSnapshot(simview::snapshotOfLayout(task_, {}));
}

void RobotPanel::connectSignals() {
    auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    esc->setContext(Qt::WindowShortcut);
    connect(esc, &QShortcut::activated, this, &RobotPanel::stopRobot);
    connect(stop_, &QPushButton::clicked, this, &RobotPanel::stopRobot);
    connect(connect_, &QPushButton::clicked, this, [this] {
        if (client_->isConnected())
            client_->disconnectFrom();
        else
            connectToRobot();
    });
    connect(deploy_, &QPushButton::clicked, this, [this] { deploy(trials_->value()); });
    connect(resume_, &QPushButton::clicked, this, &RobotPanel::resumeSeries);
    connect(latency_, &QPushButton::clicked, this, [this] {
        if (measuredDelay() < 0) return;
        emit useLatency(measuredDelay());
        addLog(
            QString("Training profile's link delay set to %1 s").arg(measuredDelay(), 0, 'f', 3));
    });
    connect(client_, &RobotClient::connected, this, [this] {
        addLog("Connected to " + url_->text());
        updateState();
    });
    connect(client_, &RobotClient::disconnected, this, [this] {
        addLog("Disconnected from " + url_->text());
        updateState();
    });
    connect(client_, &RobotClient::problem, this, [this](const QString& m) {
        addLog("⚠ " + m);
        updateState();
    });
    connect(client_, &RobotClient::authenticationFailed, this, [this](const QString& m) {
        addLog("⚠ The robot refused authentication (" + m + "): check the secret");
    });
    connect(client_, &RobotClient::stateUpdated, this, [this] {
        updateSensors();
        updateRoom();
        updateState();
    });
    connect(client_, &RobotClient::trialFinished, this, &RobotPanel::onTrial);
    connect(client_, &RobotClient::trialInterrupted, this, &RobotPanel::onInterrupted);
}

void RobotPanel::updateSensors() {
    if (!client_->isConnected() || !client_->state().complete()) {
        // Nothing live to show: no stale figures.
        sensors_->setText("—");
        sensors_->setEnabled(client_->isConnected());
        return;
    }
    sensors_->setEnabled(true);
    {
        const core::SensorState s = client_->sensors();
        auto v = [&](core::Attr a) { return QString::number(s[std::size_t(a)], 'f', 0); };
        sensors_->setText(QString("sonar F %1 L %2 R %3 B %4 in · IR F %5 L %6 R %7 in<br>"
                                  "range %8 in · bearing %9° · speed %10 in/s%11")
                              .arg(v(core::Attr::ForwardSonar), v(core::Attr::LeftSonar),
                                   v(core::Attr::RightSonar), v(core::Attr::RearSonar),
                                   v(core::Attr::ForwardIr), v(core::Attr::LeftIr),
                                   v(core::Attr::RightIr), v(core::Attr::Range),
                                   v(core::Attr::Bearing))
                              .arg(client_->state().odom.speed, 0, 'f', 1)
                              .arg(client_->state().estop ? " · <b>E-STOP</b>" : ""));
    }
}

RobotPanel::~RobotPanel() = default;

void RobotPanel::setUrl(const QString& url) {
    url_->setText(url);
}

void RobotPanel::connectToRobot() {
    QSettings().setValue("robot/url", url_->text());
    QSettings().setValue("robot/secret", secret_->text());
    client_->setSecret(secret_->text());
    if (!applyRobot()) return;
    state_->setText("Connecting…");
    client_->connectTo(QUrl(url_->text()));
}

double RobotPanel::measuredDelay() const {
    return client_->latencyMs() < 0 ? -1 : client_->latencyMs() / 2000.0;
}

void RobotPanel::stopRobot() {
    active_ = false;  // no further trials
    if (!client_->isConnected()) {
        addLog("STOP: not connected, nothing sent");
        updateState();
        return;
    }
    client_->stop();  // a running trial ends "stopped" (onTrial); nothing running, nothing logged
    addLog("STOP: zero velocity and e-stop sent");
    updateState();
}

void RobotPanel::addLog(const QString& line) {
    log_->addItem(line);
    log_->scrollToBottom();
}

void RobotPanel::updateRoom() {
    const auto& st = client_->state();
    simview::RoomSnapshot snap = simview::snapshotOfLayout(task_, {});
    // The boxes of the trial the robot was given; between trials the robot is in a room of
    // its own, whose boxes this panel does not know.
    const bool inTrial = client_->trialRunning();
    const bool settingUp = awaiting_ >= 0;  // the operator lays this layout out
    snap.boxes = inTrial || settingUp ? boxes_ : std::vector<core::Box>{};
    roomNote_->setText(
        inTrial     ? QString("Trial %1: its layout, as the robot was given it").arg(next_)
        : settingUp ? QString("Trial %1: the layout to set up").arg(awaiting_ + 1)
                    : QString("Between trials: the robot's own room (its boxes are not known "
                              "here)"));
    snap.hasRobot = st.haveOdom;
    if (st.haveOdom) {
        // In the room: odometry from the robot's start is placed at the task's start.
        const core::Pose pose = client_->roomPose();
        snap.robot = pose;
        if (inTrial && path_.empty() && readingsBeforePath_ > 0 &&
            std::hypot(pose.x - task_.startX, pose.y - task_.startY) > 24.0) {
            --readingsBeforePath_;  // still where the last trial ended
        } else if (inTrial && (path_.empty() || std::hypot(path_.back().x - pose.x,
                                                           path_.back().y - pose.y) > 0.5)) {
            path_.push_back(pose);
        }
    }
    snap.path = path_;
    snap.hasReadings = st.haveSonar && st.haveIr;
    snap.sonar = st.raw.sonar;
    snap.ir = st.raw.ir;
    snap.tactile = st.raw.tactile;
    room_->setSnapshot(snap);
}

bool RobotPanel::applyRobot() {
    core::robot::RobotSpec robot;
    try {
        robot = core::robot::loadRobotFile(robotFile_->currentData().toString().toStdString());
    } catch (const std::exception& e) {
        addLog("⚠ Robot file: " + QString::fromStdString(e.what()));
        state_->setText("Not connected · fix the robot file");
        return false;
    }
    // The topic fields rename samuel-robotd's topics (a robot file names its own).
    if (robot.name == "samuel-robotd")
        for (auto& [key, edit] : topicFields_) {
            const QString name =
                edit->text().trimmed().isEmpty() ? edit->placeholderText() : edit->text().trimmed();
            const std::string why =
                core::robot::setRobotTopic(robot, key + "=" + name.toStdString());
            if (!why.empty()) {
                addLog("⚠ Topic " + QString::fromStdString(why));
                state_->setText("Not connected · fix the topic names");
                edit->setFocus();
                return false;
            }
            QSettings().setValue("robot/topic/" + QString::fromStdString(key), name);
        }
    client_->setRobot(robot);
    return true;
}

QString RobotPanel::stateText() const {
    return state_->text();
}

void RobotPanel::updateState() {
    // Said from the client's own state: what runs is what the robot was asked and still does.
    const bool on = client_->isConnected(), running = client_->trialRunning();
    connect_->setText(on ? "Disconnect" : "Connect");
    url_->setEnabled(!on);
    secret_->setEnabled(!on);
    for (auto& [key, edit] : topicFields_) edit->setEnabled(!on);
    robotFile_->setEnabled(!on);
    probe_->setEnabled(!on);
    deploy_->setEnabled(on && !running && !active_ && deployable_.has_value());
    deploy_->setToolTip(deployable_ ? "Runs " + deployableText().mid(14) +
                                          " on the robot, decided here at 1 Hz, one trial "
                                          "per new layout"
                                    : "Nothing to deploy yet: no champion");
    resume_->setVisible(canResume());
    resume_->setEnabled(on && !running && canResume());
    latency_->setEnabled(on && client_->latencyMs() >= 0);
    stop_->setEnabled(on);
    QString s = on ? "Connected" : "Not connected";
    if (on && client_->latencyMs() >= 0)
        s += QString(" · round trip %1 ms").arg(client_->latencyMs(), 0, 'f', 1);
    if (running) s += QString(" · trial %1 of %2 running").arg(next_).arg(series_.wanted);
    if (!running && awaiting_ >= 0)
        s += QString(" · trial %1 of %2: waiting for the operator")
                 .arg(awaiting_ + 1)
                 .arg(series_.wanted);
    if (canResume())
        s += QString(" · series cut at trial %1 of %2")
                 .arg(series_.trials.back().index + 1)
                 .arg(series_.wanted);
    state_->setText(s);
    updateSensors();
    if (!on) updateRoom();
}

}  // namespace samuel::app
