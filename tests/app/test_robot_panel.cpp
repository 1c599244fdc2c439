// The connection panel against an in-process samuel-robotd server: connect, deploy three
// trials with a tally, and Stop in the middle of a trial.
#include <QCheckBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include "app/robot/robot_client.h"
#include "app/robot/robot_server.h"
#include "app/studio/robot_panel.h"
#include "core/resources.h"
#include "core/robot/messages.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"
#include "simview/room_view.h"

using namespace samuel;

class TestRobotPanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void connectDeployTallyStop() {
        const core::Task task;
        app::RobotServer server(task, core::loadProfile("paper"), 25.0);
        // A robot whose topics live under a namespace: the panel's topic fields must match.
        core::robot::Topics renamed;
        QVERIFY(core::robot::setTopic(renamed, "cmd_vel=/r1/cmd_vel").empty());
        QVERIFY(core::robot::setTopic(renamed, "odom=/r1/odom").empty());
        server.setTopics(renamed);
        QString error;
        QVERIFY2(server.listen(QHostAddress::LocalHost, 0, &error), qPrintable(error));
        const core::RuleSet seed =
            core::loadRuleSet(core::resourcePath("seeds/dodge-and-seek.rules"));
        app::RobotPanel panel(task, [&] { return std::pair{seed, QString("the seed")}; });
        panel.setUrl(QString("ws://127.0.0.1:%1").arg(server.port()));
        QSignalSpy connected(panel.client(), &app::RobotClient::connected);
        // A bad topic name is refused before connecting, and says why.
        auto* odomField = panel.findChild<QLineEdit*>("topic_odom");
        auto* cmdField = panel.findChild<QLineEdit*>("topic_cmd_vel");
        QVERIFY(odomField && cmdField);
        odomField->setText("r1/odom");
        panel.connectToRobot();
        QVERIFY(!panel.client()->isConnected());
        QVERIFY(panel.stateText().contains("topic"));
        odomField->setText("/r1/odom");
        cmdField->setText("/r1/cmd_vel");
        panel.connectToRobot();
        QVERIFY(connected.wait(5000));
        QVERIFY(panel.stateText().startsWith("Connected"));
        // Three trials: each ends on the robot's word, the tally counts them.
        QSignalSpy finished(&panel, &app::RobotPanel::seriesFinished);
        panel.deploy(3);
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().at(1).toInt(), 3);
        const int successes = finished.first().at(0).toInt();
        QCOMPARE(panel.tally(), QString("%1 / 3").arg(successes));
        // The room view followed the robot: its reported pose, a path, the trial's boxes.
        const simview::RoomSnapshot& snap = panel.roomView()->snapshot();
        QVERIFY(snap.hasRobot && snap.hasReadings);
        QVERIFY(!snap.boxes.empty());
        QVERIFY(snap.path.size() > 3);
        QCOMPARE(snap.robot.x, panel.client()->state().odom.pose.x);
        QVERIFY(std::hypot(snap.path.back().x - task.startX, snap.path.back().y - task.startY) >
                12);
        // SAMUEL_SCREENSHOT=FILE keeps a picture of the panel after the series.
        if (const QByteArray shot = qgetenv("SAMUEL_SCREENSHOT"); !shot.isEmpty()) {
            panel.resize(420, 520);
            panel.grab().save(QString::fromLocal8Bit(shot));
        }
        // Stop mid-trial: zero velocity, e-stop latched on the robot, the trial ends "stopped".
        QSignalSpy trial(panel.client(), &app::RobotClient::trialFinished);
        panel.deploy(5);
        QTest::qWait(300);
        QVERIFY(panel.client()->trialRunning());
        panel.stopRobot();
        QVERIFY(!panel.client()->trialRunning());
        QVERIFY(!trial.isEmpty());
        QCOMPARE(QString::fromStdString(trial.last().at(0).value<app::RobotTrial>().outcome),
                 QString("stopped"));
        QTRY_VERIFY_WITH_TIMEOUT(server.robot().estopped(), 3000);
        QCOMPARE(server.robot().applied().speed, 0.0);
        // "Use measured latency" offers half the round trip to the training profile.
        QVERIFY(panel.measuredDelay() >= 0);
        QSignalSpy latency(&panel, &app::RobotPanel::useLatency);
        for (QPushButton* b : panel.findChildren<QPushButton*>())
            if (b->text() == "Use measured latency") b->click();
        QCOMPARE(latency.count(), 1);
        QCOMPARE(latency.first().at(0).toDouble(), panel.measuredDelay());
        // "Deploy each new champion": off, a new champion waits; on, it runs one trial.
        QCheckBox* each = panel.findChild<QCheckBox*>();
        QVERIFY(each);
        panel.championChanged(seed, 5);
        QVERIFY(!panel.client()->trialRunning());
        each->setChecked(true);
        panel.championChanged(seed, 10);
        QVERIFY(panel.client()->trialRunning());
        panel.stopRobot();
    }
};

QTEST_MAIN(TestRobotPanel)
#include "test_robot_panel.moc"
