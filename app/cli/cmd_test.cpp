// samuel test: a rule set, baseline or policy on random trials, under one profile or several
// (paired: the same layouts and random streams under each).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/trial_subject.h"
#include "core/learn/stats.h"
#include "core/learn/trials.h"
#include "core/parallel.h"

namespace samuel::app::cli {

namespace {

// One profile's trials, in the order of the seeds.
struct ProfileRun {
    std::string name;
    std::vector<core::EpisodeResult> results;
    core::TrialSummary sum;
};

struct TestOpts {
    TrialSubjectOptions subject;
    int trials = 200;
    std::uint64_t seed = 1;
    bool learn = false;
    bool json = false;
    int threads = 0;
};

ProfileRun runProfile(const TrialSubject& subject, const core::Profile& profile,
                      const std::vector<core::TrialSeeds>& seeds, const TestOpts& o) {
    ProfileRun run;
    run.name = profile.name;
    run.results.resize(seeds.size());
    if (o.learn) {
        // Each profile learns from the file's strengths, so the profiles stay comparable.
        core::RuleSet rules = subject.rules;
        core::InterpreterOptions learning = subject.interpreter;
        learning.sampleStrengths = subject.explore;
        for (std::size_t t = 0; t < seeds.size(); ++t) {
            auto rec = core::runTrial(rules, subject.task, profile, seeds[t], learning);
            core::learnFromTrial(rules, rec, subject.credit);
            run.results[t] = rec.result;
        }
    } else {
        core::parallelFor(run.results.size(), o.threads,
                          [&](std::size_t t) { run.results[t] = subject.run(seeds[t], profile); });
    }
    for (const auto& r : run.results) run.sum.add(r);
    return run;
}

nlohmann::json perTrialJson(const ProfileRun& run, const std::vector<core::TrialSeeds>& seeds) {
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t t = 0; t < seeds.size(); ++t)
        per.push_back({{"trial", t},
                       {"layout_seed", seeds[t].layout},
                       {"outcome", core::outcomeName(run.results[t].outcome)},
                       {"steps", run.results[t].steps},
                       {"payoff", run.results[t].payoff}});
    return per;
}

nlohmann::json profileJson(const ProfileRun& run) {
    const core::Interval w = core::wilson(run.sum.successes, run.sum.trials);
    return {{"profile", run.name},
            {"trials", run.sum.trials},
            {"successes", run.sum.successes},
            {"success_rate", run.sum.successRate()},
            {"wilson95", {w.lo, w.hi}},
            {"collisions", run.sum.collisions},
            {"timeouts", run.sum.timeouts},
            {"mean_payoff", run.sum.meanPayoff},
            {"mean_steps", run.sum.meanSteps}};
}

// The 2x2 table of run against versus, trial by trial: first = run, second = versus.
core::PairedTable pairTable(const ProfileRun& run, const ProfileRun& versus) {
    core::PairedTable t;
    for (std::size_t i = 0; i < run.results.size(); ++i) {
        const bool a = run.results[i].outcome == core::Outcome::Success;
        const bool b = versus.results[i].outcome == core::Outcome::Success;
        (a && b ? t.both : a ? t.firstOnly : b ? t.secondOnly : t.neither) += 1;
    }
    return t;
}

nlohmann::json pairedJson(const ProfileRun& run, const ProfileRun& versus) {
    const core::PairedTable t = pairTable(run, versus);
    const core::Interval ci = core::newcombePaired(t);
    return {{"profile", run.name},
            {"versus", versus.name},
            {"trials", t.n()},
            {"difference", t.difference()},
            {"newcombe95", {ci.lo, ci.hi}},
            {"mcnemar_p", core::mcnemarExact(t.secondOnly, t.firstOnly)},
            {"discordant", {t.secondOnly, t.firstOnly}}};
}

nlohmann::json resultJson(const TrialSubject& subject, const std::vector<ProfileRun>& runs,
                          const std::vector<core::TrialSeeds>& seeds, const TestOpts& o) {
    const core::TrialSummary& sum = runs.front().sum;
    // The first profile's figures at the top, as before profiles could repeat.
    nlohmann::json j = {{subject.controller.empty() ? "rules" : "controller", subject.name},
                        {"profile", runs.front().name},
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
    for (const ProfileRun& run : runs) {
        nlohmann::json p = profileJson(run);
        if (runs.size() > 1) p["per_trial"] = perTrialJson(run, seeds);
        j["profiles"].push_back(p);
        if (&run != &runs.front()) j["paired"].push_back(pairedJson(run, runs.front()));
    }
    return j;
}

void printText(const TrialSubject& subject, const std::vector<ProfileRun>& runs,
               const TestOpts& o) {
    for (const ProfileRun& run : runs) {
        const core::TrialSummary& sum = run.sum;
        std::cout << std::fixed << std::setprecision(1) << subject.name << " on " << sum.trials
                  << " trials (" << run.name << " profile, seed " << o.seed << "):\n"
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
    std::cout << "paired against " << runs.front().name << " (the same " << runs.front().sum.trials
              << " layouts and random streams):\n";
    for (std::size_t i = 1; i < runs.size(); ++i) {
        const core::PairedTable t = pairTable(runs[i], runs.front());
        const core::Interval ci = core::newcombePaired(t);
        std::cout << std::setprecision(1) << "  " << runs[i].name << ": " << std::showpos
                  << 100 * t.difference() << " points" << std::noshowpos << ", 95 % interval "
                  << 100 * ci.lo << " to " << 100 * ci.hi << " (Newcombe), McNemar exact p "
                  << std::defaultfloat << std::setprecision(2)
                  << core::mcnemarExact(t.secondOnly, t.firstOnly) << std::fixed << "; "
                  << t.secondOnly << " trials succeed under " << runs.front().name << " only, "
                  << t.firstOnly << " under " << runs[i].name << " only\n";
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
        std::vector<core::TrialSeeds> seeds(o->trials);
        for (int t = 0; t < o->trials; ++t)
            seeds[t] = core::trialSeeds(o->seed, core::Stream::User, {std::uint64_t(t)});
        std::vector<ProfileRun> runs;
        for (const core::Profile& p : subject.profiles)
            runs.push_back(runProfile(subject, p, seeds, *o));
        if (o->json)
            std::cout << resultJson(subject, runs, seeds, *o).dump(2) << "\n";
        else
            printText(subject, runs, *o);
        return 0;
    };
}

}  // namespace samuel::app::cli
