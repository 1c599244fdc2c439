#include "cli/trial_subject.h"

#include <stdexcept>

#include "learn/experiment.h"
#include "rules/rule_text.h"
#include "sim/baselines.h"

namespace samuel::app::cli {

void addTrialSubjectOptions(CLI::App* cmd, TrialSubjectOptions& o) {
    auto* rules = cmd->add_option("--rules", o.rules, "Rule file");
    cmd->add_option("--controller", o.controller,
                    "A hand-coded baseline instead of rules: " + core::baselineNameList())
        ->excludes(rules);
    cmd->add_option("--experiment", o.experiment,
                    "Take the task, the interpreter settings and (without --profile) the test "
                    "profile from this experiment");
    o.profileOption = cmd->add_option("--profile", o.profile, "Profile name or JSON file");
}

TrialSubject resolveTrialSubject(const TrialSubjectOptions& o) {
    const std::string names = core::baselineNameList();
    if (o.rules.empty() == o.controller.empty())
        throw std::runtime_error("give --rules FILE or --controller NAME (" + names + ")");
    if (!o.controller.empty() && !core::makeBaseline(o.controller))
        throw std::runtime_error("unknown controller '" + o.controller + "'; known: " + names);
    TrialSubject s;
    std::string profileName = o.profile;
    if (!o.experiment.empty()) {
        const core::Experiment e = core::loadExperiment(o.experiment);
        s.task = e.task;
        s.interpreter = e.ga.interpreter;
        if (o.profileOption && o.profileOption->count() == 0) profileName = e.testProfileName;
    }
    if (!o.rules.empty()) s.rules = core::loadRuleSet(o.rules);
    s.controller = o.controller;
    s.name = o.rules.empty() ? o.controller : o.rules;
    s.profile = core::loadProfile(profileName);
    return s;
}

core::EpisodeResult TrialSubject::run(const core::TrialSeeds& seeds, core::Trace* trace) const {
    std::unique_ptr<core::Controller> c;
    if (controller.empty())
        c = std::make_unique<core::Interpreter>(rules, interpreter);
    else
        c = core::makeBaseline(controller);
    return core::runTrial(*c, task, profile, seeds, trace);
}

}  // namespace samuel::app::cli
