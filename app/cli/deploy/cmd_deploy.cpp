// samuel deploy: a rule set on a robot over the rosbridge link, a series of trials, a tally.
#include <QCoreApplication>
#include <QDateTime>
#include <QUrl>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/deploy/deploy_series.h"
#include "app/robot/deploy_record.h"
#include "app/robot/robot_client.h"
#include "core/learn/measure/trials.h"
#include "core/robot/robot_spec.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"

namespace samuel::app::cli {

namespace {

void addDeployOptions(CLI::App* cmd, DeployOpts& o) {
    cmd->add_option("--rules", o.rules, "Rule file to deploy")->required();
    cmd->add_option("--url", o.url, "The robot's rosbridge WebSocket URL");
    cmd->add_option("--secret", o.secret, "Authenticate with this secret (rosauth MAC)");
    cmd->add_option("--trials", o.trials, "Trials, each on a new layout (the paper: 15)")
        ->check(CLI::Range(1, 10000));
    cmd->add_option("--seed", o.seed, "Master seed of the trial layouts (as samuel test)");
    cmd->add_option("--timeout", o.timeout, "Seconds of real time allowed per trial")
        ->check(CLI::Range(1.0, 1e6));
    cmd->add_option("--robot", o.robot,
                    "Robot file or shipped name (samuel-robotd, generic-lidar, turtlebot3, "
                    "turtlebot4; docs/real-robot.md)");
    cmd->add_option("--operator", o.operatorMode,
                    "Who sets the room up between trials the host judges: ask (a person at this "
                    "terminal), json (a program: a setup line on stderr, start/skip/stop on "
                    "stdin) or none; default ask, none with trial services")
        ->check(CLI::IsMember({"ask", "json", "none"}));
    cmd->add_option("--topic", o.topics,
                    "A topic under another name, KEY=NAME (cmd_vel, odom, scan, sonar, ir, "
                    "bumper, estop, clock), e.g. cmd_vel=/robot1/cmd_vel; repeatable");
    cmd->add_option("--out", o.out,
                    "Save the deploy as DIR/deploys/YYYYMMDD-HHMMSS.json (e.g. the run directory)");
    cmd->add_flag("--json", o.json, "Print one JSON object");
}

// A series in which nothing ran is a failure, whatever the cause, and says it.
void failWhenNothingRan(SeriesResult& s) {
    const auto ran = std::count_if(s.done.begin(), s.done.end(), [](const RobotTrial& t) {
        return t.outcome != "refused" && t.outcome != "skipped";
    });
    if (s.rc != 0 || ran != 0) return;
    s.rc = 1;
    const auto refused = std::count_if(s.done.begin(), s.done.end(),
                                       [](const RobotTrial& t) { return t.outcome == "refused"; });
    if (refused > 0)
        s.failure = "no trial ran: " +
                    std::string(refused == std::ptrdiff_t(s.done.size()) ? "every trial was"
                                                                         : "trials were") +
                    " refused (" + s.done.back().reason + ")";
    else if (!s.failure.empty())
        s.failure = "no trial ran: " + s.failure;
    else
        s.failure = s.done.empty() ? "no trial ran: the operator stopped the series"
                                   : "no trial ran: the operator skipped every trial";
}

// The series as a record, each trial beside the simulation's own verdict on the same layout
// in the robot stand-in's profile; after a lost link, on the trials that ended.
DeployRecord recordOf(const DeployOpts& o, const SeriesResult& s, const core::RuleSet& rules,
                      const std::string& robot, const core::Task& task) {
    const core::Profile reality = core::loadProfile("reality");
    DeployRecord record;
    record.rulesText = core::printRuleSet(rules);
    record.name = rules.name;
    record.file = o.rules;
    record.url = o.url;
    record.robot = robot;
    record.simulationProfile = reality.name;
    record.masterSeed = o.seed;
    record.wanted = o.trials;
    record.started = s.started;
    for (std::size_t t = 0; t < s.done.size(); ++t) {
        const RobotTrial& d = s.done[t];
        DeployedTrial trial{int(t), d.layoutSeed, d.outcome, d.decisions, d.missed, {},
                            0,      d.reason,     {}};
        simulateSameLayout(trial, rules, task, reality, o.seed);
        record.trials.push_back(trial);
    }
    if (s.interrupted) {
        record.trials.push_back({int(s.done.size()),
                                 s.interrupted->layoutSeed,
                                 "interrupted",
                                 s.interrupted->decisions,
                                 0,
                                 {},
                                 0,
                                 s.interrupted->reason,
                                 {}});
        record.interruptions = 1;
    }
    return record;
}

void printJson(const DeployOpts& o, const DeployRecord& record, const SeriesResult& s,
               const QString& saved) {
    const DeployTally tally = record.tally();
    nlohmann::json j{{"rules", o.rules},
                     {"url", o.url},
                     {"trials", s.done.size()},
                     {"trials_wanted", o.trials},
                     {"successes", tally.successes},
                     {"simulated_successes", tally.simulatedSuccesses},
                     {"robot", record.robot},
                     {"interrupted", tally.interrupted},
                     {"refused", tally.refused},
                     {"skipped", tally.skipped},
                     {"not_run", tally.notRun},
                     {"compared", comparedJson(record)},
                     {"per_trial", perTrialJson(record)}};
    if (s.rc != 0) j["error"] = s.failure;
    if (!saved.isEmpty()) j["saved"] = saved.toStdString();
    std::cout << j.dump(2) << "\n";
}

void printText(const DeployOpts& o, const DeployRecord& record, const SeriesResult& s,
               const QString& saved) {
    const DeployTally tally = record.tally();
    // Each with its Wilson 95 % interval, over the trials that ended on their own.
    std::cout << "robot: " << tallyWithInterval(tally.successes, tally.completed).toStdString()
              << " trials reached the goal (simulation, " << record.simulationProfile
              << " profile, same layouts: "
              << tallyWithInterval(tally.simulatedSuccesses, tally.completed).toStdString()
              << "; 95 % Wilson intervals)";
    if (s.rc != 0 || tally.notRun > 0 || tally.stopped > 0)
        std::cout << "; " << tally.interrupted << " interrupted, " << tally.notRun << " not run of "
                  << o.trials;
    if (tally.refused > 0) std::cout << "; " << tally.refused << " refused";
    std::cout << "\n";
    if (!saved.isEmpty()) std::cerr << "saved " << saved.toStdString() << "\n";
}

int runDeploy(const DeployOpts& o) {
    const QUrl url(QString::fromStdString(o.url));
    if (const QString why = checkRobotUrl(url); !why.isEmpty())
        throw std::runtime_error("--url: " + why.toStdString());
    core::robot::RobotSpec robot = core::robot::loadRobotFile(o.robot);
    for (const std::string& t : o.topics)
        if (const std::string why = core::robot::setRobotTopic(robot, t); !why.empty())
            throw std::runtime_error("--topic " + t + ": " + why);
    const bool hostTrials = robot.trials == core::robot::TrialMode::Host;
    const std::string mode = !o.operatorMode.empty() ? o.operatorMode : hostTrials ? "ask" : "none";
    const core::ParseResult parsed = core::parseRuleFile(o.rules);
    if (!parsed.ok()) throw std::runtime_error(parsed.diagnostics.front().format(o.rules));
    int argc = 1;
    char name[] = "samuel";
    char* argv[] = {name, nullptr};
    QCoreApplication qapp(argc, argv);
    const core::Task task;
    DeploySeries series(o, robot, mode, parsed.ruleSet, task);
    SeriesResult s = series.run(url);
    if (s.rc == 1 || (s.rc == 3 && series.authenticationRefused()))
        throw std::runtime_error(s.failure.empty() ? "deploy failed" : s.failure);
    failWhenNothingRan(s);
    const DeployRecord record = recordOf(o, s, parsed.ruleSet, robot.name, task);
    QString saved;
    if (!o.out.empty()) {
        QString error;
        saved = newDeployRecordPath(QString::fromStdString(o.out), record.started);
        if (!writeDeployRecord(saved, record, &error))
            throw std::runtime_error(error.toStdString());
    }
    if (o.json)
        printJson(o, record, s, saved);
    else
        printText(o, record, s, saved);
    if (s.rc != 0) {
        std::cerr << "samuel deploy: " << s.failure << "\n";
        return 1;
    }
    return 0;
}

}  // namespace

Action addDeploy(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "deploy", "Run a rule set on a robot over rosbridge (samuel-robotd or a real one)");
    auto o = std::make_shared<DeployOpts>();
    addDeployOptions(cmd, *o);
    return [o]() { return runDeploy(*o); };
}

}  // namespace samuel::app::cli
