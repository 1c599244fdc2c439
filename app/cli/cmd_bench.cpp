#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include <filesystem>

#include "cli/commands.h"
#include "learn/learner.h"
#include "learn/run_directory.h"
#include "learn/trials.h"
#include "random.h"
#include "resources.h"
#include "rules/rule_text.h"
#include "sim/episode.h"

namespace samuel::app::cli {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// Decision steps per second of the simulator with the hand-coded controller, one thread:
// the median of `reps` repetitions of `episodes` episodes.
double simStepsPerSecond(const core::Profile& profile, int episodes, int reps) {
    const core::Task task;
    std::vector<double> rates;
    for (int r = 0; r < reps; ++r) {
        long steps = 0;
        const auto t0 = Clock::now();
        for (int e = 0; e < episodes; ++e) {
            const auto seed = core::deriveSeed(42, core::Stream::User, {std::uint64_t(e)});
            core::HeadingController c;
            steps +=
                core::runEpisode(task, profile, core::generateLayout(task, seed), c, seed, seed)
                    .steps;
        }
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        rates.push_back(steps / s);
    }
    return median(rates);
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
    rd.start(learner);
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
        out["sim_decision_steps_per_second_reality"] =
            simStepsPerSecond(core::loadProfile("reality"), episodes, reps);
        out["interpreter_ns_per_decision_50_rules"] = interpreterNsPerDecision(reps);
        if (!*quick) {
            out["paper_run_seconds_1_thread"] = paperRunSeconds(1);
            out["paper_run_seconds_2_threads"] = paperRunSeconds(2);
            out["paper_run_speedup_2_threads"] = out["paper_run_seconds_1_thread"].get<double>() /
                                                 out["paper_run_seconds_2_threads"].get<double>();
        }
        out["repetitions"] = reps;
        if (*json) {
            std::cout << out.dump(2) << "\n";
        } else {
            std::cout << std::fixed << std::setprecision(0) << "simulator, paper profile:   "
                      << out["sim_decision_steps_per_second"].get<double>()
                      << " decision steps/s (one thread, median of " << reps << ")\n"
                      << "simulator, reality profile: "
                      << out["sim_decision_steps_per_second_reality"].get<double>()
                      << " decision steps/s\n"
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
