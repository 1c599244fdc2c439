// What samuel test and replay run: a rule set, a baseline controller or a policy.
#include "app/cli/trial_subject.h"

#include <stdexcept>

#include "core/learn/run/experiment.h"
#include "core/rules/rule_text.h"
#include "core/sim/baselines.h"

namespace samuel::app::cli {

void addTrialSubjectOptions(CLI::App* cmd, TrialSubjectOptions& o, bool manyProfiles) {
    auto* rules = cmd->add_option("--rules", o.rules, "Rule file");
    auto* controller =
        cmd->add_option("--controller", o.controller,
                        "A hand-coded baseline instead of rules: " + core::baselineNameList())
            ->excludes(rules);
    cmd->add_option("--policy", o.policy,
                    "A reference learner's policy (*.policy.json) instead of rules")
        ->excludes(rules)
        ->excludes(controller);
    cmd->add_option("--experiment", o.experiment,
                    "Take the task, the interpreter settings and (without --profile) the test "
                    "profile from this experiment");
    o.manyProfiles = manyProfiles;
    auto* profile =
        cmd->add_option("--profile", o.profiles,
                        manyProfiles ? "Profile name or JSON file; give it again to measure "
                                       "every profile on the same trials, paired"
                                     : "Profile name or JSON file");
    profile->allow_extra_args(false);  // one value per --profile
}

TrialSubject resolveTrialSubject(const TrialSubjectOptions& o) {
    const std::string names = core::baselineNameList();
    if (int(!o.rules.empty()) + int(!o.controller.empty()) + int(!o.policy.empty()) != 1)
        throw std::runtime_error("give --rules FILE, --policy FILE or --controller NAME (" + names +
                                 ")");
    if (!o.controller.empty() && !core::makeBaseline(o.controller))
        throw std::runtime_error("unknown controller '" + o.controller + "'; known: " + names);
    TrialSubject s;
    if (!o.manyProfiles && o.profiles.size() > 1)
        throw std::runtime_error("give --profile once here");
    std::vector<std::string> profileNames = o.profiles;
    if (profileNames.empty()) profileNames.push_back("paper");
    if (!o.experiment.empty()) {
        const core::Experiment e = core::loadExperiment(o.experiment);
        s.task = e.task;
        s.interpreter = e.ga.interpreter;
        s.credit = e.ga.credit;
        s.explore = e.ga.explore;
        if (o.profiles.empty()) profileNames = {e.testProfileName};
    }
    if (!o.rules.empty()) s.rules = core::loadRuleSet(o.rules);
    if (!o.policy.empty()) s.policy = core::loadPolicy(o.policy);
    s.controller = o.controller;
    s.name = !o.rules.empty() ? o.rules : !o.policy.empty() ? o.policy : o.controller;
    for (const std::string& name : profileNames) s.profiles.push_back(core::loadProfile(name));
    s.profile = s.profiles.front();
    return s;
}

core::EpisodeResult TrialSubject::run(const core::TrialSeeds& seeds, core::Trace* trace) const {
    return run(seeds, profile, trace);
}

core::EpisodeResult TrialSubject::run(const core::TrialSeeds& seeds, const core::Profile& under,
                                      core::Trace* trace) const {
    std::unique_ptr<core::Controller> c;
    if (policy)
        c = std::make_unique<core::PolicyController>(*policy);
    else if (controller.empty())
        c = std::make_unique<core::Interpreter>(rules, interpreter);
    else
        c = core::makeBaseline(controller);
    return core::runTrial(*c, task, under, seeds, trace);
}

}  // namespace samuel::app::cli
