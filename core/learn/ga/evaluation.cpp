// Evaluation: folding a rule set's trials into its member (fitness, profit sharing, rule
// counters, activity, and the evidence the operators read).
#include "core/learn/ga/population.h"

namespace samuel::core {

namespace {
constexpr std::size_t kEvidencePerRule = 6;

// Samples the readings at which each rule fired in one trial: the first few, then random
// replacements that grow rarer as the rule keeps firing.
void sampleEvidence(EvaluationLog& log, const TrialRecord& tr, Rng& rng) {
    std::vector<int> seen(log.rules.size(), 0);
    for (const Firing& f : tr.firings) {
        if (f.rule < 0) continue;
        auto& ev = log.rules[f.rule];
        const int k = ++seen[f.rule];
        Evidence e{f.sensors, tr.result.payoff, f.partial};
        if (ev.size() < kEvidencePerRule)
            ev.push_back(e);
        else if (rng.below(static_cast<std::uint64_t>(k)) < kEvidencePerRule / 2)
            ev[rng.below(ev.size())] = e;
    }
}

// SAMUEL-97's activity level: how recently the rule fired. It decays every evaluation and is
// pushed toward 1 when the rule was active at all, so a rarely needed but used rule (an
// emergency pivot) stays alive while a never-used one fades below the threshold.
void updateActivity(RuleSet& rs, const std::vector<int>& activeCount, const GaSettings& ga) {
    for (std::size_t r = 0; r < rs.rules.size(); ++r) {
        double& act = rs.rules[r].activity;
        act *= ga.activityDecay;
        if (activeCount[r] > 0) act += ga.activityUpdate * (1 - act);
    }
}
}  // namespace

void absorbTrials(Member& m, const std::vector<TrialRecord>& trials, const GaSettings& ga,
                  bool learn, Rng& rng) {
    RuleSet& rs = m.rules;
    const std::size_t n = rs.rules.size();
    m.trials = static_cast<int>(trials.size());
    m.successes = 0;
    m.log = EvaluationLog{};
    m.log.rules.assign(n, {});
    m.log.activePayoff.assign(n, 0.0);
    m.log.activeTrials.assign(n, 0);
    double sum = 0;
    std::vector<int> activeCount(n, 0);
    int best = -1;
    CreditOptions credit = ga.credit;
    credit.learn = learn && ga.credit.learn;
    for (std::size_t t = 0; t < trials.size(); ++t) {
        const TrialRecord& tr = trials[t];
        sum += tr.result.payoff;
        m.successes += tr.result.outcome == Outcome::Success;
        m.log.payoffs.push_back(tr.result.payoff);
        if (best < 0 || tr.result.payoff > trials[best].result.payoff) best = static_cast<int>(t);
        learnFromTrial(rs, tr, credit);
        for (std::size_t r = 0; r < n; ++r) {
            if (!tr.active[r]) continue;
            ++activeCount[r];
            m.log.activePayoff[r] += tr.result.payoff;
            ++m.log.activeTrials[r];
        }
        sampleEvidence(m.log, tr, rng);
    }
    m.fitness = trials.empty() ? 0 : sum / trials.size();
    // An elite carried over keeps the trials it was judged on before (elite_memory).
    if (m.pastTrials > 0 && !trials.empty())
        m.fitness = (m.pastPayoff + sum) / double(m.pastTrials + trials.size());
    if (best >= 0)
        for (const Firing& f : trials[best].firings)
            if (f.rule >= 0 && (m.log.bestSequence.empty() || m.log.bestSequence.back() != f.rule))
                m.log.bestSequence.push_back(f.rule);
    if (!trials.empty() && learn) updateActivity(rs, activeCount, ga);
}

}  // namespace samuel::core
