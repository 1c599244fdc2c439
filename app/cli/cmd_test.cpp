// samuel test: a rule set, baseline or policy on random trials, under one profile or several
// (paired: the same layouts and random streams under each).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/trial_subject.h"
#include "core/learn/measure/stats.h"
#include "core/learn/measure/transfer.h"
#include "core/learn/measure/trials.h"

namespace samuel::app::cli {

namespace {

using core::ProfileTrials;

struct TestOpts {
    TrialSubjectOptions subject;
    int trials = 200;
    std::uint64_t seed = 1;
    bool learn = false;
    bool json = false;
    int threads = 0;
};

// The subject on seeds under every profile: learning between trials as an experiment's
// generation does (each profile from the file's strengths, sequentially), or frozen.
std::vector<ProfileTrials> runProfiles(const TrialSubject& subject,
                                       const std::vector<core::TrialSeeds>& seeds,
                                       const TestOpts& o) {
    if (!o.learn)
        return core::playOnProfiles(
            [&](const core::TrialSeeds& s, const core::Profile& p) { return subject.run(s, p); },
            subject.profiles, seeds, o.threads);
    std::vector<ProfileTrials> runs;
    for (const core::Profile& profile : subject.profiles) {
        ProfileTrials run;
        run.profile = profile.name;
        core::RuleSet rules = subject.rules;
        core::InterpreterOptions learning = subject.interpreter;
        learning.sampleStrengths = subject.explore;
        for (const core::TrialSeeds& s : seeds) {
            auto rec = core::runTrial(rules, subject.task, profile, s, learning);
            core::learnFromTrial(rules, rec, subject.credit);
            run.results.push_back(rec.result);
            run.summary.add(rec.result);
        }
        runs.push_back(std::move(run));
    }
    return runs;
}

nlohmann::json perTrialJson(const ProfileTrials& run, const std::vector<core::TrialSeeds>& seeds) {
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t t = 0; t < seeds.size(); ++t)
        per.push_back({{"trial", t},
                       {"layout_seed", seeds[t].layout},
                       {"outcome", core::outcomeName(run.results[t].outcome)},
                       {"steps", run.results[t].steps},
                       {"payoff", run.results[t].payoff}});
    return per;
}

nlohmann::json profileJson(const ProfileTrials& run) {
    const core::Interval w = core::wilson(run.summary.successes, run.summary.trials);
    return {{"profile", run.profile},
            {"trials", run.summary.trials},
            {"successes", run.summary.successes},
            {"success_rate", run.summary.successRate()},
            {"wilson95", {w.lo, w.hi}},
            {"collisions", run.summary.collisions},
            {"timeouts", run.summary.timeouts},
            {"mean_payoff", run.summary.meanPayoff},
            {"mean_steps", run.summary.meanSteps}};
}

nlohmann::json pairedJson(const core::PairedComparison& c) {
    return {{"profile", c.profile},
            {"versus", c.versus},
            {"trials", c.table.n()},
            {"difference", c.table.difference()},
            {"newcombe95", {c.newcombe95.lo, c.newcombe95.hi}},
            {"mcnemar_p", c.mcnemarP},
            {"discordant", {c.table.secondOnly, c.table.firstOnly}}};
}

nlohmann::json resultJson(const TrialSubject& subject, const std::vector<ProfileTrials>& runs,
                          const std::vector<core::TrialSeeds>& seeds, const TestOpts& o) {
    const core::TrialSummary& sum = runs.front().summary;
    // The first profile's figures at the top, as before profiles could repeat.
    nlohmann::json j = {{subject.controller.empty() ? "rules" : "controller", subject.name},
                        {"profile", runs.front().profile},
                        {"seed", o.seed},
                        {"trials", sum.trials},
                        {"successes", sum.successes},
                        {"collisions", sum.collisions},
                        {"timeouts", sum.timeouts},
                        {"success_rate", sum.successRate()},
                        {"mean_payoff", sum.meanPayoff},
                        {"mean_steps", sum.meanSteps},
                        {"per_trial", perTrialJson(runs.front(), seeds)}};
    j["profiles"] = nlohmann::json::array();
    j["paired"] = nlohmann::json::array();
    for (const ProfileTrials& run : runs) {
        nlohmann::json p = profileJson(run);
        if (runs.size() > 1) p["per_trial"] = perTrialJson(run, seeds);
        j["profiles"].push_back(p);
    }
    for (const core::PairedComparison& c : core::compareWithFirst(runs))
        j["paired"].push_back(pairedJson(c));
    return j;
}

void printText(const TrialSubject& subject, const std::vector<ProfileTrials>& runs,
               const TestOpts& o) {
    for (const ProfileTrials& run : runs) {
        const core::TrialSummary& sum = run.summary;
        std::cout << std::fixed << std::setprecision(1) << subject.name << " on " << sum.trials
                  << " trials (" << run.profile << " profile, seed " << o.seed << "):\n"
                  << "  successes  " << sum.successes << " (" << 100 * sum.successRate() << " %)\n";
        if (runs.size() > 1) {
            const core::Interval w = core::wilson(sum.successes, sum.trials);
            std::cout << "  95 % interval " << 100 * w.lo << "-" << 100 * w.hi << " % (Wilson)\n";
        }
        std::cout << "  collisions " << sum.collisions << "\n"
                  << "  timeouts   " << sum.timeouts << "\n"
                  << std::setprecision(3) << "  mean payoff " << sum.meanPayoff << "\n"
                  << std::setprecision(1) << "  mean steps  " << sum.meanSteps << "\n";
    }
    if (runs.size() < 2) return;
    std::cout << "paired against " << runs.front().profile << " (the same "
              << runs.front().summary.trials << " layouts and random streams):\n";
    for (const core::PairedComparison& c : core::compareWithFirst(runs)) {
        const core::PairedTable& t = c.table;
        std::cout << std::setprecision(1) << "  " << c.profile << ": " << std::showpos
                  << 100 * t.difference() << " points" << std::noshowpos << ", 95 % interval "
                  << 100 * c.newcombe95.lo << " to " << 100 * c.newcombe95.hi
                  << " (Newcombe), McNemar exact p " << std::defaultfloat << std::setprecision(2)
                  << c.mcnemarP << std::fixed << "; " << t.secondOnly << " trials succeed under "
                  << c.versus << " only, " << t.firstOnly << " under " << c.profile << " only\n";
    }
}

}  // namespace

Action addTest(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "test", "Test a rule set (or a policy, or a baseline controller) on random trials");
    auto o = std::make_shared<TestOpts>();
    addTrialSubjectOptions(cmd, o->subject, true);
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
        const TrialSubject subject = resolveTrialSubject(o->subject);
        // One list of seeds for every profile: the pairing.
        const std::vector<core::TrialSeeds> seeds = core::userTrialSeeds(o->seed, o->trials);
        const std::vector<ProfileTrials> runs = runProfiles(subject, seeds, *o);
        if (o->json)
            std::cout << resultJson(subject, runs, seeds, *o).dump(2) << "\n";
        else
            printText(subject, runs, *o);
        return 0;
    };
}

}  // namespace samuel::app::cli
