#pragma once
/// What `samuel test` and `samuel replay` run (a rule set or a hand-coded baseline) and where
/// (task, interpreter settings and profile, from the defaults or an experiment).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/ga/interpreter.h"
#include "core/learn/measure/trials.h"
#include "core/reference/mlp_policy.h"
#include "core/sim/profile.h"
#include "core/sim/task.h"

namespace samuel::app::cli {

/// The options both commands share.
struct TrialSubjectOptions {
    std::string rules;
    std::string controller;
    std::string policy;
    std::string experiment;
    std::vector<std::string> profiles;  ///< each --profile given, in order
    bool manyProfiles = false;          ///< whether --profile may repeat
};

/// Registers --rules, --policy, --controller, --experiment and --profile on cmd; with
/// manyProfiles, --profile may be given more than once (samuel test's paired measurement).
void addTrialSubjectOptions(CLI::App* cmd, TrialSubjectOptions& o, bool manyProfiles = false);

/// The resolved subject and setting.
struct TrialSubject {
    core::RuleSet rules;                    ///< empty when a baseline or a policy runs
    std::optional<core::MlpPolicy> policy;  ///< a reference learner's policy, when given
    std::string controller;                 ///< the baseline's name, empty when rules run
    std::string name;                       ///< the rule file or the baseline, for output
    core::Task task;
    core::InterpreterOptions interpreter;
    core::CreditOptions credit;           ///< the experiment's profit sharing (samuel test --learn)
    double explore = 0;                   ///< the experiment's Thompson sampling while learning
    core::Profile profile;                ///< the first of profiles
    std::vector<core::Profile> profiles;  ///< every profile asked for, at least one

    /// Runs one trial of the subject (strengths frozen) and records it into trace if given.
    core::EpisodeResult run(const core::TrialSeeds& seeds, core::Trace* trace = nullptr) const;
    /// The same under another profile.
    core::EpisodeResult run(const core::TrialSeeds& seeds, const core::Profile& under,
                            core::Trace* trace = nullptr) const;
};

/// Checks that exactly one of --rules and --controller names something that exists, then
/// loads the rules, the experiment's task and interpreter settings, and the profile (the
/// experiment's test profile unless --profile was given; "paper" without either). Throws with a
/// clear message.
TrialSubject resolveTrialSubject(const TrialSubjectOptions& o);

}  // namespace samuel::app::cli
