// The learner: one generation as evaluation, record, Figure-2 point and breeding.
#include "core/learn/learner.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

#include "core/parallel.h"
#include "core/rules/rule_text.h"
#include "core/sim/baselines.h"

namespace samuel::core {

namespace {
// The phase number of the screening trials (ga.screen_trials) in the training stream.
constexpr std::uint64_t kScreenPhase = 9;
}  // namespace

Learner::Learner(Experiment experiment, std::vector<RuleSet> seeds, int threads)
    : experiment_(std::move(experiment)), threads_(threads) {
    if (seeds.empty())
        for (const auto& f : experiment_.seedFiles) seeds.push_back(loadRuleSet(f));
    if (seeds.empty()) throw std::runtime_error("an experiment needs at least one seed rule set");
    for (auto& s : seeds)
        if (s.name.empty()) s.name = "seed";
    Rng rng(deriveSeed(experiment_.masterSeed, Stream::Initial));
    population_ =
        initialPopulation(seeds, experiment_.ga, defaultAttributes(), rng, experiment_.seedWeights);
    assignRuleIds();
}

void Learner::assignRuleIds() {
    for (Member& m : population_)
        for (Rule& r : m.rules.rules)
            if (r.id == 0) r.id = nextRuleId_++;
}

TrialSeeds Learner::trainingSeeds(std::uint64_t phase, int member, std::size_t trial) const {
    // With common layouts every rule set of a generation meets the same rooms, so
    // selection compares rule sets rather than luck of the draw.
    return trialSeeds(
        experiment_.masterSeed, Stream::TrainLayout,
        {std::uint64_t(generation_), phase,
         std::uint64_t(experiment_.ga.commonLayouts ? 0 : member), std::uint64_t(trial)});
}

bool Learner::evaluate(int phase, bool learn, bool record, const std::atomic<bool>* cancel) {
    const int n = static_cast<int>(population_.size());
    const int trials = experiment_.ga.trialsPerEvaluation;
    InterpreterOptions opts = experiment_.ga.interpreter;
    opts.recordFirings = record;
    std::vector<TrialRecord> records(static_cast<std::size_t>(n) * trials);
    std::atomic<bool> cancelled{false};
    // One parallel loop over (rule set, trial) pairs. Strengths are read-only during the
    // loop; profit sharing is applied afterwards in trial order, so threads never matter.
    parallelFor(records.size(), threads_, [&](std::size_t k) {
        if (cancel && cancel->load()) {
            cancelled = true;
            return;
        }
        const auto i = k / trials, t = k % trials;
        const TrialSeeds seeds = trainingSeeds(std::uint64_t(phase), int(i), t);
        records[k] = runTrial(population_[i].rules, experiment_.task, experiment_.trainingProfile,
                              seeds, opts);
    });
    if (cancelled) return false;
    episodes_ += static_cast<long long>(records.size());
    // Credit is each member's own affair (its own stream), so members absorb in parallel.
    parallelFor(population_.size(), threads_, [&](std::size_t i) {
        Rng rng(
            deriveSeed(experiment_.masterSeed, Stream::Breeding,
                       {std::uint64_t(generation_), std::uint64_t(phase), std::uint64_t(i), 7}));
        std::vector<TrialRecord> mine(std::make_move_iterator(records.begin() + i * trials),
                                      std::make_move_iterator(records.begin() + (i + 1) * trials));
        // Evidence is only replaced by a recording phase; fitness always.
        EvaluationLog kept = population_[i].log;
        absorbTrials(population_[i], mine, experiment_.ga, learn, rng);
        if (!record) population_[i].log = std::move(kept);
    });
    return true;
}

bool Learner::screenChildren(const std::atomic<bool>* cancel) {
    const int n = static_cast<int>(population_.size());
    const int trials = experiment_.ga.screenTrials;
    if (trials <= 0 || generation_ == 0) return true;
    // Each changed child and its primary parent on the same screening layouts (their own
    // stream, apart from the fitness trials that selection will use).
    std::vector<int> members;
    for (int i = 0; i < n; ++i) {
        const Breeding& b = population_[i].breeding;
        if (!b.parent.empty() && b.parent != population_[i].rules.name) members.push_back(i);
    }
    const auto pairTrials = 2 * static_cast<std::size_t>(trials);
    std::vector<double> payoff(members.size() * pairTrials);
    std::atomic<bool> cancelled{false};
    parallelFor(payoff.size(), threads_, [&](std::size_t k) {
        if (cancel && cancel->load()) {
            cancelled = true;
            return;
        }
        const int i = members[k / pairTrials];
        const bool parent = (k / trials) % 2 == 1;
        const auto t = k % trials;
        const TrialSeeds seeds = trainingSeeds(kScreenPhase, i, t);
        const RuleSet& rs = parent ? population_[i].breeding.parentRules : population_[i].rules;
        payoff[k] = runTrial(rs, experiment_.task, experiment_.trainingProfile, seeds,
                             experiment_.ga.interpreter)
                        .result.payoff;
    });
    if (cancelled) return false;
    episodes_ += static_cast<long long>(payoff.size());
    for (std::size_t m = 0; m < members.size(); ++m) {
        double child = 0, parent = 0;
        for (int t = 0; t < trials; ++t) {
            child += payoff[(2 * m) * trials + t];
            parent += payoff[(2 * m + 1) * trials + t];
        }
        if (child >= parent) continue;
        // Worse than its parent on the same layouts: the child becomes its parent again.
        Member& c = population_[members[m]];
        const std::string name = c.rules.name;
        c.rules = c.breeding.parentRules;
        c.rules.name = name;
        c.rules.origin = "screened back to " + c.breeding.parent;
        c.breeding.mate.clear();
        c.breeding.ops = {"screened"};
        c.breeding.deleted = 0;
        c.log = EvaluationLog{};
    }
    return true;
}

bool Learner::evaluateParents(int phase, const std::atomic<bool>* cancel) {
    const int n = static_cast<int>(population_.size());
    const int trials = experiment_.ga.trialsPerEvaluation;
    const bool common = experiment_.ga.commonLayouts;
    // Which members need their own parent run: with common layouts one per distinct parent.
    std::vector<int> job(n, -1);  // member i's parent run: an index into jobs
    std::vector<int> jobs;
    for (int i = 0; i < n; ++i) {
        const Breeding& b = population_[i].breeding;
        population_[i].paired = {};
        if (b.parent.empty() || b.parent == population_[i].rules.name) continue;
        for (std::size_t j = 0; j < jobs.size() && common; ++j)
            if (population_[jobs[j]].breeding.parent == b.parent) job[i] = int(j);
        if (job[i] < 0) {
            job[i] = int(jobs.size());
            jobs.push_back(i);
        }
    }
    std::vector<EpisodeResult> results(jobs.size() * trials);
    std::atomic<bool> cancelled{false};
    parallelFor(results.size(), threads_, [&](std::size_t k) {
        if (cancel && cancel->load()) {
            cancelled = true;
            return;
        }
        const int i = jobs[k / trials];
        const auto t = k % trials;
        const TrialSeeds seeds = trainingSeeds(std::uint64_t(phase), i, t);
        results[k] = runTrial(population_[i].breeding.parentRules, experiment_.task,
                              experiment_.trainingProfile, seeds, experiment_.ga.interpreter)
                         .result;
    });
    if (cancelled) return false;
    episodes_ += static_cast<long long>(results.size());
    for (int i = 0; i < n; ++i) {
        if (job[i] < 0) continue;
        PairedScore& p = population_[i].paired;
        p.measured = true;
        double sum = 0;  // summed as absorbTrials sums, so an unchanged child gains exactly 0
        for (int t = 0; t < trials; ++t) {
            const EpisodeResult& r = results[std::size_t(job[i]) * trials + t];
            sum += r.payoff;
            p.successes += r.outcome == Outcome::Success;
        }
        p.payoff = trials ? sum / trials : 0;
    }
    return true;
}

TrialSummary Learner::test(const RuleSet& rs, Stream stream, int n,
                           const std::atomic<bool>* cancel) const {
    return testOnTrials(experiment_, rs, stream, n, threads_, cancel);
}

void Learner::planIntervention(Intervention iv) {
    if (iv.generation < generation_ ||
        (iv.generation == generation_ && intervenedFor_ == generation_))
        throw std::invalid_argument("generation " + std::to_string(iv.generation) +
                                    " has begun; an intervention applies to a later one");
    // Stable by generation: interventions of one generation apply in the order made.
    auto at =
        std::upper_bound(interventions_.begin(), interventions_.end(), iv.generation,
                         [](int g, const Intervention& other) { return g < other.generation; });
    interventions_.insert(at, std::move(iv));
}

void Learner::applyDueInterventions() {
    if (intervenedFor_ == generation_) return;
    // Before anything of this generation runs, so a replay applies them at the same point.
    bool applied = false;
    for (const Intervention& iv : interventions_)
        if (iv.generation == generation_) applyIntervention(population_, iv), applied = true;
    intervenedFor_ = generation_;
    if (applied) assignRuleIds();
}

bool Learner::evaluateGeneration(const std::atomic<bool>* cancel) {
    if (!screenChildren(cancel)) return false;
    if (experiment_.ga.generationMode == GenerationMode::FourPhase) {
        // SAMUEL-97: gather experience, re-evaluate, cluster, then fitness with strengths frozen.
        if (!evaluate(0, true, false, cancel) || !evaluate(1, true, false, cancel) ||
            !evaluate(2, true, true, cancel))
            return false;
        std::vector<EvaluationLog> logs;
        for (auto& m : population_) logs.push_back(m.log);
        if (!evaluate(3, false, false, cancel)) return false;
        for (std::size_t i = 0; i < population_.size(); ++i) population_[i].log = logs[i];
        return !experiment_.ga.pairedParents || evaluateParents(3, cancel);
    }
    return evaluate(0, true, true, cancel) &&
           (!experiment_.ga.pairedParents || evaluateParents(0, cancel));
}

GenerationRecord Learner::summarize(std::vector<int>& order) {
    GenerationRecord rec;
    rec.generation = generation_;
    std::vector<double> fitness;
    std::vector<int> sizes;
    for (const Member& m : population_) {
        fitness.push_back(m.fitness);
        sizes.push_back(static_cast<int>(m.rules.rules.size()));
    }
    order.resize(population_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return fitness[a] > fitness[b]; });
    rec.bestFitness = fitness[order.front()];
    rec.worstFitness = fitness[order.back()];
    rec.meanFitness = std::accumulate(fitness.begin(), fitness.end(), 0.0) / fitness.size();
    rec.meanRules = std::accumulate(sizes.begin(), sizes.end(), 0.0) / sizes.size();
    rec.minRules = *std::min_element(sizes.begin(), sizes.end());
    rec.maxRules = *std::max_element(sizes.begin(), sizes.end());
    rec.bestSuccesses = population_[order.front()].successes;
    summaries_.clear();
    for (int i : order) {
        const Member& m = population_[i];
        double age = 0;
        for (const Rule& r : m.rules.rules) age += generation_ - r.born;
        if (!m.rules.rules.empty()) age /= double(m.rules.rules.size());
        summaries_.push_back({m.rules.name, m.rules.origin, m.born, age, m.fitness, m.successes,
                              m.trials, static_cast<int>(m.rules.rules.size()), m.rules});
    }
    return rec;
}

bool Learner::measurePoint(GenerationRecord& rec, const std::vector<int>& order,
                           const std::atomic<bool>* cancel) {
    if (generation_ % experiment_.protocol.every != 0 && generation_ != experiment_.ga.generations)
        return true;
    std::vector<const RuleSet*> candidates;
    candidates.reserve(order.size());
    for (int i : order) candidates.push_back(&population_[i].rules);
    const auto point = measureFigure2(experiment_, candidates, threads_, cancel);
    if (!point) return false;
    const RuleSet& tested = *candidates[point->candidate];
    rec.checkpoint = true;
    rec.test50BestSuccesses = point->screenSuccesses;
    rec.test200SuccessRate = point->final.successRate();
    rec.testedRuleSet = tested.name;
    if (rec.test200SuccessRate > champion_.successRate) {
        champion_.rules = tested;
        champion_.generation = generation_;
        champion_.successRate = rec.test200SuccessRate;
    }
    return true;
}

std::optional<GenerationRecord> Learner::step(const std::atomic<bool>* cancel) {
    if (finished()) return std::nullopt;
    applyDueInterventions();
    // A cancelled generation leaves the learner as it was.
    const std::vector<Member> before = population_;
    const Ledger ledgerBefore = ledger_;
    const Champion championBefore = champion_;
    const std::vector<MemberSummary> summariesBefore = summaries_;
    const int idBefore = nextRuleId_;
    const long long episodesBefore = episodes_;
    auto abort = [&]() -> std::optional<GenerationRecord> {
        population_ = before;
        ledger_ = ledgerBefore;
        champion_ = championBefore;
        summaries_ = summariesBefore;
        nextRuleId_ = idBefore;
        episodes_ = episodesBefore;
        return std::nullopt;
    };
    if (!evaluateGeneration(cancel)) return abort();
    ledger_.observe(generation_, population_);
    std::vector<int> order;
    GenerationRecord rec = summarize(order);
    if (!measurePoint(rec, order, cancel)) return abort();
    if (generation_ < experiment_.ga.generations) {
        Rng rng(deriveSeed(experiment_.masterSeed, Stream::Breeding, {std::uint64_t(generation_)}));
        population_ = breed(population_, experiment_.ga, defaultAttributes(), generation_ + 1,
                            baseline_, rng);
        assignRuleIds();
    }
    rec.baseline = baseline_;
    rec.episodes = episodes_;
    curve_.push_back(rec);
    ++generation_;
    return rec;
}

}  // namespace samuel::core
