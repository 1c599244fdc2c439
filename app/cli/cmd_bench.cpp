#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli/commands.h"
#include "random.h"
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
        out["repetitions"] = reps;
        if (*json) {
            std::cout << out.dump(2) << "\n";
        } else {
            std::cout << std::fixed << std::setprecision(0) << "simulator, paper profile:   "
                      << out["sim_decision_steps_per_second"].get<double>()
                      << " decision steps/s (one thread, median of " << reps << ")\n"
                      << "simulator, reality profile: "
                      << out["sim_decision_steps_per_second_reality"].get<double>()
                      << " decision steps/s\n";
        }
        return 0;
    };
}

}  // namespace samuel::app::cli
