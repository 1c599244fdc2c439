// The connection panel on a robot off the shelf (an in-process samuel-robotd in generic mode:
// a lidar, odometry from its start, no trial services): the robot file chosen, the room to set
// up asked before each trial, Start, a judged outcome corrected and saved as corrected, Skip,
// and the series' end. SAMUEL_SCREENSHOT_DIR=DIR keeps pictures of the three moments; with
// SAMUEL_SCREENSHOT_SIZE=WxH they are of the whole window, the panel docked in it.
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/robot/robot_client.h"
#include "app/robot/robot_server.h"
#include "app/studio/robot/robot_operator_bar.h"
#include "app/studio/robot/robot_panel.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/measure/trials.h"
#include "core/resources.h"
#include "core/robot/robot_spec.h"
#include "core/rules/rule_text.h"
#include "core/sim/layout.h"
#include "core/sim/profile.h"
#include "simview/room_view.h"

using namespace samuel;

namespace {

// The panel alone, or docked in the main window when screenshots of a size are asked for.
struct Shown {
    std::unique_ptr<app::MainWindow> window;
    std::unique_ptr<app::RobotPanel> own;
    app::RobotPanel* panel = nullptr;
    explicit Shown(const core::Task& task) {
        const QStringList size = QString(qgetenv("SAMUEL_SCREENSHOT_SIZE")).split('x');
        if (size.size() == 2) {
            window = std::make_unique<app::MainWindow>();
            window->resize(size[0].toInt(), size[1].toInt());
            window->show();
            window->showRobotPanel();
            panel = window->robotPanel();
        } else {
            own = std::make_unique<app::RobotPanel>(task);
            own->resize(420, 680);
            own->show();
            panel = own.get();
        }
    }
    void shoot(const char* name) {
        const QByteArray dir = qgetenv("SAMUEL_SCREENSHOT_DIR");
        if (dir.isEmpty()) return;
        QTest::qWait(100);
        (window ? window->snapshot() : panel->grab().toImage())
            .save(QString::fromUtf8(dir) + "/" + name);
    }
};

core::robot::RobotSpec loadRobotFileOf(app::RobotPanel& panel) {
    return core::robot::loadRobotFile(
        panel.findChild<QComboBox*>("robotFile")->currentData().toString().toStdString());
}

std::uint64_t layoutOf(int trial) {
    return core::trialSeeds(1, core::Stream::User, {std::uint64_t(trial)}).layout;
}

}  // namespace

class TestRobotPanelOperator : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QSettings().clear(); }

    void operatorSetsUpStartsCorrectsSkips() {
        const core::Task task;
        app::RobotServer server(task, core::loadProfile("paper"), 25.0);
        server.setGeneric(360);
        QString error;
        QVERIFY2(server.listen(QHostAddress::LocalHost, 0, &error), qPrintable(error));
        QTemporaryDir runDir;
        Shown shown(task);
        app::RobotPanel& panel = *shown.panel;
        panel.setRunDirectory(runDir.path());
        const core::RuleSet seed = core::loadRuleSet(core::resourcePath("seeds/side-aware.rules"));
        panel.setDeployable(app::Deployable{seed, "side-aware", {}, -1, -1, 0});
        panel.setUrl(QString("ws://127.0.0.1:%1").arg(server.port()));
        // Probe: the robot's topics through rosapi, a robot file written and chosen.
        panel.probe();
        QTRY_VERIFY_WITH_TIMEOUT(
            panel.findChild<QComboBox*>("robotFile")->currentText().contains("probed-127.0.0.1"),
            10000);
        QCOMPARE(loadRobotFileOf(panel).scans.at(0).topic.name, std::string("/scan"));
        // The robot file: chosen in the panel.
        QVERIFY(panel.setRobotFile("generic-lidar"));
        QCOMPARE(panel.findChild<QComboBox*>("robotFile")->currentText(), QString("generic-lidar"));
        QSignalSpy connected(panel.client(), &app::RobotClient::connected);
        panel.connectToRobot();
        QVERIFY(connected.wait(5000));
        QCOMPARE(panel.client()->robot().name, std::string("generic-lidar"));

        // Deploy: nothing moves until the operator has set the room up.
        app::RobotOperatorBar* bar = panel.operatorBar();
        panel.deploy(2);
        QVERIFY(bar->isVisible());
        QVERIFY2(bar->question().contains("Set the room up for trial 1 of 2"),
                 qPrintable(bar->question()));
        QVERIFY(bar->question().contains(QString::number(layoutOf(0))));
        QVERIFY(!panel.client()->trialRunning());
        QVERIFY(panel.stateText().contains("waiting for the operator"));
        // The room view draws the layout to lay out.
        QCOMPARE(panel.roomView()->snapshot().boxes.size(),
                 core::generateLayout(task, layoutOf(0)).boxes.size());
        shown.shoot("operator-setup.png");

        // The operator lays it out (the stand-in's own means) and starts.
        server.place(layoutOf(0));
        QSignalSpy ended(panel.client(), &app::RobotClient::trialFinished);
        auto* start = panel.findChild<QPushButton*>("operatorStart");
        QVERIFY(start && start->isVisible());
        QTest::qWait(200);  // the placed robot's readings reach the host
        start->click();
        QVERIFY(panel.client()->trialRunning());
        QTRY_VERIFY_WITH_TIMEOUT(panel.roomView()->snapshot().path.size() > 3, 20000);
        // The robot is drawn where its odometry puts it in the room: near the task's start.
        const core::Pose p = panel.roomView()->snapshot().path.front();
        QVERIFY(std::hypot(p.x - task.startX, p.y - task.startY) < 12);
        shown.shoot("operator-running.png");
        QVERIFY(ended.wait(60000));
        const auto judged = ended.first().at(0).value<app::RobotTrial>();
        QVERIFY(judged.outcome == "success" || judged.outcome == "collision" ||
                judged.outcome == "timeout");
        QVERIFY(judged.decisions > 0 && judged.decisions <= task.maxSteps);
        // Trial 2 is asked for; trial 1 may be corrected.
        QVERIFY(bar->question().contains("trial 2 of 2"));
        const QString other = judged.outcome == "collision" ? "success" : "collision";
        auto* combo = bar->findChildren<QComboBox*>().front();
        combo->setCurrentText(other);
        bar->findChild<QPushButton*>("operatorCorrect")->click();
        QVERIFY(bar->findChild<QLabel*>("operatorJudged")->text().contains("corrected to"));
        QVERIFY(panel.findChild<QLabel*>("tally")->text().contains(other == "success" ? "1 / 1"
                                                                                      : "0 / 1"));
        shown.shoot("operator-corrected.png");

        // Skip the second: the series ends, saved with the correction beside the judgement.
        QSignalSpy finished(&panel, &app::RobotPanel::seriesFinished);
        emit bar->skip();
        QCOMPARE(finished.count(), 1);
        QVERIFY(bar->question().startsWith("Series over"));
        const QString file = panel.lastDeployFile();
        QVERIFY(!file.isEmpty());
        std::ifstream in(file.toStdString());
        const nlohmann::json saved = nlohmann::json::parse(in);
        QCOMPARE(saved["robot"].get<std::string>(), std::string("generic-lidar"));
        const auto& per = saved["per_trial"];
        QCOMPARE(per.size(), std::size_t(2));
        QCOMPARE(per[0]["outcome"].get<std::string>(), other.toStdString());
        QCOMPARE(per[0]["judged_outcome"].get<std::string>(), judged.outcome);
        QVERIFY(per[0]["corrected"].get<bool>());
        QCOMPARE(per[1]["outcome"].get<std::string>(), std::string("skipped"));
        QCOMPARE(saved["tally"]["corrected"].get<int>(), 1);
        QCOMPARE(saved["tally"]["skipped"].get<int>(), 1);
        QCOMPARE(saved["tally"]["completed"].get<int>(), 1);
        // A robot file that does not load is refused, and the choice stays.
        QVERIFY(!panel.setRobotFile("no-such-robot"));
        QCOMPARE(panel.findChild<QComboBox*>("robotFile")->currentText(), QString("generic-lidar"));
    }
};

QTEST_MAIN(TestRobotPanelOperator)
#include "test_robot_panel_operator.moc"
