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
#include "app/studio/robot_panel.h"
#include "core/learn/trials.h"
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
        auto logged = [&panel](const QString& text) {
            for (QListWidget* l : panel.findChildren<QListWidget*>())
                for (int i = 0; i < l->count(); ++i)
                    if (l->item(i)->text().contains(text)) return true;
            return false;
        };
        QStringList all;
        for (QListWidget* l : panel.findChildren<QListWidget*>())
            for (int i = 0; i < l->count(); ++i) all << l->item(i)->text();
        QVERIFY2(logged("The champion of generation 11 waits: the robot is busy"),
                 qPrintable(all.join("\n")));
        QVERIFY(logged("Skipped the champion of generation 11"));
        QTRY_VERIFY_WITH_TIMEOUT(logged("Deploying champion of generation 12"), 60000);
        QVERIFY(!logged("Deploying champion of generation 11"));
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

private:
    // ENV=FILE keeps a picture of the panel at a narrow dock's width (330 px).
    static void narrowShot(app::RobotPanel& panel, const char* env) {
        const QByteArray shot = qgetenv(env);
        if (shot.isEmpty()) return;
        panel.resize(330, 700);
        panel.show();
        QTest::qWait(50);
        panel.grab().save(QString::fromLocal8Bit(shot));
    }
    static QListWidget* log(const app::RobotPanel& p) { return p.findChild<QListWidget*>(); }
    static int logLines(const app::RobotPanel& p) { return log(p)->count(); }
    static QString logText(const app::RobotPanel& p, int from = 0) {
        QStringList l;
        for (int i = from; i < log(p)->count(); ++i) l << log(p)->item(i)->text();
        return l.join("\n");
    }
    static QPushButton* button(const app::RobotPanel& p, const QString& startsWith) {
        for (QPushButton* b : p.findChildren<QPushButton*>())
            if (b->text().startsWith(startsWith)) return b;
        return nullptr;
    }
    static std::uint64_t layoutOfTrial(int t) {
        return core::trialSeeds(1, core::Stream::User, {std::uint64_t(t)}).layout;
    }
};

QTEST_MAIN(TestRobotPanel)
#include "test_robot_panel.moc"
