// samuel bench: simulator, interpreter and learner throughput against a reference kernel.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include <filesystem>

#include "app/cli/commands.h"
#include "core/learn/ga/learner.h"
#include "core/learn/measure/trials.h"
#include "core/learn/run/experiment.h"
#include "core/learn/run/run_directory.h"
#include "core/random.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "core/sim/episode.h"
#include "core/sim/layout.h"
#include "core/sim/sensors.h"
#include "core/sim/units.h"

namespace samuel::app::cli {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// Decision steps per second of one thread: the median of `reps` repetitions of `episodes`
// episodes, episode e run by episode(seed of e), which returns its decisions.
template <class Episode>
double stepsPerSecond(int episodes, int reps, const Episode& episode) {
    std::vector<double> rates;
    for (int r = 0; r < reps; ++r) {
        long steps = 0;
        const auto t0 = Clock::now();
        for (int e = 0; e < episodes; ++e)
            steps += episode(core::deriveSeed(42, core::Stream::User, {std::uint64_t(e)}));
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        rates.push_back(steps / s);
    }
    return median(rates);
}

// The simulator with the hand-coded controller.
double simStepsPerSecond(const core::Profile& profile, int episodes, int reps) {
    const core::Task task;
    return stepsPerSecond(episodes, reps, [&](std::uint64_t seed) {
        core::HeadingController c;
        return core::runEpisode(task, profile, core::generateLayout(task, seed), c, seed, seed)
            .steps;
    });
}

// The analytic reference kernel (issue #13): the same decisions as simStepsPerSecond's paper
// profile — the same rays against the room's boxes and walls, the same virtual-sensor groups,
// the same controller — with exact unicycle kinematics and a disc-against-box overlap test in
// place of the physics engine. What a decision costs without Box2D; the simulator's figure
// divided by this one is the ratio that holds across machines.
double kernelStepsPerSecond(int episodes, int reps) {
    const core::Task task;
    const core::Profile paper = core::loadProfile("paper");
    return stepsPerSecond(episodes, reps, [&](std::uint64_t seed) {
        int steps = 0;
        const core::Layout layout = core::generateLayout(task, seed);
        core::SensorArray sensors(task, layout, paper, nullptr);
        core::HeadingController c;
        core::Pose pose{task.startX, task.startY, core::units::degToRad(task.startHeading)};
        core::Action prev;
        core::RawSensors raw;
        for (int step = 0; step < task.maxSteps; ++step, ++steps) {
            sensors.read(pose, raw);
            const core::SensorState vs = core::virtualSensors(raw, pose, task, step, prev.speed);
            prev = c.decide(vs, prev).action;
            const double v = prev.speed, w = core::units::degToRad(prev.turn),
                         dt = task.decisionPeriod;
            if (std::abs(w) > 1e-9) {
                pose.x += v / w * (std::sin(pose.theta + w * dt) - std::sin(pose.theta));
                pose.y -= v / w * (std::cos(pose.theta + w * dt) - std::cos(pose.theta));
            } else {
                pose.x += v * dt * std::cos(pose.theta);
                pose.y += v * dt * std::sin(pose.theta);
            }
            pose.theta += w * dt;
            bool hit = pose.x < task.robotRadius || pose.y < task.robotRadius ||
                       pose.x > task.roomWidth - task.robotRadius ||
                       pose.y > task.roomHeight - task.robotRadius;
            for (const core::Box& b : layout.boxes) {
                const double dx = std::max({b.minX() - pose.x, 0.0, pose.x - b.maxX()});
                const double dy = std::max({b.minY() - pose.y, 0.0, pose.y - b.maxY()});
                hit = hit || dx * dx + dy * dy < task.robotRadius * task.robotRadius;
            }
            if (hit || std::hypot(pose.x - task.goalX, pose.y - task.goalY) < task.goalRadius) {
                ++steps;
                break;
            }
        }
        return steps;
    });
}

// Nanoseconds per decision of the interpreter on a 50-rule set, over sensor states recorded
// from real episodes (so matching sees realistic values).
double interpreterNsPerDecision(int reps) {
    const core::Task task;
    const core::Profile paper = core::loadProfile("paper");
    const core::RuleSet rs =
        core::loadRuleSet(core::resourcePath("bench/fifty-rules.rules").string());
    const core::RuleSet seed =
        core::loadRuleSet(core::resourcePath("seeds/dodge-and-seek.rules").string());
    std::vector<core::SensorState> states;
    for (std::uint64_t t = 0; states.size() < 4000; ++t) {
        core::Trace trace;
        core::runTrial(seed, task, paper, core::trialSeeds(7, core::Stream::User, {t}), {}, &trace);
        for (const auto& s : trace.steps) states.push_back(s.sensors);
    }
    std::vector<double> ns;
    double sink = 0;
    for (int r = 0; r < reps; ++r) {
        core::Interpreter in(rs);
        in.beginEpisode(1);
        core::Action prev;
        const auto t0 = Clock::now();
        for (int k = 0; k < 25; ++k)
            for (const auto& s : states) prev = in.decide(s, prev).action;
        const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
        sink += prev.speed;
        ns.push_back(1e9 * sec / (25.0 * double(states.size())));
    }
    if (sink == 12345.678) std::cerr << "";  // keeps the loop from being optimised away
    return median(ns);
}

// Wall time of one whole paper experiment as `samuel learn` runs it: baselines, every
// generation with its checkpoint, and the champion's fresh re-test.
double paperRunSeconds(int threads) {
    core::Experiment e =
        core::loadExperiment(core::resourcePath("experiments/paper.experiment.json"));
    const auto dir = std::filesystem::temp_directory_path() /
                     ("samuel-bench-" + std::to_string(::getpid()) + "-" + std::to_string(threads));
    std::filesystem::remove_all(dir);
    const auto t0 = Clock::now();
    core::Learner learner(e, {}, threads);
    core::RunDirectory rd(dir, false);
    core::startRun(rd, learner);
    while (!learner.finished()) rd.record(learner, *learner.step(), 0.0);
    rd.finish(learner);  // the champion's fresh re-test, as samuel learn ends
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    std::filesystem::remove_all(dir);
    return s;
}

}  // namespace

Action addBench(CLI::App& app) {
    auto* cmd = app.add_subcommand("bench", "Measure simulator and learner throughput");
    auto json = std::make_shared<bool>(false);
    auto quick = std::make_shared<bool>(false);
    cmd->add_flag("--json", *json, "Print one JSON object");
    cmd->add_flag("--quick", *quick, "Fewer repetitions (for smoke tests)");
    return [=]() {
        const int reps = *quick ? 1 : 5;
        const int episodes = *quick ? 20 : 300;
        nlohmann::json out;
        out["sim_decision_steps_per_second"] =
            simStepsPerSecond(core::loadProfile("paper"), episodes, reps);
        out["reference_kernel_steps_per_second"] = kernelStepsPerSecond(episodes, reps);
        out["sim_to_kernel_ratio"] = out["sim_decision_steps_per_second"].get<double>() /
                                     out["reference_kernel_steps_per_second"].get<double>();
        out["sim_decision_steps_per_second_reality"] =
            simStepsPerSecond(core::loadProfile("reality"), episodes, reps);
        out["sim_decision_steps_per_second_general"] =
            simStepsPerSecond(core::loadProfile("general"), episodes, reps);
        out["interpreter_ns_per_decision_50_rules"] = interpreterNsPerDecision(reps);
        if (!*quick) {
            // Medians of three runs each, one and two threads taking turns (the machine's
            // noise then falls on both alike).
            std::vector<double> one, two;
            for (int r = 0; r < 3; ++r)
                one.push_back(paperRunSeconds(1)), two.push_back(paperRunSeconds(2));
            out["paper_run_seconds_1_thread"] = median(one);
            out["paper_run_seconds_2_threads"] = median(two);
            out["paper_run_speedup_2_threads"] = median(one) / median(two);
        }
        out["repetitions"] = reps;
        if (*json) {
            std::cout << out.dump(2) << "\n";
        } else {
            std::cout << std::fixed << std::setprecision(0) << "simulator, paper profile:   "
                      << out["sim_decision_steps_per_second"].get<double>()
                      << " decision steps/s (one thread, median of " << reps << ")\n"
                      << "reference kernel:           "
                      << out["reference_kernel_steps_per_second"].get<double>()
                      << " decision steps/s (no physics engine; simulator at "
                      << std::setprecision(2) << out["sim_to_kernel_ratio"].get<double>()
                      << std::setprecision(0) << " of it)\n"
                      << "simulator, reality profile: "
                      << out["sim_decision_steps_per_second_reality"].get<double>()
                      << " decision steps/s\n"
                      << "simulator, general profile: "
                      << out["sim_decision_steps_per_second_general"].get<double>()
                      << " decision steps/s (ranges drawn per episode)\n"
                      << "interpreter, 50 rules:      "
                      << out["interpreter_ns_per_decision_50_rules"].get<double>()
                      << " ns per decision\n";
            if (out.contains("paper_run_seconds_1_thread"))
                std::cout << std::setprecision(2) << "paper experiment, 1 thread:  "
                          << out["paper_run_seconds_1_thread"].get<double>() << " s\n"
                          << "paper experiment, 2 threads: "
                          << out["paper_run_seconds_2_threads"].get<double>() << " s (speed-up "
                          << out["paper_run_speedup_2_threads"].get<double>() << ")\n";
        }
        return 0;
    };
}

}  // namespace samuel::app::cli
