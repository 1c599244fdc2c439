// samuel deploy: a rule set on a robot over the rosbridge link, a series of trials, a tally.
#include <QCoreApplication>
#include <QTimer>
#include <QUrl>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/robot/robot_client.h"
#include "core/learn/trials.h"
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
    cmd->add_option("--topic", o->topics,
                    "A topic under another name, KEY=NAME (cmd_vel, sonar, ir, bumper, odom, "
                    "estop), e.g. cmd_vel=/robot1/cmd_vel; repeatable");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    return [=]() {
        core::robot::Topics topics;
        for (const std::string& t : o->topics)
            if (const std::string why = core::robot::setTopic(topics, t); !why.empty())
                throw std::runtime_error("--topic " + t + ": " + why);
        const core::ParseResult parsed = core::parseRuleFile(o->rules);
        if (!parsed.ok()) throw std::runtime_error(parsed.diagnostics.front().format(o->rules));
        int argc = 1;
        char name[] = "samuel";
        char* argv[] = {name, nullptr};
        QCoreApplication qapp(argc, argv);
        const core::Task task;
        RobotClient client(task);
        client.setSecret(QString::fromStdString(o->secret));
        client.topics = topics;
        std::vector<RobotTrial> done;
        std::string failure;
        QTimer guard;
        guard.setSingleShot(true);
        bool broken = false;
        auto next = [&] {
            if (broken) return;
            if (int(done.size()) == o->trials) return QCoreApplication::exit(0);
            // The same layouts as `samuel test --seed S` on trial t.
            const auto seeds = core::trialSeeds(o->seed, core::Stream::User, {done.size()});
            guard.start(int(o->timeout * 1000));
            // A trial stopped by the time limit latched the e-stop: the series is a deliberate
            // command, so each trial starts with it cleared.
            client.clearEstop();
            client.runTrial(parsed.ruleSet, seeds.layout);
        };
        QObject::connect(&client, &RobotClient::connected, &qapp, next);
        QObject::connect(&client, &RobotClient::trialFinished, &qapp, [&](const RobotTrial& t) {
            guard.stop();
            if (broken) return;
            done.push_back(t);
            if (!o->json)
                std::cerr << "trial " << done.size() << "/" << o->trials << ": layout "
                          << t.layoutSeed << " " << t.outcome << " after " << t.decisions
                          << " decisions\n";
            QTimer::singleShot(0, &qapp, next);
        });
        QObject::connect(&client, &RobotClient::problem, &qapp, [&](const QString& m) {
            if (!client.isConnected()) {
                failure = "cannot reach " + o->url + ": " + m.toStdString();
                QCoreApplication::exit(1);
            } else {
                std::cerr << "samuel deploy: " << m.toStdString() << "\n";
            }
        });
        QObject::connect(&client, &RobotClient::disconnected, &qapp, [&] {
            if (int(done.size()) < o->trials) {
                broken = true;
                failure = "the robot closed the connection" +
                          std::string(o->secret.empty() ? " (does it want --secret?)" : "");
                QCoreApplication::exit(1);
            }
        });
        QObject::connect(&guard, &QTimer::timeout, &qapp, [&] {
            client.stop();  // trialFinished("stopped") continues with the next trial
        });
        client.connectTo(QUrl(QString::fromStdString(o->url)));
        const int rc = qapp.exec();
        if (rc != 0) throw std::runtime_error(failure.empty() ? "deploy failed" : failure);
        // The simulation's own verdict on the same layouts, in the robot stand-in's profile.
        const core::Profile reality = core::loadProfile("reality");
        int successes = 0, simSuccesses = 0;
        nlohmann::json per = nlohmann::json::array();
        for (std::size_t t = 0; t < done.size(); ++t) {
            const auto seeds = core::trialSeeds(o->seed, core::Stream::User, {t});
            const auto sim = core::runTrial(parsed.ruleSet, task, reality, seeds, {});
            const std::string simOutcome(core::outcomeName(sim.result.outcome));
            successes += done[t].outcome == "success";
            simSuccesses += sim.result.outcome == core::Outcome::Success;
            per.push_back({{"trial", t},
                           {"layout_seed", done[t].layoutSeed},
                           {"outcome", done[t].outcome},
                           {"decisions", done[t].decisions},
                           {"simulated_outcome", simOutcome}});
        }
        if (o->json) {
            std::cout << nlohmann::json{{"rules", o->rules},
                                        {"url", o->url},
                                        {"trials", done.size()},
                                        {"successes", successes},
                                        {"simulated_successes", simSuccesses},
                                        {"per_trial", per}}
                             .dump(2)
                      << "\n";
        } else {
            std::cout << "robot: " << successes << " / " << done.size()
                      << " trials reached the goal (simulation, reality profile, same layouts: "
                      << simSuccesses << " / " << done.size() << ")\n";
        }
        return 0;
    };
}

}  // namespace samuel::app::cli
