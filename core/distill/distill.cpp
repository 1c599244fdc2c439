#include "core/distill/distill.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/learn/polish/polish.h"
#include "core/parallel.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

std::string describe(const DistillRound& r) {
    char buf[200];
    if (r.stage == "rollouts")
        std::snprintf(
            buf, sizeof buf, "round %d/%d: %s, %.1f %% success on its rollouts", r.round, r.rounds,
            r.rules ? (std::to_string(r.rules) + " rules").c_str() : "the policy", 100 * r.success);
    else if (r.stage == "polish")
        std::snprintf(buf, sizeof buf, "polish: best candidate %.1f %% on its training trials",
                      100 * r.success);
    else
        std::snprintf(buf, sizeof buf, "%s: %.1f %% success", r.stage.c_str(), 100 * r.success);
    std::string line = buf;
    if (r.stage != "polish") line += "; " + std::to_string(r.states) + " states";
    return line + (r.stage != "polish" ? ", " : "; ") + std::to_string(r.episodes) + " episodes";
}

namespace {

// Runs the driver and asks the teacher at every decision, keeping what the teacher says.
class Labeller : public Controller {
public:
    Labeller(Controller* driver, PolicyController& teacher, std::vector<LabelledState>& out)
        : driver_(driver), teacher_(teacher), out_(out) {}
    void beginEpisode(std::uint64_t seed) override {
        if (driver_) driver_->beginEpisode(seed);
    }
    void observe(const RawSensors& raw) override {
        teacher_.observe(raw);
        if (driver_) driver_->observe(raw);
    }
    Decision decide(const SensorState& s, const Action& previous) override {
        const Decision taught = teacher_.decide(s, previous);
        out_.push_back({s, taught.action, 1.0});
        return driver_ ? driver_->decide(s, previous) : taught;
    }

private:
    Controller* driver_;
    PolicyController& teacher_;
    std::vector<LabelledState>& out_;
};

struct Context {
    const MlpPolicy& policy;
    const Experiment& e;
    const std::vector<Profile>& profiles;
    const DistillSettings& s;
    int threads;
    const std::atomic<bool>* cancel;
    long long episodes = 0;
    bool stopped() const { return cancel && cancel->load(); }
};

struct Rollouts {
    std::vector<LabelledState> states;
    TrialSummary summary;
};

// `rules` (the policy when null) on n trials of the path {family, round, t}, labelled.
Rollouts rollOut(Context& c, const RuleSet* rules, std::uint64_t family, std::uint64_t round,
                 int n) {
    std::vector<std::vector<LabelledState>> perTrial(static_cast<std::size_t>(n));
    std::vector<EpisodeResult> results(perTrial.size());
    std::vector<std::uint8_t> ran(perTrial.size(), 0);  // a cancel skips the trials left
    parallelFor(perTrial.size(), c.threads, [&](std::size_t t) {
        if (c.stopped()) return;
        ran[t] = 1;
        PolicyController teacher(c.policy);
        std::optional<Interpreter> interpreter;
        if (rules) interpreter.emplace(*rules, c.e.ga.interpreter);
        Labeller l(rules ? &*interpreter : nullptr, teacher, perTrial[t]);
        const TrialSeeds seeds = trialSeeds(c.s.seed, Stream::Distill, {family, round, t});
        results[t] = runTrial(l, c.e.task, c.profiles[t % c.profiles.size()], seeds);
        if (results[t].outcome != Outcome::Collision) return;
        std::vector<LabelledState>& mine = perTrial[t];
        const std::size_t last = std::min(mine.size(), std::size_t(std::max(0, c.s.crashSteps)));
        for (std::size_t k = mine.size() - last; k < mine.size(); ++k)
            mine[k].weight = c.s.crashWeight;
    });
    Rollouts out;
    for (std::size_t t = 0; t < perTrial.size(); ++t) {
        if (!ran[t]) continue;
        out.summary.add(results[t]);
        out.states.insert(out.states.end(), perTrial[t].begin(), perTrial[t].end());
        ++c.episodes;
    }
    return out;
}

RuleSet fit(const Context& c, const std::vector<LabelledState>& states) {
    return rulesOf(growRules(states, c.s.tree));
}

struct Candidate {
    int round = 0;
    RuleSet rules;
    double rolloutSuccess = -1;  // -1: never rolled out
};

// The finalists on the common validation layouts; the best (ties: the later round).
std::pair<Candidate, double> chooseFinalist(Context& c, std::vector<Candidate> candidates) {
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
        return a.rolloutSuccess > b.rolloutSuccess;
    });
    // The last round's set has the most states behind it and was never rolled out: always in.
    std::vector<Candidate> finalists{candidates.back()};
    for (std::size_t k = 0; k + 1 < candidates.size() && int(finalists.size()) < c.s.finalists; ++k)
        finalists.push_back(candidates[k]);
    std::pair<Candidate, double> best{finalists.front(), -1.0};
    for (const Candidate& f : finalists) {
        if (c.stopped()) break;
        const double v = rollOut(c, &f.rules, 1, 0, c.s.validationTrials).summary.successRate();
        if (v > best.second || (v == best.second && f.round > best.first.round)) best = {f, v};
    }
    return best;
}

// Polish's text back as rules, under the chosen set's name and origin.
RuleSet parsedRules(const std::string& text, const RuleSet& before) {
    ParseResult p = parseRuleSet(text);
    if (!p.ok()) throw std::logic_error("polish wrote text that does not parse");
    p.ruleSet.name = before.name;
    p.ruleSet.origin = before.origin;
    return p.ruleSet;
}

long long fixedCost(const DistillSettings& s) {
    return static_cast<long long>(s.rounds) * s.roundTrials +
           static_cast<long long>(s.finalists + 1) * s.validationTrials;
}

void check(const DistillSettings& s, std::size_t profiles) {
    if (profiles == 0) throw std::invalid_argument("no training profile");
    if (s.tree.rules < 2) throw std::invalid_argument("the rule budget must be at least 2");
    if (s.rounds < 1 || s.roundTrials < 1 || s.validationTrials < 1 || s.finalists < 1)
        throw std::invalid_argument("rounds, trials and finalists must be positive");
    if (s.episodes < fixedCost(s))
        throw std::invalid_argument(std::to_string(s.episodes) +
                                    " episodes do not pay for the rounds and the validation (" +
                                    std::to_string(fixedCost(s)) + " needed)");
}

// Polish with what the budget has left; the text unchanged when it does not win.
std::string polishChosen(Context& c, const std::string& text, DistillResult& out,
                         const std::function<void(const DistillRound&)>& progress) {
    PolishSettings p;
    p.finalTrials = c.s.validationTrials;
    p.validationTrials = c.s.validationTrials;
    p.checkpoints = 4;
    p.seed = deriveSeed(c.s.seed, Stream::Distill, {2});
    p.episodes = c.s.episodes - fixedCost(c.s) - 2LL * p.finalTrials;
    if (!c.s.polish || p.episodes < 2LL * p.checkpoints * p.validationTrials) return text;
    Experiment e = c.e;
    e.trainingProfile = e.testProfile = c.profiles.front();
    auto report = [&](const PolishProgress& pp) {
        if (progress) progress({0, 0, 0, pp.best, 0, c.episodes + pp.episodes, "polish"});
    };
    out.polishRan = true;
    const PolishResult r = polishRuleText(text, e, p, c.threads, c.cancel, report);
    c.episodes += r.episodes + 2LL * p.finalTrials;
    out.polished = r.improved;
    return r.text;
}

}  // namespace

DistillResult distillPolicy(const MlpPolicy& policy, const Experiment& e,
                            const std::vector<Profile>& profiles, const DistillSettings& settings,
                            int threads, const std::atomic<bool>* cancel,
                            const std::function<void(const DistillRound&)>& progress) {
    check(settings, profiles.size());
    Context c{policy, e, profiles, settings, threads, cancel};
    DistillResult out;
    std::vector<LabelledState> states;
    std::vector<Candidate> candidates;
    for (int round = 1; round <= settings.rounds && !c.stopped(); ++round) {
        const RuleSet* driver = candidates.empty() ? nullptr : &candidates.back().rules;
        Rollouts r = rollOut(c, driver, 0, std::uint64_t(round), settings.roundTrials);
        if (c.stopped()) break;
        if (driver) candidates.back().rolloutSuccess = r.summary.successRate();
        states.insert(states.end(), r.states.begin(), r.states.end());
        out.rounds.push_back({round, settings.rounds, driver ? int(driver->rules.size()) : 0,
                              r.summary.successRate(), states.size(), c.episodes, "rollouts"});
        if (progress) progress(out.rounds.back());
        candidates.push_back({round, fit(c, states), -1});
    }
    if (candidates.empty()) throw std::runtime_error("cancelled before the first round ended");
    auto [chosen, validation] = chooseFinalist(c, candidates);
    out.chosenRound = chosen.round;
    out.validation = c.stopped() ? -1 : validation;  // a cancel cut the comparison short
    if (progress) progress({0, 0, 0, validation, states.size(), c.episodes, "validation"});
    RuleSet rs = chosen.rules;
    rs.name = "distilled-" + policy.name;
    rs.origin = "distilled from " + policy.name;
    if (!c.stopped()) rs = parsedRules(polishChosen(c, printRuleSet(rs), out, progress), rs);
    out.polishedValidation = out.validation;
    // The final set on the validation layouts: its figure and the states its comments count
    // (when cancelled, the states gathered so far).
    if (!c.stopped()) {
        Rollouts final = rollOut(c, &rs, 1, 0, settings.validationTrials);
        if (!c.stopped()) {
            out.polishedValidation = final.summary.successRate();
            states = std::move(final.states);
        }
    }
    out.episodes = c.episodes;
    out.cancelled = c.stopped();
    if (progress)
        progress({0, 0, 0, out.polishedValidation, states.size(), c.episodes, "annotation"});
    out.text = annotateRules(rs, states, distillHeader(policy, profiles, settings, out));
    out.rules = rs;
    return out;
}

}  // namespace samuel::core
