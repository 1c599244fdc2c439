// One generation as a function: evaluation, the ledger, the record, the Figure-2 point, breeding.
#include "core/learn/ga/generation.h"

#include <algorithm>
#include <numeric>

#include "core/learn/measure/protocol.h"
#include "core/learn/measure/trials.h"
#include "core/learn/polish/lamarck.h"
#include "core/parallel.h"

namespace samuel::core {

namespace {
// The screening trials' phase in the training stream, the salt of credit's evidence sampling.
constexpr std::uint64_t kScreenPhase = 9;
constexpr std::uint64_t kCreditDraw = 7;

// The steps of one generation, on a state of its own.
class Generation {
public:
    Generation(const Experiment& e, LearnerState& s, int threads)
        : e_(e), s_(s), threads_(threads) {}
    // The steps, in order; the evaluations return false when cancelled.
    bool evaluateGeneration(const std::atomic<bool>* cancel);
    // The record and the summaries of the evaluated generation; order: members best first.
    GenerationRecord summarize(std::vector<int>& order);
    // The Figure-2 point, when due, into rec (and the champion); false when cancelled.
    bool measurePoint(GenerationRecord& rec, const std::vector<int>& order,
                      const std::atomic<bool>* cancel);

private:
    bool evaluate(int phase, bool learn, bool record, const std::atomic<bool>* cancel);
    // The seeds of member i's trial t in a training phase (common layouts: one set for all).
    TrialSeeds trainingSeeds(std::uint64_t phase, int member, std::size_t trial) const;
    // ga.screen_trials: a changed child worse than its parent on paired screening trials
    // becomes its parent again, before the fitness evaluation.
    bool screenChildren(const std::atomic<bool>* cancel);
    // Runs each member's primary parent on the member's trials of `phase` (the instrument).
    bool evaluateParents(int phase, const std::atomic<bool>* cancel);
    // out[k] = fn(k) on the worker threads (and the job's processes); false when cancelled.
    template <class T, class Fn>
    bool cancellableFill(std::vector<T>& out, const std::atomic<bool>* cancel, Fn&& fn) {
        std::atomic<bool> cancelled{false};
        distributedFill(out, threads_, [&](std::size_t k) {
            if (cancel && cancel->load()) cancelled = true;
            return cancelled ? T{} : fn(k);
        });
        return !cancelled;
    }

    const Experiment& e_;
    LearnerState& s_;
    int threads_;
};

TrialSeeds Generation::trainingSeeds(std::uint64_t phase, int member, std::size_t trial) const {
    // With common layouts every rule set of a generation meets the same rooms, so
    // selection compares rule sets rather than luck of the draw.
    return trialSeeds(e_.masterSeed, Stream::TrainLayout,
                      {std::uint64_t(s_.generation), phase,
                       std::uint64_t(e_.ga.commonLayouts ? 0 : member), std::uint64_t(trial)});
}

bool Generation::evaluate(int phase, bool learn, bool record, const std::atomic<bool>* cancel) {
    const int n = static_cast<int>(s_.population.size());
    // four_phase's two experience phases may run longer than the fitness phase.
    const bool experience = e_.ga.generationMode == GenerationMode::FourPhase && phase < 2;
    const int trials = experience && e_.ga.experienceTrials > 0 ? e_.ga.experienceTrials
                                                                : e_.ga.trialsPerEvaluation;
    InterpreterOptions opts = e_.ga.interpreter;
    opts.recordFirings = record;
    if (learn) opts.sampleStrengths = e_.ga.explore;
    std::vector<TrialRecord> records(static_cast<std::size_t>(n) * trials);
    // One parallel loop over (rule set, trial) pairs. Strengths are read-only during the
    // loop; profit sharing is applied afterwards in trial order, so threads never matter.
    if (!cancellableFill(records, cancel, [&](std::size_t k) {
            const auto i = k / trials, t = k % trials;
            const TrialSeeds seeds = trainingSeeds(std::uint64_t(phase), int(i), t);
            return runTrial(s_.population[i].rules, e_.task, e_.trainingProfile, seeds, opts);
        }))
        return false;
    s_.episodes += static_cast<long long>(records.size());
    // Credit is each member's own affair (its own stream), so members absorb in parallel.
    parallelFor(s_.population.size(), threads_, [&](std::size_t i) {
        Rng rng(deriveSeed(
            e_.masterSeed, Stream::Breeding,
            {std::uint64_t(s_.generation), std::uint64_t(phase), std::uint64_t(i), kCreditDraw}));
        std::vector<TrialRecord> mine(std::make_move_iterator(records.begin() + i * trials),
                                      std::make_move_iterator(records.begin() + (i + 1) * trials));
        // Evidence is only replaced by a recording phase; fitness always.
        EvaluationLog kept = s_.population[i].log;
        absorbTrials(s_.population[i], mine, e_.ga, learn, rng);
        if (!record) s_.population[i].log = std::move(kept);
    });
    return true;
}

bool Generation::screenChildren(const std::atomic<bool>* cancel) {
    const int n = static_cast<int>(s_.population.size());
    const int trials = e_.ga.screenTrials;
    if (trials <= 0 || s_.generation == 0) return true;
    // Each changed child and its primary parent on the same screening layouts (their own
    // stream, apart from the fitness trials that selection will use).
    std::vector<int> members;
    for (int i = 0; i < n; ++i) {
        const Breeding& b = s_.population[i].breeding;
        if (!b.parent.empty() && b.parent != s_.population[i].rules.name) members.push_back(i);
    }
    const auto pairTrials = 2 * static_cast<std::size_t>(trials);
    std::vector<double> payoff(members.size() * pairTrials);
    if (!cancellableFill(payoff, cancel, [&](std::size_t k) {
            const int i = members[k / pairTrials];
            const bool parent = (k / trials) % 2 == 1;
            const auto t = k % trials;
            const TrialSeeds seeds = trainingSeeds(kScreenPhase, i, t);
            const RuleSet& rs =
                parent ? s_.population[i].breeding.parentRules : s_.population[i].rules;
            return runTrial(rs, e_.task, e_.trainingProfile, seeds, e_.ga.interpreter)
                .result.payoff;
        }))
        return false;
    s_.episodes += static_cast<long long>(payoff.size());
    for (std::size_t m = 0; m < members.size(); ++m) {
        double child = 0, parent = 0;
        for (int t = 0; t < trials; ++t) {
            child += payoff[(2 * m) * trials + t];
            parent += payoff[(2 * m + 1) * trials + t];
        }
        if (child >= parent) continue;
        // Worse than its parent on the same layouts: the child becomes its parent again.
        Member& c = s_.population[members[m]];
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

bool Generation::evaluateParents(int phase, const std::atomic<bool>* cancel) {
    const int n = static_cast<int>(s_.population.size());
    const int trials = e_.ga.trialsPerEvaluation;
    const bool common = e_.ga.commonLayouts;
    // Which members need their own parent run: with common layouts one per distinct parent.
    std::vector<int> job(n, -1);  // member i's parent run: an index into jobs
    std::vector<int> jobs;
    for (int i = 0; i < n; ++i) {
        const Breeding& b = s_.population[i].breeding;
        s_.population[i].paired = {};
        if (b.parent.empty() || b.parent == s_.population[i].rules.name) continue;
        for (std::size_t j = 0; j < jobs.size() && common; ++j)
            if (s_.population[jobs[j]].breeding.parent == b.parent) job[i] = int(j);
        if (job[i] < 0) {
            job[i] = int(jobs.size());
            jobs.push_back(i);
        }
    }
    std::vector<EpisodeResult> results(jobs.size() * trials);
    if (!cancellableFill(results, cancel, [&](std::size_t k) {
            const int i = jobs[k / trials];
            const auto t = k % trials;
            const TrialSeeds seeds = trainingSeeds(std::uint64_t(phase), i, t);
            return runTrial(s_.population[i].breeding.parentRules, e_.task, e_.trainingProfile,
                            seeds, e_.ga.interpreter)
                .result;
        }))
        return false;
    s_.episodes += static_cast<long long>(results.size());
    for (int i = 0; i < n; ++i) {
        if (job[i] < 0) continue;
        PairedScore& p = s_.population[i].paired;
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

bool Generation::evaluateGeneration(const std::atomic<bool>* cancel) {
    if (!screenChildren(cancel)) return false;
    if (e_.ga.generationMode == GenerationMode::FourPhase) {
        // SAMUEL-97: gather experience, re-evaluate, cluster, then fitness with strengths frozen.
        if (!evaluate(0, true, false, cancel) || !evaluate(1, true, false, cancel) ||
            !evaluate(2, true, true, cancel))
            return false;
        std::vector<EvaluationLog> logs;
        for (auto& m : s_.population) logs.push_back(m.log);
        if (!evaluate(3, false, false, cancel)) return false;
        for (std::size_t i = 0; i < s_.population.size(); ++i) s_.population[i].log = logs[i];
        return !e_.ga.pairedParents || evaluateParents(3, cancel);
    }
    return evaluate(0, true, true, cancel) && (!e_.ga.pairedParents || evaluateParents(0, cancel));
}

GenerationRecord Generation::summarize(std::vector<int>& order) {
    GenerationRecord rec;
    rec.generation = s_.generation;
    std::vector<double> fitness;
    std::vector<int> sizes;
    for (const Member& m : s_.population) {
        fitness.push_back(m.fitness);
        sizes.push_back(static_cast<int>(m.rules.rules.size()));
    }
    order.resize(s_.population.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return fitness[a] > fitness[b]; });
    rec.bestFitness = fitness[order.front()];
    rec.worstFitness = fitness[order.back()];
    rec.meanFitness = std::accumulate(fitness.begin(), fitness.end(), 0.0) / fitness.size();
    rec.meanRules = std::accumulate(sizes.begin(), sizes.end(), 0.0) / sizes.size();
    rec.minRules = *std::min_element(sizes.begin(), sizes.end());
    rec.maxRules = *std::max_element(sizes.begin(), sizes.end());
    rec.bestSuccesses = s_.population[order.front()].successes;
    s_.summaries.clear();
    for (int i : order) {
        const Member& m = s_.population[i];
        double age = 0;
        for (const Rule& r : m.rules.rules) age += s_.generation - r.born;
        if (!m.rules.rules.empty()) age /= double(m.rules.rules.size());
        s_.summaries.push_back({m.rules.name, m.rules.origin, m.born, age, m.fitness, m.successes,
                                m.trials, static_cast<int>(m.rules.rules.size()), m.rules});
    }
    return rec;
}

bool Generation::measurePoint(GenerationRecord& rec, const std::vector<int>& order,
                              const std::atomic<bool>* cancel) {
    if (s_.generation % e_.protocol.every != 0 && s_.generation != e_.ga.generations) return true;
    std::vector<const RuleSet*> candidates;
    candidates.reserve(order.size());
    // With the best kept, the race's champion is the point's one candidate.
    if (!s_.kept.empty())
        candidates.push_back(&s_.kept.front().rules);
    else
        for (int i : order) candidates.push_back(&s_.population[i].rules);
    const auto point = measureFigure2(e_, candidates, threads_, cancel);
    if (!point) return false;
    const RuleSet& tested = *candidates[point->candidate];
    rec.checkpoint = true;
    rec.test50BestSuccesses = point->screenSuccesses;
    rec.test200SuccessRate = point->final.successRate();
    rec.testedRuleSet = tested.name;
    if (!e_.transferProfileName.empty()) {
        // The same layouts and streams as the point, in the world the robot lives in.
        Experiment there = e_;
        there.testProfile = e_.transferProfile;
        rec.reality200SuccessRate = testOnTrials(there, tested, Stream::TestLayout200,
                                                 e_.protocol.finalTrials, threads_, cancel)
                                        .successRate();
        if (cancel && cancel->load()) return false;
    }
    // With the best kept the run's champion is the race's (the best point is a lucky one).
    const bool kept = !s_.kept.empty() && !sameController(tested, s_.champion.rules);
    if (kept || (s_.kept.empty() && rec.test200SuccessRate > s_.champion.successRate)) {
        s_.champion.rules = tested;
        s_.champion.generation = s_.generation;
        s_.champion.successRate = rec.test200SuccessRate;
    }
    return true;
}

}  // namespace

std::optional<Evolved> evolveGeneration(const Experiment& experiment, LearnerState state,
                                        int threads, const std::atomic<bool>* cancel) {
    Generation g(experiment, state, threads);
    if (!g.evaluateGeneration(cancel)) return std::nullopt;
    state.ledger.observe(state.generation, state.population);
    const auto kept = raceKept(experiment, state, threads, cancel);
    if (!kept) return std::nullopt;
    state.keptLine = kept->line;
    PolishStep polish;
    if (polishDue(experiment, state.generation)) {
        // After the ledger and the race, before the point and breeding.
        const auto step = polishFittest(experiment, state, threads, cancel);
        if (!step) return std::nullopt;
        polish = *step;
    }
    std::vector<int> order;
    GenerationRecord rec = g.summarize(order);
    rec.polished = polish.polished;
    rec.polishImproved = polish.improved;
    if (!g.measurePoint(rec, order, cancel)) return std::nullopt;
    if (state.generation < experiment.ga.generations) {
        Rng rng(
            deriveSeed(experiment.masterSeed, Stream::Breeding, {std::uint64_t(state.generation)}));
        state.population = breed(state.population, experiment.ga, defaultAttributes(),
                                 state.generation + 1, state.baseline, rng);
        reinjectKept(state.kept, state.population, experiment.ga.elitism);
        assignRuleIds(state);
    }
    rec.baseline = state.baseline;
    rec.episodes = state.episodes;
    ++state.generation;
    return Evolved{std::move(state), std::move(rec)};
}

}  // namespace samuel::core
