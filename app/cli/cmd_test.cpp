// samuel test: a rule set, baseline or policy on random trials.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/trial_subject.h"
#include "core/learn/trials.h"
#include "core/parallel.h"

namespace samuel::app::cli {

Action addTest(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "test", "Test a rule set (or a policy, or a baseline controller) on random trials");
    struct Opts {
        TrialSubjectOptions subject;
        int trials = 200;
        std::uint64_t seed = 1;
        bool learn = false;
        bool json = false;
        int threads = 0;
    };
    auto o = std::make_shared<Opts>();
    addTrialSubjectOptions(cmd, o->subject);
    cmd->add_option("--trials", o->trials, "Number of trials")->check(CLI::Range(1, 1000000));
    cmd->add_option("--seed", o->seed, "Master seed of the trial layouts");
    cmd->add_flag("--learn", o->learn,
                  "Let strengths learn between trials, as --experiment's generations do (runs "
                  "sequentially)");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
    return [=]() {
        if ((!o->subject.controller.empty() || !o->subject.policy.empty()) && o->learn)
            throw std::runtime_error(
                "--learn needs --rules: a baseline or a policy has no strengths");
        TrialSubject subject = resolveTrialSubject(o->subject);
        std::vector<core::TrialSeeds> seeds(o->trials);
        for (int t = 0; t < o->trials; ++t)
            seeds[t] = core::trialSeeds(o->seed, core::Stream::User, {std::uint64_t(t)});
        std::vector<core::EpisodeResult> results(o->trials);
        if (o->learn) {
            core::InterpreterOptions learning = subject.interpreter;
            learning.sampleStrengths = subject.explore;
            for (int t = 0; t < o->trials; ++t) {
                auto rec = core::runTrial(subject.rules, subject.task, subject.profile, seeds[t],
                                          learning);
                core::learnFromTrial(subject.rules, rec, subject.credit);
                results[t] = rec.result;
            }
        } else {
            core::parallelFor(results.size(), o->threads,
                              [&](std::size_t t) { results[t] = subject.run(seeds[t]); });
        }
        core::TrialSummary sum;
        for (const auto& r : results) sum.add(r);
        if (o->json) {
            nlohmann::json per = nlohmann::json::array();
            for (int t = 0; t < o->trials; ++t)
                per.push_back({{"trial", t},
                               {"layout_seed", seeds[t].layout},
                               {"outcome", core::outcomeName(results[t].outcome)},
                               {"steps", results[t].steps},
                               {"payoff", results[t].payoff}});
            nlohmann::json j = {{subject.controller.empty() ? "rules" : "controller", subject.name},
                                {"profile", subject.profile.name},
                                {"seed", o->seed},
                                {"trials", sum.trials},
                                {"successes", sum.successes},
                                {"collisions", sum.collisions},
                                {"timeouts", sum.timeouts},
                                {"success_rate", sum.successRate()},
                                {"mean_payoff", sum.meanPayoff},
                                {"mean_steps", sum.meanSteps},
                                {"per_trial", per}};
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << std::fixed << std::setprecision(1) << subject.name << " on " << sum.trials
                      << " trials (" << subject.profile.name << " profile, seed " << o->seed
                      << "):\n"
                      << "  successes  " << sum.successes << " (" << 100 * sum.successRate()
                      << " %)\n"
                      << "  collisions " << sum.collisions << "\n"
                      << "  timeouts   " << sum.timeouts << "\n"
                      << std::setprecision(3) << "  mean payoff " << sum.meanPayoff << "\n"
                      << std::setprecision(1) << "  mean steps  " << sum.meanSteps << "\n";
        }
        return 0;
    };
}

}  // namespace samuel::app::cli
