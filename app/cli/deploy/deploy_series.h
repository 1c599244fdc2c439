#pragma once
/// `samuel deploy`'s series of trials on a robot: the options it runs with, and the event loop's
/// side of it (the client's signals, the operator's answers, the per-trial time limit).
#include <QDateTime>
#include <QTimer>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/deploy/deploy_operator.h"
#include "app/robot/robot_client.h"

namespace samuel::app::cli {

/// samuel deploy's options.
struct DeployOpts {
    std::string rules;
    std::string url = "ws://127.0.0.1:9090";
    std::string secret;
    int trials = 15;
    std::uint64_t seed = 1;
    double timeout = 600;
    bool json = false;
    std::vector<std::string> topics;
    std::string out;
    std::string robot = "samuel-robotd";
    std::string operatorMode;  // ask, json or none; by default none with trial services
};

/// What a series left: the trials that ended, the one a lost link cut short, why it stopped.
struct SeriesResult {
    std::vector<RobotTrial> done;
    std::optional<RobotTrial> interrupted;
    std::string failure;
    int rc = 0;
    QDateTime started;
};

// One series on the robot, driven by the event loop: the client's signals, the operator's
// answers and the per-trial time limit.
/// One series on the robot, driven by the event loop of the QCoreApplication that exists
/// while it runs.
class DeploySeries {
public:
    DeploySeries(const DeployOpts& o, const core::robot::RobotSpec& robot, const std::string& mode,
                 const core::RuleSet& rules, const core::Task& task);
    /// Connects, runs the series to its end, and says how it went.
    SeriesResult run(const QUrl& url);
    /// The robot refused the secret (or its absence).
    bool authenticationRefused() const { return client_.authenticationRefused(); }

private:
    std::uint64_t layoutOf(std::size_t t) const;
    void startTrial();
    void next();
    void onAnswer(OperatorAnswer a);
    void connectOperator();
    void onTrialFinished(const RobotTrial& t);
    void onDisconnected();
    void connectClient();

    const DeployOpts& o_;
    const core::RuleSet& rules_;
    RobotClient client_;
    std::unique_ptr<DeployOperator> person_;
    QTimer guard_;
    SeriesResult r_;
    bool broken_ = false, reached_ = false;
};

}  // namespace samuel::app::cli
