#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "learn/experiment.h"
#include "learn/trials.h"
#include "parallel.h"
#include "rules/rule_text.h"
#include "sim/baselines.h"

namespace samuel::app::cli {

Action addTest(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("test", "Test a rule set (or a baseline controller) on random trials");
    struct Opts {
        std::string rules;
        std::string controller;
        std::string experiment;
        int trials = 200;
        std::string profile = "paper";
        std::uint64_t seed = 1;
        bool learn = false;
        bool json = false;
        int threads = 0;
    };
    auto o = std::make_shared<Opts>();
    const std::string names = core::baselineNameList();
    auto* rulesOpt = cmd->add_option("--rules", o->rules, "Rule file");
    auto* ctrlOpt = cmd->add_option("--controller", o->controller,
                                    "A hand-coded baseline instead of rules: " + names);
    rulesOpt->excludes(ctrlOpt);
    cmd->add_option(
        "--experiment", o->experiment,
        "Take the task, the interpreter settings and (without --profile) the test profile from "
        "this experiment");
    cmd->add_option("--trials", o->trials, "Number of trials")->check(CLI::Range(1, 1000000));
    auto* profileOpt = cmd->add_option("--profile", o->profile, "Profile name or JSON file");
    cmd->add_option("--seed", o->seed, "Master seed of the trial layouts");
    cmd->add_flag("--learn", o->learn, "Let strengths learn between trials (runs sequentially)");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
    return [=]() {
        if (o->rules.empty() == o->controller.empty())
            throw std::runtime_error("give --rules FILE or --controller NAME (" + names + ")");
        if (!o->controller.empty() && !core::makeBaseline(o->controller))
            throw std::runtime_error("unknown controller '" + o->controller + "'; known: " + names);
        if (!o->controller.empty() && o->learn)
            throw std::runtime_error("--learn needs --rules: a baseline has no strengths");
        core::Task task;
        core::InterpreterOptions interpreter;
        std::string profileName = o->profile;
        if (!o->experiment.empty()) {
            const core::Experiment e = core::loadExperiment(o->experiment);
            task = e.task;
            interpreter = e.ga.interpreter;
            if (profileOpt->count() == 0) profileName = e.testProfileName;
        }
        core::RuleSet rs = o->rules.empty() ? core::RuleSet{} : core::loadRuleSet(o->rules);
        const core::Profile profile = core::loadProfile(profileName);
        const std::string subject = o->rules.empty() ? o->controller : o->rules;
        std::vector<core::TrialSeeds> seeds(o->trials);
        for (int t = 0; t < o->trials; ++t)
            seeds[t] = core::trialSeeds(o->seed, core::Stream::User, {std::uint64_t(t)});
        std::vector<core::EpisodeResult> results(o->trials);
        if (o->learn) {
            for (int t = 0; t < o->trials; ++t) {
                auto rec = core::runTrial(rs, task, profile, seeds[t], interpreter);
                core::shareProfit(rs, rec.active, rec.result.payoff, {});
                results[t] = rec.result;
            }
        } else if (!o->controller.empty()) {
            core::parallelFor(results.size(), o->threads, [&](std::size_t t) {
                auto c = core::makeBaseline(o->controller);
                results[t] =
                    core::runEpisode(task, profile, core::generateLayout(task, seeds[t].layout), *c,
                                     seeds[t].noise, seeds[t].decision);
            });
        } else {
            core::parallelFor(results.size(), o->threads, [&](std::size_t t) {
                results[t] = core::runTrial(rs, task, profile, seeds[t], interpreter).result;
            });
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
            nlohmann::json j = {{o->rules.empty() ? "controller" : "rules", subject},
                                {"profile", profile.name},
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
            std::cout << std::fixed << std::setprecision(1) << subject << " on " << sum.trials
                      << " trials (" << profile.name << " profile, seed " << o->seed << "):\n"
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
