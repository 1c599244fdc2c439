#pragma once
/// Settings of the reference learner (issue #12), the `reference` object of an experiment.

namespace samuel::core {

/// What the reference network sees.
enum class PolicyInputs {
    Virtual,  ///< the 12 virtual sensors of spec §3, exactly what rules condition on
    Ring,     ///< the 16 sonar and 16 IR readings, range and bearing (34 inputs)
};

/// Which learner an experiment runs.
enum class LearnerKind {
    Samuel,    ///< the rule-set GA of spec §6 (the default)
    CmaesMlp,  ///< the reference: CMA-ES over an MLP policy
};

/// CMA-ES over an MLP policy on the experiment's task, trials and protocol.
struct ReferenceSettings {
    PolicyInputs inputs = PolicyInputs::Virtual;
    int hidden = 16;                ///< hidden tanh units
    int population = 0;             ///< CMA-ES λ; 0: its default 4 + ⌊3 ln n⌋
    double sigma0 = 0.5;            ///< initial step size
    int trialsPerEvaluation = 300;  ///< training trials per candidate
    int redrawEvery = 20;           ///< generations that share one set of training layouts
    int generations = 500;          ///< after generation 0
    int episodes =
        0;  ///< training-episode budget: stop at the last generation it pays for (0: none)
    bool operator==(const ReferenceSettings&) const = default;
};

}  // namespace samuel::core
