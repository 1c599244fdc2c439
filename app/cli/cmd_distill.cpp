// samuel distill: a policy's behaviour as an editable rule set (issue #38, core/distill).
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "core/distill/distill.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"
#include "core/sim/profile.h"

namespace samuel::app::cli {

namespace {
struct DistillOpts {
    std::string policy, out, experiment;
    std::vector<std::string> profiles;
    core::DistillSettings s;
    int threads = 0;
    bool json = false, noPolish = false;
};

nlohmann::json resultJson(const core::DistillResult& r, const DistillOpts& o) {
    nlohmann::json rounds = nlohmann::json::array();
    for (const core::DistillRound& d : r.rounds)
        rounds.push_back({{"round", d.round}, {"rules", d.rules}, {"success", d.success}});
    return {{"out", o.out},
            {"rules", r.rules.rules.size()},
            {"rounds", rounds},
            {"chosen_round", r.chosenRound},
            {"validation_trials", o.s.validationTrials},
            {"validation_success", r.validation},
            {"polish_ran", r.polishRan},
            {"polished", r.polished},
            {"final_success", r.polishedValidation},
            {"episodes", r.episodes},
            {"cancelled", r.cancelled}};
}

int runDistill(DistillOpts& o) {
    const std::string path = o.experiment.empty()
                                 ? core::resourcePath("experiments/paper.experiment.json").string()
                                 : o.experiment;
    const core::Experiment e = core::loadExperiment(path);
    std::vector<core::Profile> profiles;
    for (const std::string& p : o.profiles) profiles.push_back(core::loadProfile(p));
    if (profiles.empty()) profiles.push_back(e.trainingProfile);
    core::MlpPolicy policy = core::loadPolicy(o.policy);
    // The file names the policy for a reader; its own name is often the learner's ("g500-mean").
    std::string stem = std::filesystem::path(o.policy).filename().string();
    if (const auto dot = stem.find('.'); dot != std::string::npos && dot > 0) stem.resize(dot);
    policy.name = stem;
    o.s.polish = !o.noPolish;
    // Ctrl-C ends the current stage; the best set so far is written. A second one kills.
    std::atomic<bool>& stop = catchInterrupts();
    auto progress = [](const core::DistillRound& r) { std::cerr << core::describe(r) << "\n"; };
    const core::DistillResult r =
        core::distillPolicy(policy, e, profiles, o.s, o.threads, &stop, progress);
    releaseInterrupts();
    core::writeFileAtomic(o.out, r.text);
    if (o.json) {
        std::cout << resultJson(r, o).dump(2) << "\n";
        return 0;
    }
    std::cout << std::fixed << std::setprecision(1) << o.policy << ": " << r.rules.rules.size()
              << " rules from round " << r.chosenRound << ", ";
    if (r.validation < 0)
        std::cout << "not validated (cancelled)";
    else
        std::cout << 100 * r.validation << " % on " << o.s.validationTrials
                  << " validation layouts, "
                  << (!r.polishRan ? "not polished, "
                      : r.polished ? "polished to "
                                   : "polish did not win, kept ")
                  << 100 * r.polishedValidation << " %";
    std::cout << "; " << r.episodes << " episodes -> " << o.out << "\n";
    return 0;
}
}  // namespace

Action addDistill(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "distill", "Distil a policy (*.policy.json) into a rule set a person can read and edit");
    auto o = std::make_shared<DistillOpts>();
    cmd->add_option("--policy", o->policy, "Policy file to distil")->required();
    cmd->add_option("--out", o->out, "Where to write the rule set")->required();
    cmd->add_option("--rules", o->s.tree.rules, "At most this many rules")
        ->check(CLI::Range(2, 10000));
    cmd->add_option("--episodes", o->s.episodes,
                    "Every episode: rollouts, validation, polish, the comments' pass")
        ->check(CLI::Range(1LL, 1000000000LL));
    cmd->add_option("--profile", o->profiles,
                    "Training profile, name or JSON file; repeat for several (default: the "
                    "experiment's training profile)");
    cmd->add_option("--experiment", o->experiment,
                    "Task and interpreter from this experiment (default: paper's)");
    cmd->add_option("--seed", o->s.seed, "Seed of every layout and of the polish");
    cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
    cmd->add_option("--rounds", o->s.rounds, "Rounds of rollouts (the first rolls the policy out)")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--round-trials", o->s.roundTrials, "Rollouts per round")
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--validation", o->s.validationTrials, "Common layouts of the comparisons")
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--min-states", o->s.tree.minWeight, "The smallest leaf, in states");
    cmd->add_option("--speed-weight", o->s.tree.speedWeight,
                    "A speed error's cost against a turn error's (each over its range)");
    cmd->add_option("--crash-weight", o->s.crashWeight,
                    "Weight of the states just before a rollout's collision");
    cmd->add_option("--crash-steps", o->s.crashSteps, "How many decisions before it");
    cmd->add_flag("--joint", o->s.tree.joint, "Rules that set both actions, from one tree");
    cmd->add_flag("--no-polish", o->noPolish, "Do not polish the chosen rule set");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    return [o]() { return runDistill(*o); };
}

}  // namespace samuel::app::cli
