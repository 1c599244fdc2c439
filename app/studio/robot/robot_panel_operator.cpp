// The connection panel's operator: the robot file, and for trials the host judges the room set
// up before each trial, skip and stop, the room exported at scale, an outcome corrected.
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QUrl>

#include "app/robot/robot_client.h"
#include "app/robot/robot_probe.h"
#include "app/studio/robot/robot_operator_bar.h"
#include "app/studio/robot/robot_panel.h"
#include "core/resources.h"
#include "core/robot/robot_spec.h"
#include "core/robot/room_setup.h"
#include "core/sim/layout.h"

namespace samuel::app {

void RobotPanel::setUpOperator() {
    robotFile_ = new QComboBox;
    robotFile_->setObjectName("robotFile");
    robotFile_->setToolTip(
        "What the robot offers and how its readings become the rules' "
        "sensors (resources/robots, docs/real-robot.md)");
    for (const std::string& n : core::robot::shippedRobotNames())
        robotFile_->addItem(QString::fromStdString(n), QString::fromStdString(n));
    robotFile_->addItem("Other file…", QString());
    const QString remembered = QSettings().value("robot/file", "samuel-robotd").toString();
    if (!setRobotFile(remembered)) setRobotFile("samuel-robotd");
    connect(robotFile_, &QComboBox::activated, this, [this](int i) {
        if (!robotFile_->itemData(i).toString().isEmpty()) {
            setRobotFile(robotFile_->itemData(i).toString());
            return;
        }
        const QString f = QFileDialog::getOpenFileName(this, "Robot file", QString(),
                                                       "Robot files (*.robot.json)");
        if (f.isEmpty() || !setRobotFile(f)) setRobotFile("samuel-robotd");
    });
    probe_ = new QPushButton("Probe");
    probe_->setObjectName("probe");
    probe_->setToolTip(
        "Ask the robot at the URL which topics it offers (rosapi) and write a "
        "robot file guessed from them");
    probing_ = new RobotProbe(this);
    connect(probe_, &QPushButton::clicked, this, &RobotPanel::probeRobot);
    connect(probing_, &RobotProbe::failed, this, [this](const QString& why) {
        addLog("⚠ Probe: " + why);
        probe_->setEnabled(true);
    });
    connect(probing_, &RobotProbe::finished, this, [this] {
        probe_->setEnabled(true);
        const ProbeResult& r = probing_->result();
        addLog(
            QString("Probe: %1 topics, %2 services").arg(r.topics.size()).arg(r.services.size()));
        for (const std::string& n : r.guess.notes) addLog("  " + QString::fromStdString(n));
        const QUrl url(url_->text());
        const QString dir =
            QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/robots";
        const QString file =
            QString("%1/probed-%2-%3.robot.json").arg(dir, url.host()).arg(url.port(9090));
        try {
            QDir().mkpath(dir);
            core::writeFileAtomic(file.toStdString(),
                                  core::robot::robotSpecJson(r.guess.robot).dump(2) + "\n");
        } catch (const std::exception& e) {
            addLog("⚠ Probe: " + QString::fromStdString(e.what()));
            return;
        }
        addLog("Probe wrote " + file +
               (r.guess.usable ? ": check it; chosen as the robot file"
                               : ": the robot lacks what a deploy needs"));
        if (r.guess.usable) setRobotFile(file);
    });
    operator_ = new RobotOperatorBar;
    connect(operator_, &RobotOperatorBar::start, this, &RobotPanel::operatorStart);
    connect(operator_, &RobotOperatorBar::skip, this, &RobotPanel::operatorSkip);
    connect(operator_, &RobotOperatorBar::stopSeries, this, [this] {
        addLog(QString("The operator stopped the series before trial %1").arg(awaiting_ + 1));
        endSeries();
        updateTally();
        updateState();
    });
    connect(operator_, &RobotOperatorBar::exportRoom, this, &RobotPanel::exportRoom);
    connect(operator_, &RobotOperatorBar::correct, this, &RobotPanel::correctLast);
}

void RobotPanel::probeRobot() {
    const QUrl url(url_->text());
    if (const QString why = checkRobotUrl(url); !why.isEmpty()) {
        addLog("⚠ Probe: " + why);
        return;
    }
    probe_->setEnabled(false);
    addLog("Probing " + url_->text() + "…");
    probing_->start(url, secret_->text());
}

bool RobotPanel::setRobotFile(const QString& nameOrPath) {
    try {
        const core::robot::RobotSpec robot = core::robot::loadRobotFile(nameOrPath.toStdString());
        int i = robotFile_->findData(nameOrPath);
        if (i < 0) {  // a file of one's own: listed by its path
            robotFile_->insertItem(robotFile_->count() - 1, nameOrPath, nameOrPath);
            i = robotFile_->findData(nameOrPath);
        }
        robotFile_->setCurrentIndex(i);
        robotFile_->setToolTip(QString::fromStdString(robot.description));
        QSettings().setValue("robot/file", nameOrPath);
        if (topicsRow_) topicsRow_->setVisible(robot.name == "samuel-robotd");
        return true;
    } catch (const std::exception& e) {
        addLog("⚠ Robot file: " + QString::fromStdString(e.what()));
        return false;
    }
}

bool RobotPanel::hostTrials() const {
    return client_->robot().trials == core::robot::TrialMode::Host;
}

void RobotPanel::askOperator(int index) {
    awaiting_ = index;
    operator_->askSetup(index, series_.wanted, layoutOf(index));
    addLog(QString("Trial %1 of %2: set the room up as layout %3, then Start")
               .arg(index + 1)
               .arg(series_.wanted)
               .arg(layoutOf(index)));
    updateRoom();
    updateState();
}

void RobotPanel::operatorStart() {
    if (awaiting_ < 0 || !client_->isConnected() || client_->trialRunning()) return;
    const int index = awaiting_;
    operator_->running(index, series_.wanted);
    startTrial(index);
    updateState();
}

void RobotPanel::operatorSkip() {
    if (awaiting_ < 0) return;
    DeployedTrial d;
    d.index = awaiting_;
    d.layoutSeed = layoutOf(awaiting_);
    d.outcome = "skipped";
    series_.trials.push_back(d);
    addLog(QString("Trial %1 of %2 skipped").arg(awaiting_ + 1).arg(series_.wanted));
    const int next = awaiting_ + 1;
    awaiting_ = -1;
    continueSeries(next);
}

void RobotPanel::correctLast(const QString& outcome) {
    for (auto it = series_.trials.rbegin(); it != series_.trials.rend(); ++it) {
        if (it->outcome != "success" && it->outcome != "collision" && it->outcome != "timeout")
            continue;
        if (it->judged.empty()) it->judged = it->outcome;
        addLog(QString("Trial %1: the operator corrected %2 to %3")
                   .arg(it->index + 1)
                   .arg(QString::fromStdString(it->outcome), outcome));
        it->outcome = outcome.toStdString();
        if (it->outcome == it->judged) it->judged.clear();
        break;
    }
    saveSeries();
    updateTally();
}

void RobotPanel::exportRoom() {
    const int index = awaiting_ >= 0 ? awaiting_ : std::max(0, next_ - 1);
    const std::uint64_t seed = layoutOf(index);
    const QString f = QFileDialog::getSaveFileName(
        this, "Export room", QString("layout-%1.svg").arg(seed), "SVG (*.svg)");
    if (f.isEmpty()) return;
    try {
        core::writeFileAtomic(f.toStdString(),
                              core::robot::roomSetupSvg(task_, core::generateLayout(task_, seed)));
        addLog("Room of layout " + QString::number(seed) + " written to " + f);
    } catch (const std::exception& e) {
        addLog("⚠ " + QString::fromStdString(e.what()));
    }
}

}  // namespace samuel::app
