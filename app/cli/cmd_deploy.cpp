// samuel deploy: a rule set on a robot over the rosbridge link, a series of trials, a tally.
#include <QCoreApplication>
#include <QDateTime>
#include <QTimer>
#include <QUrl>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/cli/commands.h"
#include "app/cli/deploy_operator.h"
#include "app/robot/deploy_record.h"
#include "app/robot/robot_client.h"
#include "core/learn/measure/trials.h"
#include "core/robot/robot_spec.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"

namespace samuel::app::cli {

Action addDeploy(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "deploy", "Run a rule set on a robot over rosbridge (samuel-robotd or a real one)");
    struct Opts {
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
    auto o = std::make_shared<Opts>();
    cmd->add_option("--rules", o->rules, "Rule file to deploy")->required();
    cmd->add_option("--url", o->url, "The robot's rosbridge WebSocket URL");
    cmd->add_option("--secret", o->secret, "Authenticate with this secret (rosauth MAC)");
    cmd->add_option("--trials", o->trials, "Trials, each on a new layout (the paper: 15)")
        ->check(CLI::Range(1, 10000));
    cmd->add_option("--seed", o->seed, "Master seed of the trial layouts (as samuel test)");
    cmd->add_option("--timeout", o->timeout, "Seconds of real time allowed per trial")
        ->check(CLI::Range(1.0, 1e6));
    cmd->add_option("--robot", o->robot,
                    "Robot file or shipped name (samuel-robotd, generic-lidar, turtlebot3, "
                    "turtlebot4; docs/real-robot.md)");
    cmd->add_option("--operator", o->operatorMode,
                    "Who sets the room up between trials the host judges: ask (a person at this "
                    "terminal), json (a program: a setup line on stderr, start/skip/stop on "
                    "stdin) or none; default ask, none with trial services")
        ->check(CLI::IsMember({"ask", "json", "none"}));
    cmd->add_option("--topic", o->topics,
                    "A topic under another name, KEY=NAME (cmd_vel, odom, scan, sonar, ir, "
                    "bumper, estop, clock), e.g. cmd_vel=/robot1/cmd_vel; repeatable");
    cmd->add_option("--out", o->out,
                    "Save the deploy as DIR/deploys/YYYYMMDD-HHMMSS.json (e.g. the run directory)");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    return [=]() {
        const QUrl url(QString::fromStdString(o->url));
        if (const QString why = checkRobotUrl(url); !why.isEmpty())
            throw std::runtime_error("--url: " + why.toStdString());
        core::robot::RobotSpec robot = core::robot::loadRobotFile(o->robot);
        for (const std::string& t : o->topics)
            if (const std::string why = core::robot::setRobotTopic(robot, t); !why.empty())
                throw std::runtime_error("--topic " + t + ": " + why);
        const bool hostTrials = robot.trials == core::robot::TrialMode::Host;
        const std::string mode = !o->operatorMode.empty() ? o->operatorMode
                                 : hostTrials             ? "ask"
                                                          : "none";
        const core::ParseResult parsed = core::parseRuleFile(o->rules);
        if (!parsed.ok()) throw std::runtime_error(parsed.diagnostics.front().format(o->rules));
        int argc = 1;
        char name[] = "samuel";
        char* argv[] = {name, nullptr};
        QCoreApplication qapp(argc, argv);
        const core::Task task;
        RobotClient client(task);
        client.setSecret(QString::fromStdString(o->secret));
        client.setRobot(robot);
        std::unique_ptr<DeployOperator> person;
        if (mode != "none")
            person = std::make_unique<DeployOperator>(
                mode == "json" ? DeployOperator::Mode::Json : DeployOperator::Mode::Ask, task);
        std::vector<RobotTrial> done;
        std::string failure;
        std::optional<RobotTrial> interrupted;  // the trial a lost link cut short
        QTimer guard;
        guard.setSingleShot(true);
        bool broken = false, reached = false;
        const QDateTime started = QDateTime::currentDateTime();
        // Trial t's layout: the same as `samuel test --seed S` on trial t.
        auto layoutOf = [&](std::size_t t) {
            return core::trialSeeds(o->seed, core::Stream::User, {t}).layout;
        };
        auto run = [&] {
            guard.start(int(o->timeout * 1000));
            // A trial stopped by the time limit latched the e-stop: the series is a deliberate
            // command, so each trial starts with it cleared (where the robot has a way).
            client.clearEstop();
            client.runTrial(parsed.ruleSet, layoutOf(done.size()));
        };
        auto next = [&] {
            if (broken) return;
            if (int(done.size()) == o->trials) return QCoreApplication::exit(0);
            if (person)
                person->ask(int(done.size()), o->trials, layoutOf(done.size()));
            else
                run();
        };
        if (person) {
            QObject::connect(person.get(), &DeployOperator::answered, &qapp, [&](OperatorAnswer a) {
                if (a == OperatorAnswer::Start) return run();
                if (a == OperatorAnswer::Skip) {
                    RobotTrial skipped;
                    skipped.layoutSeed = layoutOf(done.size());
                    skipped.outcome = "skipped";
                    done.push_back(skipped);
                    return next();
                }
                QCoreApplication::exit(0);  // stop: the series ends with what ran
            });
            QObject::connect(person.get(), &DeployOperator::gone, &qapp, [&] {
                failure =
                    "the operator's input ended before trial " + std::to_string(done.size() + 1);
                QCoreApplication::exit(4);  // a series cut short: the partial tally, exit 1
            });
        }
        QObject::connect(&client, &RobotClient::connected, &qapp, [&] {
            reached = true;
            next();
        });
        QObject::connect(&client, &RobotClient::trialFinished, &qapp, [&](const RobotTrial& t) {
            guard.stop();
            if (broken) return;
            done.push_back(t);
            if (!o->json) {
                std::cerr << "trial " << done.size() << "/" << o->trials << ": layout "
                          << t.layoutSeed << " " << t.outcome << " after " << t.decisions
                          << " decisions";
                if (t.missed > 0) std::cerr << " (" << t.missed << " reading(s) lost)";
                if (!t.reason.empty()) std::cerr << ": " << t.reason;
                std::cerr << "\n";
            }
            if (person) person->tell(int(done.size()) - 1, t.outcome, t.decisions);
            QTimer::singleShot(0, &qapp, next);
        });
        QObject::connect(&client, &RobotClient::problem, &qapp, [&](const QString& m) {
            if (!reached) {
                failure = "cannot reach " + o->url + ": " + m.toStdString();
                QCoreApplication::exit(1);
            } else if (!o->json) {
                std::cerr << "samuel deploy: " << m.toStdString() << "\n";
            }
        });
        QObject::connect(&client, &RobotClient::trialInterrupted, &qapp,
                         [&](const RobotTrial& t) { interrupted = t; });
        QObject::connect(&client, &RobotClient::disconnected, &qapp, [&] {
            if (int(done.size()) < o->trials) {
                broken = true;
                guard.stop();
                // Say the cause: a secret helps only when authentication was refused.
                failure = client.authenticationRefused()
                              ? "the robot refused authentication" +
                                    std::string(o->secret.empty() ? " (does it want --secret?)"
                                                                  : " (is the secret right?)")
                              : "connection lost after trial " + std::to_string(done.size());
                // Let a trialInterrupted emitted right after this reach us before leaving.
                QTimer::singleShot(0, &qapp, [] { QCoreApplication::exit(3); });
            }
        });
        QObject::connect(&guard, &QTimer::timeout, &qapp, [&] {
            client.stop();  // trialFinished("stopped") continues with the next trial
        });
        client.connectTo(url);
        int rc = qapp.exec();
        if (rc == 1 || (rc == 3 && client.authenticationRefused()))
            throw std::runtime_error(failure.empty() ? "deploy failed" : failure);
        // A series in which nothing ran is a failure, whatever the cause, and says it.
        const auto ran = std::count_if(done.begin(), done.end(), [](const RobotTrial& t) {
            return t.outcome != "refused" && t.outcome != "skipped";
        });
        if (rc == 0 && ran == 0) {
            rc = 1;
            const auto refused = std::count_if(done.begin(), done.end(), [](const RobotTrial& t) {
                return t.outcome == "refused";
            });
            if (refused > 0)
                failure = "no trial ran: " +
                          std::string(refused == std::ptrdiff_t(done.size()) ? "every trial was"
                                                                             : "trials were") +
                          " refused (" + done.back().reason + ")";
            else if (!failure.empty())
                failure = "no trial ran: " + failure;
            else
                failure = done.empty() ? "no trial ran: the operator stopped the series"
                                       : "no trial ran: the operator skipped every trial";
        }
        // The simulation's own verdict on the same layouts, in the robot stand-in's profile;
        // after a lost link, on the trials that ended.
        const core::Profile reality = core::loadProfile("reality");
        DeployRecord record;
        record.rulesText = core::printRuleSet(parsed.ruleSet);
        record.name = parsed.ruleSet.name;
        record.file = o->rules;
        record.url = o->url;
        record.robot = robot.name;
        record.simulationProfile = reality.name;
        record.masterSeed = o->seed;
        record.wanted = o->trials;
        record.started = started;
        for (std::size_t t = 0; t < done.size(); ++t) {
            DeployedTrial d{int(t),
                            done[t].layoutSeed,
                            done[t].outcome,
                            done[t].decisions,
                            done[t].missed,
                            {},
                            0,
                            done[t].reason,
                            {}};
            simulateSameLayout(d, parsed.ruleSet, task, reality, o->seed);
            record.trials.push_back(d);
        }
        if (interrupted) {
            record.trials.push_back({int(done.size()),
                                     interrupted->layoutSeed,
                                     "interrupted",
                                     interrupted->decisions,
                                     0,
                                     {},
                                     0,
                                     interrupted->reason,
                                     {}});
            record.interruptions = 1;
        }
        const DeployTally tally = record.tally();
        const nlohmann::json per = perTrialJson(record);
        QString saved;
        if (!o->out.empty()) {
            QString error;
            saved = newDeployRecordPath(QString::fromStdString(o->out), record.started);
            if (!writeDeployRecord(saved, record, &error))
                throw std::runtime_error(error.toStdString());
        }
        if (o->json) {
            nlohmann::json j{{"rules", o->rules},
                             {"url", o->url},
                             {"trials", done.size()},
                             {"trials_wanted", o->trials},
                             {"successes", tally.successes},
                             {"simulated_successes", tally.simulatedSuccesses},
                             {"robot", robot.name},
                             {"interrupted", tally.interrupted},
                             {"refused", tally.refused},
                             {"skipped", tally.skipped},
                             {"not_run", tally.notRun},
                             {"compared", comparedJson(record)},
                             {"per_trial", per}};
            if (rc != 0) j["error"] = failure;
            if (!saved.isEmpty()) j["saved"] = saved.toStdString();
            std::cout << j.dump(2) << "\n";
        } else {
            // Each with its Wilson 95 % interval, over the trials that ended on their own.
            std::cout << "robot: "
                      << tallyWithInterval(tally.successes, tally.completed).toStdString()
                      << " trials reached the goal (simulation, " << record.simulationProfile
                      << " profile, same layouts: "
                      << tallyWithInterval(tally.simulatedSuccesses, tally.completed).toStdString()
                      << "; 95 % Wilson intervals)";
            if (rc != 0 || tally.notRun > 0 || tally.stopped > 0)
                std::cout << "; " << tally.interrupted << " interrupted, " << tally.notRun
                          << " not run of " << o->trials;
            if (tally.refused > 0) std::cout << "; " << tally.refused << " refused";
            std::cout << "\n";
            if (!saved.isEmpty()) std::cerr << "saved " << saved.toStdString() << "\n";
        }
        if (rc != 0) {
            std::cerr << "samuel deploy: " << failure << "\n";
            return 1;
        }
        return 0;
    };
}

}  // namespace samuel::app::cli
