// The connection panel: connect, watch the robot's sensors, deploy, tally, stop.
#include "app/studio/robot_panel.h"

#include <QCheckBox>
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
#include "core/learn/trials.h"
#include "core/robot/messages.h"
#include "core/sim/layout.h"
#include "simview/room_view.h"

namespace samuel::app {

RobotPanel::RobotPanel(const core::Task& task,
                       std::function<std::pair<core::RuleSet, QString>()> ruleSetToDeploy,
                       QWidget* parent)
    : QWidget(parent),
      source_(std::move(ruleSetToDeploy)),
      client_(new RobotClient(task, this)),
      task_(task) {
    url_ = new QLineEdit(QSettings().value("robot/url", "ws://127.0.0.1:9090").toString());
    url_->setToolTip("The robot's rosbridge WebSocket (samuel-robotd, or rosbridge on a robot)");
    secret_ = new QLineEdit(QSettings().value("robot/secret").toString());
    secret_->setEchoMode(QLineEdit::Password);
    secret_->setPlaceholderText("none");
    secret_->setToolTip("The robot's rosbridge secret, when it requires authentication");
    connect_ = new QPushButton("Connect");
    state_ = new QLabel("Not connected");
    sensors_ = new QLabel("—");
    sensors_->setWordWrap(true);
    sensors_->setTextFormat(Qt::RichText);
    trials_ = new QSpinBox;
    trials_->setRange(1, 1000);
    trials_->setValue(15);  // the paper's series
    deploy_ = new QPushButton("Deploy champion");
    deploy_->setToolTip(
        "Runs the champion (or, before there is one, the best seed) on the robot, "
        "decided here at 1 Hz, one trial per new layout");
    stop_ = new QPushButton("STOP (Esc)");
    stop_->setStyleSheet("QPushButton { background: #c62828; color: white; font-weight: bold; }");
    log_ = new QListWidget;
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
    room_ = new simview::RoomView;
    room_->setMinimumSize(240, 190);
    room_->setToolTip(
        "The robot as it reports itself: odometry pose, sonar and IR, on the layout of the "
        "current trial");
    room_->setSnapshot(simview::snapshotOfLayout(task_, {}));

    // Topic names, for a robot whose topics live under a namespace; remembered.
    auto* topicsBox = new QWidget;
    auto* topicsForm = new QFormLayout(topicsBox);
    topicsForm->setContentsMargins(0, 0, 0, 0);
    const core::robot::Topics defaults;
    for (std::string_view key : core::robot::topicKeys()) {
        const QString k = QString::fromUtf8(key.data(), qsizetype(key.size()));
        const QString fallback = QString::fromStdString(*core::robot::topicOf(defaults, key));
        auto* edit = new QLineEdit(QSettings().value("robot/topic/" + k, fallback).toString());
        edit->setObjectName("topic_" + k);
        edit->setPlaceholderText(fallback);
        topicsForm->addRow(k, edit);
        topicFields_.emplace_back(std::string(key), edit);
    }
    topicsBox->setVisible(false);
    auto* topicsToggle = new QToolButton;
    topicsToggle->setText("Topics");
    topicsToggle->setCheckable(true);
    topicsToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    topicsToggle->setArrowType(Qt::RightArrow);
    topicsToggle->setToolTip("The link's topic names (docs/robot-protocol.md)");
    connect(topicsToggle, &QToolButton::toggled, this, [topicsBox, topicsToggle](bool on) {
        topicsBox->setVisible(on);
        topicsToggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });

    auto* form = new QFormLayout;
    auto* urlRow = new QHBoxLayout;
    urlRow->addWidget(url_, 1);
    urlRow->addWidget(connect_);
    form->addRow("Robot", urlRow);
    form->addRow("Secret", secret_);
    form->addRow(topicsToggle, topicsBox);
    form->addRow("State", state_);
    form->addRow("Sensors", sensors_);
    auto* deployRow = new QHBoxLayout;
    deployRow->addWidget(new QLabel("Trials"));
    deployRow->addWidget(trials_);
    deployRow->addWidget(deploy_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(deployRow);
    auto* extraRow = new QHBoxLayout;
    extraRow->addWidget(eachChampion_, 1);
    extraRow->addWidget(latency_);
    layout->addLayout(extraRow);
    layout->addWidget(stop_);
    layout->addWidget(tally_);
    layout->addWidget(room_, 2);
    layout->addWidget(log_, 1);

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
    connect(latency_, &QPushButton::clicked, this, [this] {
        if (measuredDelay() < 0) return;
        emit useLatency(measuredDelay());
        log_->addItem(
            QString("Training profile's link delay set to %1 s").arg(measuredDelay(), 0, 'f', 3));
    });
    connect(client_, &RobotClient::connected, this, &RobotPanel::updateState);
    connect(client_, &RobotClient::disconnected, this, &RobotPanel::updateState);
    connect(client_, &RobotClient::problem, this, [this](const QString& m) {
        log_->addItem("⚠ " + m);
        log_->scrollToBottom();
        updateState();
    });
    connect(client_, &RobotClient::stateUpdated, this, [this] {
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
        updateRoom();
        updateState();
    });
    connect(client_, &RobotClient::trialFinished, this, &RobotPanel::onTrial);
    updateState();
}

RobotPanel::~RobotPanel() = default;

void RobotPanel::setUrl(const QString& url) {
    url_->setText(url);
}

void RobotPanel::connectToRobot() {
    QSettings().setValue("robot/url", url_->text());
    QSettings().setValue("robot/secret", secret_->text());
    client_->setSecret(secret_->text());
    if (!applyTopics()) return;
    state_->setText("Connecting…");
    client_->connectTo(QUrl(url_->text()));
}

void RobotPanel::deploy(int trials) {
    auto [rs, name] = source_();
    deployRuleSet(rs, name, trials);
}

double RobotPanel::measuredDelay() const {
    return client_->latencyMs() < 0 ? -1 : client_->latencyMs() / 2000.0;
}

void RobotPanel::championChanged(const core::RuleSet& rs, int generation) {
    if (!eachChampion_->isChecked() || !client_->isConnected() || client_->trialRunning()) return;
    deployRuleSet(rs, QString("the new champion of generation %1").arg(generation), 1);
}

void RobotPanel::deployRuleSet(const core::RuleSet& rs, const QString& name, int trials) {
    if (!client_->isConnected() || client_->trialRunning()) return;
    deploying_ = rs;
    wanted_ = trials;
    done_ = successes_ = 0;
    log_->addItem(QString("Deploying %1 for %2 trial(s)").arg(name).arg(trials));
    client_->clearEstop();
    startTrial(0);
    updateState();
}

void RobotPanel::stopRobot() {
    wanted_ = done_;  // no further trials
    client_->stop();
    log_->addItem("STOP: zero velocity and e-stop sent");
    log_->scrollToBottom();
    updateState();
}

void RobotPanel::onTrial(const RobotTrial& t) {
    ++done_;
    successes_ += t.outcome == "success";
    log_->addItem(QString("Trial %1: %2 after %3 decisions (layout %4)")
                      .arg(done_)
                      .arg(QString::fromStdString(t.outcome))
                      .arg(t.decisions)
                      .arg(t.layoutSeed));
    log_->scrollToBottom();
    tally_->setText(QString("<b>%1</b> reached the goal").arg(tally()));
    if (done_ < wanted_) {
        startTrial(done_);
    } else {
        emit seriesFinished(successes_, done_);
    }
    updateState();
}

void RobotPanel::startTrial(int index) {
    const std::uint64_t seed = layoutOf(index);
    boxes_ = core::generateLayout(task_, seed).boxes;
    path_.clear();
    client_->runTrial(deploying_, seed);
    updateRoom();
}

void RobotPanel::updateRoom() {
    const auto& st = client_->state();
    simview::RoomSnapshot snap = simview::snapshotOfLayout(task_, {});
    snap.boxes = boxes_;
    snap.hasRobot = st.haveOdom;
    if (st.haveOdom) {
        snap.robot = st.odom.pose;
        if (client_->trialRunning() &&
            (path_.empty() ||
             std::hypot(path_.back().x - st.odom.pose.x, path_.back().y - st.odom.pose.y) > 0.5))
            path_.push_back(st.odom.pose);
    }
    snap.path = path_;
    snap.hasReadings = st.haveSonar && st.haveIr;
    snap.sonar = st.raw.sonar;
    snap.ir = st.raw.ir;
    snap.tactile = st.raw.tactile;
    room_->setSnapshot(snap);
}

bool RobotPanel::applyTopics() {
    core::robot::Topics topics;
    for (auto& [key, edit] : topicFields_) {
        const QString name =
            edit->text().trimmed().isEmpty() ? edit->placeholderText() : edit->text().trimmed();
        const std::string why = core::robot::setTopic(topics, key + "=" + name.toStdString());
        if (!why.empty()) {
            log_->addItem("⚠ Topic " + QString::fromStdString(why));
            log_->scrollToBottom();
            state_->setText("Not connected · fix the topic names");
            edit->setFocus();
            return false;
        }
        QSettings().setValue("robot/topic/" + QString::fromStdString(key), name);
    }
    client_->topics = topics;
    return true;
}

std::uint64_t RobotPanel::layoutOf(int trial) {
    return core::trialSeeds(1, core::Stream::User, {std::uint64_t(trial)}).layout;
}

QString RobotPanel::tally() const {
    return QString("%1 / %2").arg(successes_).arg(done_);
}

QString RobotPanel::stateText() const {
    return state_->text();
}

void RobotPanel::updateState() {
    const bool on = client_->isConnected();
    connect_->setText(on ? "Disconnect" : "Connect");
    url_->setEnabled(!on);
    secret_->setEnabled(!on);
    for (auto& [key, edit] : topicFields_) edit->setEnabled(!on);
    deploy_->setEnabled(on && !client_->trialRunning());
    latency_->setEnabled(on && client_->latencyMs() >= 0);
    stop_->setEnabled(on);
    QString s = on ? "Connected" : "Not connected";
    if (on && client_->latencyMs() >= 0)
        s += QString(" · round trip %1 ms").arg(client_->latencyMs(), 0, 'f', 1);
    if (client_->trialRunning())
        s += QString(" · trial %1 of %2 running").arg(done_ + 1).arg(wanted_);
    state_->setText(s);
}

}  // namespace samuel::app
