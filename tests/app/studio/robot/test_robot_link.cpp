// The robot link's two ends against each other, in process: a deploy's timeout lasts exactly
// the task's decisions, and samuel-robotd serves a generic ROS client (odometry at its rate,
// /cmd_vel outside trials).
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QWebSocket>
#include <QtTest>
#include <tuple>

#include "app/robot/robot_client.h"
#include "app/robot/robot_server.h"
#include "core/learn/measure/trials.h"
#include "core/robot/messages.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"

using namespace samuel;

namespace {
std::uint64_t layoutOfTrial(int t) {
    return core::trialSeeds(1, core::Stream::User, {std::uint64_t(t)}).layout;
}
}  // namespace

class TestRobotLink : public QObject {
    Q_OBJECT
private slots:
    // Issue 25: deploy timeouts were reported after 78, 79 and 81 decisions. The robot's trial
    // lasts exactly the task's 80 decision periods whatever the server's tick, readings from
    // before the start or after the end are not decided on, and readings lost on the link
    // (the reality profile loses 2 %) are counted as missed, not as a shorter trial.
    void deployTimeoutIsExactlyTheTasksDecisions() {
        const core::Task task;
        // The paper profile at 0.4 s ticks (0.4 does not divide a period in binary), then the
        // reality profile's lossy, delayed link.
        for (const auto& [profile, scale, trials] :
             {std::tuple{"paper", 20.0, 1}, std::tuple{"reality", 25.0, 2}}) {
            app::RobotServer server(task, core::loadProfile(profile), scale);
            QString error;
            QVERIFY2(server.listen(QHostAddress::LocalHost, 0, &error), qPrintable(error));
            app::RobotClient client(task);
            QSignalSpy connected(&client, &app::RobotClient::connected);
            QSignalSpy finished(&client, &app::RobotClient::trialFinished);
            client.connectTo(QUrl(QString("ws://127.0.0.1:%1").arg(server.port())));
            QVERIFY(connected.wait(5000));
            const core::RuleSet still =
                core::parseRuleSet("ruleset \"still\"\nIF range > 0 THEN speed = 0 AND turn = 0\n")
                    .ruleSet;
            for (int t = 0; t < trials; ++t) {
                QVERIFY(client.runTrial(still, layoutOfTrial(t)));
                QVERIFY(finished.wait(20000));
                const auto r = finished.last().at(0).value<app::RobotTrial>();
                QCOMPARE(QString::fromStdString(r.outcome), QString("timeout"));
                QCOMPARE(r.decisions, task.maxSteps);
                if (QString(profile) == "paper") QCOMPARE(r.missed, 0);
                QVERIFY2(r.missed <= 8, qPrintable(QString::number(r.missed)));
            }
        }
    }

    // Issue 25 (minor): a generic ROS client sees /odom at 10 Hz and the rings once per
    // decision, and /cmd_vel drives the base outside trials, watchdog and all.
    void serverOdometryRateAndFreeDrive() {
        const core::Task task;
        app::RobotServer server(task, core::loadProfile("paper"), 1.0);  // real time
        server.setFreeDriveLayout(7);
        QString error;
        QVERIFY2(server.listen(QHostAddress::LocalHost, 0, &error), qPrintable(error));
        QWebSocket ws;
        int odom = 0, sonar = 0;
        QObject::connect(&ws, &QWebSocket::textMessageReceived, [&](const QString& text) {
            const auto f = core::robot::decodeFrame(text.toStdString());
            if (!f.ok() || f.value->op != "publish") return;
            odom += f.value->topic == "/odom";
            sonar += f.value->topic == "/sonar";
            if (f.value->topic == "/odom") QVERIFY(core::robot::stampOf(f.value->msg).has_value());
        });
        QSignalSpy open(&ws, &QWebSocket::connected);
        ws.open(QUrl(QString("ws://127.0.0.1:%1").arg(server.port())));
        QVERIFY(open.wait(5000));
        for (const char* t : {"/odom", "/sonar"})
            ws.sendTextMessage(QString::fromStdString(core::robot::subscribeFrame(t, "").dump()));
        // Drive with no trial: 2 in/s for 2 s of commands at 20 Hz.
        const double x0 = server.robot().odometry().pose.x;
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 2000) {
            ws.sendTextMessage(QString::fromStdString(
                core::robot::publishFrame("/cmd_vel", core::robot::twistMessage({2, 0}, task))
                    .dump()));
            QTest::qWait(50);
        }
        QVERIFY(!server.robot().status().running);
        const double moved = server.robot().odometry().pose.x - x0;
        QVERIFY2(moved > 2.5 && moved < 5, qPrintable(QString::number(moved)));
        QVERIFY2(odom >= 15 && odom <= 23, qPrintable(QString::number(odom)));
        QVERIFY2(sonar >= 1 && sonar <= 3, qPrintable(QString::number(sonar)));
        // Commands stop: the watchdog stops the wheels.
        QTest::qWait(700);
        QCOMPARE(server.robot().applied().speed, 0.0);
    }
};

QTEST_MAIN(TestRobotLink)
#include "test_robot_link.moc"
