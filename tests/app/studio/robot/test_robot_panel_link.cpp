// The connection panel when the robot goes away mid-series: the series ends and says so, the
// cut trial counts as interrupted, and after reconnecting the rest can be resumed.
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QtTest>
#include <memory>

#include "app/robot/robot_client.h"
#include "app/robot/robot_server.h"
#include "app/studio/robot/robot_panel.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"
#include "simview/room_view.h"
#include "tests/support/robot_panel_parts.h"

using namespace samuel;
using namespace samuel::test;

class TestRobotPanelLink : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QSettings().clear(); }

    // Issue 25: the robot goes away mid-series. The series ends at once and says so, the cut
    // trial counts as interrupted (not failed), nothing claims a trial runs, after reconnecting
    // the rest can be resumed; STOP with nothing running logs no trial.
    void lostConnectionAbortsAndResumes() {
        const core::Task task;
        auto server = std::make_unique<app::RobotServer>(task, core::loadProfile("paper"), 25.0);
        QString error;
        QVERIFY2(server->listen(QHostAddress::LocalHost, 0, &error), qPrintable(error));
        const quint16 port = server->port();
        const core::RuleSet seed =
            core::loadRuleSet(core::resourcePath("seeds/dodge-and-seek.rules"));
        app::RobotPanel panel(task);
        panel.setDeployable(app::Deployable{seed, "the seed", {}, -1, -1, 0});
        panel.setUrl(QString("ws://127.0.0.1:%1").arg(port));
        QSignalSpy connected(panel.client(), &app::RobotClient::connected);
        panel.connectToRobot();
        QVERIFY(connected.wait(5000));
        QSignalSpy trial(panel.client(), &app::RobotClient::trialFinished);
        panel.deploy(15);
        QTRY_VERIFY_WITH_TIMEOUT(trial.count() >= 1, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(panel.client()->trialRunning(), 3000);
        QTest::qWait(150);
        const int completed = int(trial.count());
        QVERIFY2(panel.stateText().contains(QString("trial %1 of 15 running").arg(completed + 1)),
                 qPrintable(panel.stateText()));
        narrowShot(panel, "SAMUEL_SCREENSHOT_RUNNING");
        server.reset();  // the robot goes away mid-trial
        QTRY_VERIFY_WITH_TIMEOUT(!panel.client()->isConnected(), 5000);
        QTest::qWait(100);
        QVERIFY(!panel.client()->trialRunning());
        QVERIFY2(!panel.stateText().contains("running"), qPrintable(panel.stateText()));
        const QString lost =
            QString("Connection lost during trial %1 of 15: series aborted").arg(completed + 1);
        QVERIFY2(logText(panel).contains(lost), qPrintable(logText(panel)));
        QVERIFY2(panel.tally().contains(QString("%1 completed, 1 interrupted, %2 not run")
                                            .arg(completed)
                                            .arg(15 - completed - 1)),
                 qPrintable(panel.tally()));
        // Disconnected: no live readings on show.
        const QLabel* sensors = panel.findChild<QLabel*>("sensors");
        QVERIFY(sensors && sensors->text() == "—");
        QVERIFY(!panel.roomView()->snapshot().hasRobot);
        narrowShot(panel, "SAMUEL_SCREENSHOT_LOST");
        // The robot is back: connect, and the rest of the series may be resumed.
        server = std::make_unique<app::RobotServer>(task, core::loadProfile("paper"), 25.0);
        QVERIFY2(server->listen(QHostAddress::LocalHost, port, &error), qPrintable(error));
        panel.connectToRobot();
        QVERIFY(connected.wait(5000));
        QVERIFY2(!panel.stateText().contains("running"), qPrintable(panel.stateText()));
        QPushButton* resume = button(panel, "Resume series");
        QVERIFY(button(panel, "Deploy")->isEnabled());
        QVERIFY(resume && resume->isEnabled() && !resume->isHidden());
        // STOP with nothing running: no phantom trial in the log.
        const int lines = logLines(panel);
        panel.stopRobot();
        QVERIFY2(!logText(panel, lines).contains("Trial"), qPrintable(logText(panel, lines)));
        // Resume: the remaining trials, on the layouts they would have had.
        resume->click();
        QVERIFY(panel.client()->trialRunning());
        QCOMPARE(panel.client()->currentTrial().layoutSeed, layoutOfTrial(completed));
        panel.stopRobot();
    }
};

QTEST_MAIN(TestRobotPanelLink)
#include "test_robot_panel_link.moc"
