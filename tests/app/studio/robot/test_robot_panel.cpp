// The connection panel against an in-process samuel-robotd server: connect, deploy three
// trials with a tally, and Stop in the middle of a trial.
#include <QCheckBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "app/robot/robot_client.h"
#include "app/robot/robot_server.h"
#include "app/studio/robot/robot_panel.h"
#include "core/learn/measure/trials.h"
#include "core/resources.h"
#include "core/robot/messages.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"
#include "simview/room_view.h"
#include "tests/support/robot_panel_parts.h"

using namespace samuel;
using namespace samuel::test;

class TestRobotPanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    // Each test starts from the default topics and URL (the panel remembers them).
    void init() { QSettings().clear(); }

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
        app::RobotPanel panel(task);
        panel.setDeployable(app::Deployable{seed, "the seed", {}, -1, -1, 0});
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
        // Between trials the robot is in a room of its own: no boxes of a trial are drawn.
        QTest::qWait(300);
        QVERIFY(panel.roomView()->snapshot().boxes.empty());
        QVERIFY(panel.findChild<QLabel*>("robotRoomNote")->text().startsWith("Between trials"));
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
        panel.championChanged(app::Deployable{seed, {}, {}, 5, 0.5, 50});
        QVERIFY(!panel.client()->trialRunning());
        QCOMPARE(panel.deployableText(),
                 QString("Deploy sends: champion of generation 5 (50.0 % on 50 simulated trials)"));
        each->setChecked(true);
        panel.championChanged(app::Deployable{seed, {}, {}, 10, -1, 0});
        QVERIFY(panel.client()->trialRunning());
        // Champions that come while the robot is busy: the newest waits and goes once it is
        // free, the one it replaced is said to be skipped.
        panel.championChanged(app::Deployable{seed, {}, {}, 11, -1, 0});
        panel.championChanged(app::Deployable{seed, {}, {}, 12, -1, 0});
        QVERIFY2(logText(panel).contains("The champion of generation 11 waits: the robot is busy"),
                 qPrintable(logText(panel)));
        QVERIFY(logText(panel).contains("Skipped the champion of generation 11"));
        QTRY_VERIFY_WITH_TIMEOUT(logText(panel).contains("Deploying champion of generation 12"),
                                 60000);
        QVERIFY(!logText(panel).contains("Deploying champion of generation 11"));
        panel.stopRobot();
    }

    // Issue 25: the panel says what Deploy sends, sends exactly that, and nothing without a
    // champion. Every deploy is saved in the run directory; the simulation's tally beside.
    void deploySendsWhatItSays() {
        const core::Task task;
        app::RobotServer server(task, core::loadProfile("paper"), 25.0);
        QString error;
        QVERIFY2(server.listen(QHostAddress::LocalHost, 0, &error), qPrintable(error));
        app::RobotPanel panel(task);
        QTemporaryDir run;
        panel.setRunDirectory(run.path());
        panel.setUrl(QString("ws://127.0.0.1:%1").arg(server.port()));
        QSignalSpy connected(panel.client(), &app::RobotClient::connected);
        panel.connectToRobot();
        QVERIFY(connected.wait(5000));
        // No champion: said, Deploy disabled, deploy() sends nothing.
        auto* sends = panel.findChild<QLabel*>("deploySends");
        QVERIFY(sends);
        QCOMPARE(sends->text(), QString("Nothing to deploy yet: no champion"));
        QPushButton* deployButton = button(panel, "Deploy");
        QVERIFY(deployButton && !deployButton->isEnabled());
        panel.deploy(3);
        QVERIFY(!panel.client()->trialRunning());
        // A champion: named with its file, generation and simulated success; sent as named.
        const QString file = core::resourcePath("seeds/goal-seeker.rules").c_str();
        const core::RuleSet champion = core::loadRuleSet(file.toStdString());
        panel.setDeployable(app::Deployable{champion, {}, file, 35, 0.815, 200});
        QCOMPARE(sends->text(), QString("Deploy sends: champion of generation 35 "
                                        "(goal-seeker.rules, 81.5 % on 200 simulated trials)"));
        QVERIFY(deployButton->isEnabled());
        QSignalSpy finished(&panel, &app::RobotPanel::seriesFinished);
        deployButton->click();
        QVERIFY(!deployButton->isEnabled());
        QVERIFY(logText(panel).contains(
            "Deploying champion of generation 35 (goal-seeker.rules, 81.5 % on 200 simulated "
            "trials) for 15 trial(s)"));
        panel.stopRobot();
        QCOMPARE(finished.count(), 1);
        QVERIFY2(panel.tally().contains("1 stopped, 14 not run"), qPrintable(panel.tally()));
        // Saved: the rule set exactly as sent, what it is, per-trial layouts and outcomes.
        const QString saved = panel.lastDeployFile();
        QVERIFY2(saved.startsWith(run.path() + "/deploys/") && saved.endsWith(".json"),
                 qPrintable(saved));
        QFile f(saved);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const auto j = nlohmann::json::parse(f.readAll().toStdString());
        QCOMPARE(QString::fromStdString(j.at("rules").get<std::string>()),
                 QString::fromStdString(core::printRuleSet(champion)));
        QCOMPARE(j.at("generation").get<int>(), 35);
        QCOMPARE(QString::fromStdString(j.at("rules_file").get<std::string>()), file);
        QCOMPARE(j.at("per_trial").size(), std::size_t(1));
        QCOMPARE(j.at("per_trial")[0].at("outcome").get<std::string>(), std::string("stopped"));
        QCOMPARE(j.at("tally").at("not_run").get<int>(), 14);
        // A short series to the end: both tallies with their intervals, and the file says so.
        panel.deploy(2);
        QVERIFY(finished.wait(30000));
        QCOMPARE(panel.tally().count('/'), 1);
        auto* tally = panel.findChild<QLabel*>("tally");
        QVERIFY(tally);
        QVERIFY2(tally->text().contains("Simulation") && tally->text().contains("%)"),
                 qPrintable(tally->text()));
        QFile g(panel.lastDeployFile());
        QVERIFY(g.open(QIODevice::ReadOnly));
        const auto k = nlohmann::json::parse(g.readAll().toStdString());
        QCOMPARE(k.at("per_trial").size(), std::size_t(2));
        for (const auto& t : k.at("per_trial")) {
            QVERIFY(t.at("decisions").get<int>() > 0);
            QVERIFY(!t.at("simulated_outcome").get<std::string>().empty());
        }
        QCOMPARE(k.at("simulated_tally").at("trials").get<int>(), 2);
        // Two deploys, two files (even within one second).
        QCOMPARE(QDir(run.path() + "/deploys").entryList({"*.json"}, QDir::Files).size(), 2);
        QCOMPARE(QString("%1 / 2").arg(k.at("simulated_tally").at("successes").get<int>()),
                 panel.simulatedTally());
        // Nowhere to save: nothing saved, nothing said.
        panel.setRunDirectory({});
        const int lines = logLines(panel);
        panel.deploy(1);
        panel.stopRobot();
        QVERIFY(!logText(panel, lines).contains("Saved"));
        narrowShot(panel, "SAMUEL_SCREENSHOT_NARROW");
    }
};

QTEST_MAIN(TestRobotPanel)
#include "test_robot_panel.moc"
