// Polish: pagmo2's CMA-ES (or xNES) over a rule set's numbers on common layouts (spec §6a).
#include "core/learn/polish/polish.h"

#include <cctype>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>

#include "core/learn/ga/es_mean.h"
#include "core/learn/polish/polish_genes.h"
#include "core/parallel.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

namespace {

constexpr Stream kPolishStream = Stream::Polish;
// Paths under it: training layouts {kTrain, iteration, trial}, comparison {kFresh, trial}.
constexpr std::uint64_t kTrain = 0, kFresh = 1, kAlgorithmSeed = 2, kValidate = 3;
// Every gene's bound width in grid steps (see NumbersProblem::get_bounds).
constexpr double kBoundWidth = 100;

// Thrown out of a fitness call to abandon an iteration; pagmo passes it through evolve.
struct Cancelled {};

struct Sample {
    std::vector<double> x;
    double score = 0;
    bool valid = true;
};

// The score of a candidate that is no rule set: below every valid one, never taken as 0 %.
constexpr double kInvalid = -1;

// What a fitness call needs; shared by the copies of the problem pagmo makes.
struct PolishContext {
    const NumberGenes* genes = nullptr;
    const Experiment* experiment = nullptr;
    const PolishSettings* settings = nullptr;
    int threads = 0;
    std::uint64_t iteration = 0;
    const std::atomic<bool>* cancel = nullptr;
    std::map<std::string, double> scored;  // this iteration's texts: a snapped repeat is free
    std::vector<Sample> log;               // in call order (pagmo evaluates serially)
    int repaired = 0;                      // this iteration's candidates textOf had to repair
};

double scoreText(PolishContext& c, const std::string& text) {
    const auto hit = c.scored.find(text);
    if (hit != c.scored.end()) return hit->second;
    const ParseResult parsed = parseRuleSet(text);
    double score = kInvalid;
    if (parsed.ok()) {
        const std::uint64_t it = c.iteration;
        const std::uint64_t master = c.settings->seed;
        const TrialSummary s = playTrials(
            parsed.ruleSet, c.experiment->task, c.experiment->trainingProfile,
            c.experiment->ga.interpreter, c.settings->trialsPerCandidate, c.threads,
            [&](std::size_t t) {
                return trialSeeds(master, kPolishStream, {kTrain, it, t});
            },
            c.cancel);
        if (c.cancel && c.cancel->load()) throw Cancelled{};
        score = c.settings->fitness == PolishFitness::Success ? s.successRate() : s.meanPayoff;
    }
    c.scored.emplace(text, score);
    return score;
}

// pagmo's user-defined problem: minimise minus the candidate's score on the iteration's layouts.
struct NumbersProblem {
    std::shared_ptr<PolishContext> ctx;

    pagmo::vector_double fitness(const pagmo::vector_double& x) const {
        int repaired = 0;
        const double score = scoreText(*ctx, ctx->genes->textOf(x, &repaired));
        ctx->repaired += repaired > 0;
        ctx->log.push_back({x, score, score != kInvalid});
        return {-score};
    }
    // NOLINTNEXTLINE(readability-identifier-naming): the name pagmo's problem concept requires
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
        // The same width for every gene around its start: pagmo scales its step size by each
        // gene's bound width, so equal widths make sigma0 one size in grid steps. Snapping
        // clamps to the attribute's range; the strategy itself runs unbounded.
        pagmo::vector_double lo, hi;
        for (double v : ctx->genes->start()) {
            lo.push_back(v - kBoundWidth / 2);
            hi.push_back(v + kBoundWidth / 2);
        }
        return {lo, hi};
    }
};

pagmo::algorithm makeAlgorithm(const PolishSettings& s) {
    const auto seed = unsigned(deriveSeed(s.seed, kPolishStream, {kAlgorithmSeed}));
    // One iteration per evolve call, the distribution remembered between calls (memory);
    // tolerances 0 so that noise never ends the search early.
    const double sigma = std::clamp(s.sigma0 / kBoundWidth, 1e-6, 1.0);
    if (s.algorithm == PolishAlgorithm::Xnes)
        return pagmo::algorithm(pagmo::xnes(1, -1, -1, -1, sigma, 0.0, 0.0, true, false, seed));
    return pagmo::algorithm(pagmo::cmaes(1, -1, -1, -1, -1, sigma, 0.0, 0.0, true, false, seed));
}

int lambdaOf(const PolishSettings& s, std::size_t genes) {
    // pagmo's CMA-ES needs at least 5 samples per iteration.
    const int byDefault =
        4 + int(std::floor(3 * std::log(double(std::max<std::size_t>(genes, 1)))));
    return std::max(5, s.population > 0 ? s.population : byDefault);
}

}  // namespace

namespace {

// The search's means scored on common validation trials; the best one is kept.
struct Checkpoints {
    const NumberGenes& genes;
    const Experiment& e;
    const PolishSettings& s;
    int threads = 0;
    int count = 0;
    int bestSuccesses = -1;
    std::vector<double> best;  // the start point until a mean is scored
    // Scores mean (ties: the later one, which searched longer); the episodes it cost.
    long long offer(const std::vector<double>& mean) {
        const ParseResult parsed = parseRuleSet(genes.textOf(mean));
        ++count;
        if (!parsed.ok()) return 0;
        const TrialSummary v = playTrials(
            parsed.ruleSet, e.task, e.trainingProfile, e.ga.interpreter, s.validationTrials,
            threads,
            [&](std::size_t t) {
                return trialSeeds(s.seed, kPolishStream, {kValidate, t});
            },
            nullptr);
        if (v.successes >= bestSuccesses) bestSuccesses = v.successes, best = mean;
        return s.validationTrials;
    }
};

// An iteration's report: the genes the mean moved, the best valid candidate, the invalid ones.
PolishProgress progressOf(const NumberGenes& genes, const std::vector<double>& mean,
                          const std::vector<Sample>& log, PolishProgress p) {
    const std::vector<double> now = genes.snapped(mean), was = genes.snapped(genes.start());
    for (std::size_t g = 0; g < now.size(); ++g) p.moved += now[g] != was[g];
    for (const Sample& k : log) {
        p.invalid += !k.valid;
        if (k.valid) p.best = std::max(p.best, k.score);
    }
    return p;
}

// The search: one evolve call per iteration, fresh layouts every iteration. Returns the mean
// after the last completed iteration (the start point if none completed).
std::vector<double> search(const NumberGenes& genes, const Experiment& e, const PolishSettings& s,
                           int threads, const std::atomic<bool>* cancel,
                           const std::function<void(const PolishProgress&)>& progress,
                           PolishResult& out) {
    const int lambda = lambdaOf(s, genes.genes().size());
    const long long perIteration = static_cast<long long>(lambda) * s.trialsPerCandidate;
    const long long reserve = static_cast<long long>(s.checkpoints) * s.validationTrials;
    const bool validate = s.checkpoints > 0 && s.episodes >= 2 * reserve;
    const int iterations =
        int(std::max(0LL, (s.episodes - (validate ? reserve : 0)) / perIteration));
    const int every = std::max(1, iterations / std::max(1, s.checkpoints));
    Checkpoints kept{genes, e, s, threads, 0, -1, genes.start()};
    std::vector<double> mean = genes.start();
    pagmo::algorithm algorithm = makeAlgorithm(s);
    auto ctx = std::make_shared<PolishContext>();
    ctx->genes = &genes, ctx->experiment = &e, ctx->settings = &s;
    ctx->threads = threads, ctx->cancel = cancel;
    for (int it = 0; it < iterations; ++it) {
        ctx->iteration = std::uint64_t(it);
        ctx->scored.clear(), ctx->log.clear(), ctx->repaired = 0;
        pagmo::population pop{pagmo::problem{NumbersProblem{ctx}}};
        // The first call takes its mean from the population's best; later ones remember theirs.
        for (int i = 0; i < lambda; ++i) pop.push_back(mean, {0.0});
        try {
            pop = algorithm.evolve(pop);
        } catch (const Cancelled&) {
            out.cancelled = true;
            break;
        }
        const std::vector<Sample>& log = ctx->log;
        std::vector<std::size_t> order(log.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return log[a].score > log[b].score; });
        mean = logRankMean(log.size(), order,
                           [&](std::size_t i) -> const std::vector<double>& { return log[i].x; });
        out.iterations = it + 1;
        out.episodes += perIteration;
        if (validate && ((it + 1) % every == 0 || it + 1 == iterations) &&
            kept.count < s.checkpoints)
            out.episodes += kept.offer(mean);
        if (!progress) continue;
        progress(
            progressOf(genes, mean, log,
                       PolishProgress{it, iterations, kInvalid, s.fitness, s.trialsPerCandidate,
                                      out.episodes, int(ctx->scored.size()), 0, ctx->repaired, 0}));
    }
    return kept.count > 0 ? kept.best : mean;
}

}  // namespace

PolishResult polishRuleText(const std::string& text, const Experiment& e,
                            const PolishSettings& settings, int threads,
                            const std::atomic<bool>* cancel,
                            const std::function<void(const PolishProgress&)>& progress) {
    const NumberGenes genes(text, settings.linking);
    PolishResult out;
    out.genes = int(genes.genes().size());
    out.text = text;
    out.searched = text;
    if (!genes.genes().empty())  // a rule set without numbers has nothing to search
        out.searched = genes.textOf(search(genes, e, settings, threads, cancel, progress, out));
    // The input and the search's point on the same fresh trials; the input unless it loses.
    const std::uint64_t master = settings.seed;
    auto fresh = [&](const std::string& t) {
        return playTrials(
            parseRuleSet(t).ruleSet, e.task, e.testProfile, e.ga.interpreter, settings.finalTrials,
            threads,
            [&](std::size_t k) {
                return trialSeeds(master, kPolishStream, {kFresh, k});
            },
            nullptr);
    };
    out.inputFresh = fresh(text);
    // A point that is not a rule set never plays and never wins (textOf keeps every
    // candidate one; this guards the guarantee).
    const bool valid = parseRuleSet(out.searched).ok();
    out.searchedFresh = out.searched == text ? out.inputFresh
                        : valid              ? fresh(out.searched)
                                             : TrialSummary{};
    out.improved = valid && out.searchedFresh.successes > out.inputFresh.successes;
    if (out.improved) out.text = out.searched;
    return out;
}

std::string describe(const PolishProgress& p) {
    char score[64];
    if (p.best < 0)
        std::snprintf(score, sizeof score, "no valid candidate");
    else if (p.fitness == PolishFitness::Success)
        std::snprintf(score, sizeof score, "best candidate %.1f %% success", 100 * p.best);
    else
        std::snprintf(score, sizeof score, "best candidate payoff %.3f", p.best);
    return "iteration " + std::to_string(p.iteration + 1) + "/" + std::to_string(p.iterations) +
           ": " + score + " on its " + std::to_string(p.trials) + " training trials, " +
           std::to_string(p.repaired) + " repaired, " + std::to_string(p.invalid) + " invalid; " +
           std::to_string(p.episodes) + " episodes, " + std::to_string(p.distinct) + " distinct, " +
           std::to_string(p.moved) + " moved";
}

std::vector<std::pair<std::size_t, std::size_t>> changedNumbers(const std::string& before,
                                                                const std::string& after) {
    auto numeric = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.'; };
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t i = 0, j = 0;
    while (i < before.size() && j < after.size()) {
        if (before[i] == after[j]) {
            ++i, ++j;
            continue;
        }
        // Back to the start of the number both stand in (a sign belongs to it), then past it.
        while (i > 0 && j > 0 && numeric(after[j - 1]) && numeric(before[i - 1])) --i, --j;
        if (j > 0 && after[j - 1] == '-' && i > 0 && before[i - 1] == '-') --i, --j;
        const std::size_t begin = j;
        if (i < before.size() && before[i] == '-') ++i;
        if (j < after.size() && after[j] == '-') ++j;
        while (i < before.size() && numeric(before[i])) ++i;
        while (j < after.size() && numeric(after[j])) ++j;
        out.emplace_back(begin, j);
        if (j == begin) ++i, ++j;  // not a number after all: step on rather than stall
    }
    return out;
}

}  // namespace samuel::core
