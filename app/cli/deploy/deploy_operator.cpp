// The operator of a deploy: a person at the terminal or a program over JSON lines.
#include "app/cli/deploy/deploy_operator.h"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/robot/line_reader.h"
#include "core/robot/room_setup.h"
#include "core/sim/layout.h"

namespace samuel::app::cli {

DeployOperator::DeployOperator(Mode mode, const core::Task& task, QObject* parent)
    : QObject(parent), mode_(mode), task_(task), input_(new LineReader(0, this)) {
    connect(input_, &LineReader::lineRead, this, &DeployOperator::onLine);
    connect(input_, &LineReader::ended, this, [this] {
        ended_ = true;
        if (waiting_ && early_.isEmpty()) waiting_ = false, emit gone();
    });
}

void DeployOperator::ask(int trial, int trials, std::uint64_t layoutSeed) {
    const core::Layout layout = core::generateLayout(task_, layoutSeed);
    if (mode_ == Mode::Json) {
        nlohmann::json j = core::robot::roomSetupJson(task_, layout);
        j["event"] = "setup";
        j["trial"] = trial + 1;
        j["trials"] = trials;
        j["answers"] = {"start", "skip", "stop"};
        std::cerr << j.dump() << std::endl;
    } else {
        std::cerr << "\nTrial " << trial + 1 << " of " << trials << ": set the room up as layout "
                  << layoutSeed << " (samuel layout --seed " << layoutSeed
                  << " --svg room.svg draws it at scale).\n";
        for (const auto& b : core::robot::roomSetupJson(task_, layout).at("boxes")) {
            const auto& c = b.at("centre_m");
            std::fprintf(stderr, "  box %.2f m: centre %.2f m ahead, %.2f m %s of the start\n",
                         b.at("side_m").get<double>(), c[0].get<double>(),
                         std::abs(c[1].get<double>()), c[1].get<double>() >= 0 ? "left" : "right");
        }
        std::cerr << "Put the robot at the start facing the goal, then press Enter to start, s "
                     "Enter to skip this trial, q Enter to stop the series: "
                  << std::flush;
    }
    waiting_ = true;
    if (!early_.isEmpty())
        answer(early_.takeFirst());
    else if (ended_)
        waiting_ = false, emit gone();
}

void DeployOperator::tell(int trial, const std::string& outcome, int decisions) {
    if (mode_ != Mode::Json) return;
    std::cerr << nlohmann::json{{"event", "trial"},
                                {"trial", trial + 1},
                                {"outcome", outcome},
                                {"decisions", decisions}}
                     .dump()
              << std::endl;
}

void DeployOperator::onLine(const QString& line) {
    // A program may answer ahead (`yes start | samuel deploy …`); a person's keys pressed
    // while a trial ran answer nothing.
    if (!waiting_) {
        if (mode_ == Mode::Json) early_ << line;
        return;
    }
    answer(line);
}

void DeployOperator::answer(const QString& line) {
    const QString a = line.trimmed().toLower();
    OperatorAnswer answer;
    if (a.isEmpty() ? mode_ == Mode::Ask : a == "start" || a == "y")
        answer = OperatorAnswer::Start;
    else if (a == "s" || a == "skip")
        answer = OperatorAnswer::Skip;
    else if (a == "q" || a == "stop" || a == "quit")
        answer = OperatorAnswer::Stop;
    else {
        if (mode_ == Mode::Json)
            std::cerr << "samuel deploy: the operator said '" << line.toStdString()
                      << "'; expected start, skip or stop" << std::endl;
        else
            std::cerr << "Enter, s or q: " << std::flush;
        return;
    }
    waiting_ = false;
    emit answered(answer);
}

}  // namespace samuel::app::cli
