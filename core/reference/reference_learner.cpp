/// The reference learner: pagmo2's CMA-ES over MLP weights, one iteration per generation.
#include "core/reference/reference_learner.h"

#include <algorithm>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/binary_from_base64.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <sstream>
#include <stdexcept>

#include "core/learn/ga/es_mean.h"
#include "core/parallel.h"

namespace samuel::core {

namespace {

// Thrown out of a fitness call to abandon a generation; pagmo passes it through evolve.
struct Cancelled {};

// One candidate as evaluated, kept in call order (pagmo evaluates a generation serially).
struct Evaluated {
    std::vector<double> x;
    double payoff = 0;
    int successes = 0;
};

// What a fitness call needs; shared by the copies of the problem pagmo makes.
struct EvalContext {
    const Experiment* experiment = nullptr;
    int threads = 0;
    std::uint64_t epoch = 0;  // which set of training layouts this generation plays
    const std::atomic<bool>* cancel = nullptr;
    std::vector<Evaluated> log;
};

MlpPolicy shapedPolicy(const ReferenceSettings& s, const std::vector<double>& x, std::string name) {
    MlpPolicy p = MlpPolicy::zeros(s.inputs, s.hidden);
    p.weights = x;
    p.name = std::move(name);
    return p;
}

// pagmo's user-defined problem: minimise minus the mean payoff on the epoch's trials.
struct PolicyProblem {
    std::shared_ptr<EvalContext> ctx;
    std::size_t dim = 0;

    pagmo::vector_double fitness(const pagmo::vector_double& x) const {
        const Experiment& e = *ctx->experiment;
        const int n = e.reference.trialsPerEvaluation;
        const MlpPolicy policy = shapedPolicy(e.reference, x, "candidate");
        std::vector<EpisodeResult> results(static_cast<std::size_t>(n));
        distributedFill(results, ctx->threads, [&](std::size_t t) {
            if (ctx->cancel && ctx->cancel->load()) return EpisodeResult{};
            PolicyController controller(policy);
            const TrialSeeds seeds =
                trialSeeds(e.masterSeed, Stream::ReferenceTrain, {ctx->epoch, std::uint64_t(t)});
            return runTrial(controller, e.task, e.trainingProfile, seeds);
        });
        if (ctx->cancel && ctx->cancel->load()) throw Cancelled{};
        Evaluated ev{x, 0, 0};
        for (const EpisodeResult& r : results) {  // in trial order: thread-count independent
            ev.payoff += r.payoff;
            ev.successes += r.outcome == Outcome::Success;
        }
        ev.payoff /= n;
        ctx->log.push_back(ev);
        return {-ev.payoff};
    }
    // NOLINTNEXTLINE(readability-identifier-naming): the name pagmo's problem concept requires
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
        // CMA-ES is unbounded here (force_bounds off); pagmo wants finite bounds all the same.
        return {pagmo::vector_double(dim, -1e3), pagmo::vector_double(dim, 1e3)};
    }
};

int defaultLambda(std::size_t n) {
    return 4 + int(std::floor(3 * std::log(double(n))));
}

// pagmo's binary archive, as base64: its buffers hold values no text archive reads back
// (never-used members left uninitialised can be NaN), and binary keeps every bit.
std::string saveAlgorithm(const pagmo::algorithm& a) {
    std::ostringstream ss;
    {
        boost::archive::binary_oarchive oa(ss);
        oa << a;
    }
    using namespace boost::archive::iterators;
    using ToBase64 = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
    const std::string bytes = ss.str();
    std::string text(ToBase64(bytes.begin()), ToBase64(bytes.end()));
    text.append((3 - bytes.size() % 3) % 3, '=');
    return text;
}

pagmo::algorithm loadAlgorithm(std::string text) {
    using namespace boost::archive::iterators;
    using FromBase64 = transform_width<binary_from_base64<std::string::const_iterator>, 8, 6>;
    std::size_t pad = 0;
    while (!text.empty() && text.back() == '=') text.pop_back(), ++pad;
    if (text.find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/") !=
        std::string::npos)
        throw std::runtime_error("checkpoint: cmaes: not base64");
    std::string bytes(FromBase64(text.cbegin()), FromBase64(text.cend()));
    (void)pad;  // the decoder drops the partial byte the padding stood for
    // Boost trusts the archive's own lengths: bytes that do not open with its signature (an
    // 8-byte length, then "serialization::archive") make it ask for absurd amounts of memory.
    static const std::string kSignature = "serialization::archive";
    if (bytes.size() < 8 + kSignature.size() || bytes.compare(8, kSignature.size(), kSignature))
        throw std::runtime_error("checkpoint: cmaes: not a Boost binary archive");
    std::istringstream ss(bytes);
    pagmo::algorithm a;
    boost::archive::binary_iarchive ia(ss);
    ia >> a;
    return a;
}

}  // namespace

struct ReferenceLearner::State {
    pagmo::algorithm algorithm;
};

ReferenceLearner::ReferenceLearner(Experiment experiment, int threads)
    : experiment_(std::move(experiment)), threads_(threads), state_(std::make_unique<State>()) {
    const ReferenceSettings& s = experiment_.reference;
    mean_.assign(MlpPolicy::parameterCount(s.inputs, s.hidden), 0.0);
    const auto seed = unsigned(deriveSeed(experiment_.masterSeed, Stream::ReferenceTrain, {0}));
    // One iteration per evolve call, the distribution remembered between calls (memory);
    // tolerances 0 so that noise never ends a run early.
    state_->algorithm =
        pagmo::algorithm(pagmo::cmaes(1, -1, -1, -1, -1, s.sigma0, 0.0, 0.0, true, false, seed));
}

ReferenceLearner::ReferenceLearner(ReferenceLearner&&) noexcept = default;
ReferenceLearner& ReferenceLearner::operator=(ReferenceLearner&&) noexcept = default;
ReferenceLearner::~ReferenceLearner() = default;

int ReferenceLearner::populationSize() const {
    const ReferenceSettings& s = experiment_.reference;
    return s.population > 0 ? s.population : defaultLambda(mean_.size());
}

int ReferenceLearner::lastGeneration() const {
    const ReferenceSettings& s = experiment_.reference;
    if (s.episodes <= 0) return s.generations;
    const long long perGeneration =
        static_cast<long long>(populationSize()) * s.trialsPerEvaluation;
    // Generation 0 is always run, whatever the budget.
    return int(std::min<long long>(s.generations, std::max(1LL, s.episodes / perGeneration) - 1));
}

MlpPolicy ReferenceLearner::policyOf(const std::vector<double>& x, const std::string& name) const {
    return shapedPolicy(experiment_.reference, x, name);
}

MlpPolicy ReferenceLearner::meanPolicy() const {
    return policyOf(mean_, "generation-" + std::to_string(std::max(0, generation_ - 1)) + "-mean");
}

TrialSummary ReferenceLearner::test(const MlpPolicy& p, Stream stream, int n,
                                    const std::atomic<bool>* cancel) const {
    return testControllerOnTrials(experiment_, stream, n, threads_, cancel,
                                  [&] { return std::make_unique<PolicyController>(p); });
}

namespace {
// The fitness columns of a generation's record, from its evaluated samples (best first in order).
GenerationRecord fitnessRecord(int generation, const std::vector<Evaluated>& evs,
                               const std::vector<std::size_t>& order) {
    GenerationRecord rec;
    rec.generation = generation;
    rec.bestFitness = evs[order.front()].payoff;
    rec.worstFitness = evs[order.back()].payoff;
    double sum = 0;
    for (const Evaluated& ev : evs) sum += ev.payoff;
    rec.meanFitness = sum / double(evs.size());
    rec.bestSuccesses = evs[order.front()].successes;
    return rec;
}
}  // namespace

std::optional<GenerationRecord> ReferenceLearner::step(const std::atomic<bool>* cancel) {
    if (finished()) return std::nullopt;
    const ReferenceSettings& s = experiment_.reference;
    auto ctx = std::make_shared<EvalContext>();
    ctx->experiment = &experiment_;
    ctx->threads = threads_;
    ctx->epoch = std::uint64_t(generation_ / s.redrawEvery);
    ctx->cancel = cancel;
    pagmo::population pop{pagmo::problem{PolicyProblem{ctx, mean_.size()}}};
    // The first call takes its mean from the population's best; later ones remember theirs.
    const int lambda = populationSize();
    for (int i = 0; i < lambda; ++i) pop.push_back(mean_, {0.0});
    pagmo::algorithm next = state_->algorithm;  // committed only if the generation completes
    try {
        pop = next.evolve(pop);
    } catch (const Cancelled&) {
        return std::nullopt;
    }
    if (ctx->log.size() != std::size_t(lambda))
        throw std::logic_error("reference learner: CMA-ES evaluated " +
                               std::to_string(ctx->log.size()) + " of " + std::to_string(lambda) +
                               " candidates");
    // Best first; ties keep sampling order.
    const std::vector<Evaluated>& evs = ctx->log;
    std::vector<std::size_t> order(evs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return evs[a].payoff > evs[b].payoff; });
    std::vector<double> mean = logRankMean(
        evs.size(), order, [&](std::size_t i) -> const std::vector<double>& { return evs[i].x; });
    GenerationRecord rec = fitnessRecord(generation_, evs, order);
    PolicyChampion champion = champion_;
    const ProtocolSettings& p = experiment_.protocol;
    if (generation_ % p.every == 0 || generation_ == lastGeneration()) {
        // The new mean and the fittest samples are the candidates.
        std::vector<MlpPolicy> candidates{
            policyOf(mean, "g" + std::to_string(generation_) + "-mean")};
        for (std::size_t c = 0; int(candidates.size()) < p.candidates && c < order.size(); ++c)
            candidates.push_back(policyOf(evs[order[c]].x, "g" + std::to_string(generation_) +
                                                               "-c" + std::to_string(order[c])));
        const int best = measureFigure2(candidates, rec, cancel);
        if (best < 0) return std::nullopt;
        if (rec.test200SuccessRate > champion.successRate)
            champion = {candidates[std::size_t(best)], generation_, rec.test200SuccessRate};
    }
    // Commit.
    state_->algorithm = std::move(next);
    mean_ = std::move(mean);
    champion_ = std::move(champion);
    episodes_ += static_cast<long long>(lambda) * s.trialsPerEvaluation;
    rec.episodes = episodes_;
    curve_.push_back(rec);
    ++generation_;
    return rec;
}

int ReferenceLearner::measureFigure2(const std::vector<MlpPolicy>& candidates,
                                     GenerationRecord& rec, const std::atomic<bool>* cancel) const {
    // The candidates on the screening trials, the best of them on the final trials, exactly
    // as for rule sets (spec §7).
    const ProtocolSettings& p = experiment_.protocol;
    int best = -1, bestSucc = -1;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        const TrialSummary t = test(candidates[c], Stream::TestLayout50, p.screenTrials, cancel);
        if (t.successes > bestSucc) bestSucc = t.successes, best = int(c);
    }
    const TrialSummary fin =
        test(candidates[std::size_t(best)], Stream::TestLayout200, p.finalTrials, cancel);
    if (cancel && cancel->load()) return -1;
    rec.checkpoint = true;
    rec.test50BestSuccesses = bestSucc;
    rec.test200SuccessRate = fin.successRate();
    rec.testedRuleSet = candidates[std::size_t(best)].name;
    return best;
}

nlohmann::json ReferenceLearner::checkpointJson() const {
    nlohmann::json champion = {{"generation", champion_.generation},
                               {"success_rate", champion_.successRate}};
    if (champion_.generation >= 0) champion["policy"] = policyToJson(champion_.policy);
    return {{"format", "samuel-reference-checkpoint-1"},
            {"experiment", experimentToJson(experiment_)},
            {"generation", generation_},
            {"episodes", episodes_},
            {"mean", mean_},
            {"curve", curveToJson(curve_)},
            {"champion", champion},
            {"cmaes", saveAlgorithm(state_->algorithm)}};
}

ReferenceLearner ReferenceLearner::fromCheckpoint(const nlohmann::json& j, int threads) {
    try {
        ReferenceLearner l;
        l.experiment_ = checkpointExperiment(j, "samuel-reference-checkpoint-1",
                                             "not a reference learner checkpoint");
        l.threads_ = threads;
        l.generation_ = j.at("generation");
        l.episodes_ = j.at("episodes");
        l.mean_ = j.at("mean").get<std::vector<double>>();
        l.curve_ = curveFromJson(j.at("curve"));
        const auto& c = j.at("champion");
        l.champion_.generation = c.at("generation");
        l.champion_.successRate = c.at("success_rate");
        if (l.champion_.generation >= 0) l.champion_.policy = policyFromJson(c.at("policy"));
        l.state_ = std::make_unique<State>();
        try {
            l.state_->algorithm = loadAlgorithm(j.at("cmaes").get<std::string>());
        } catch (const nlohmann::json::exception&) {
            throw;
        } catch (const std::exception& e) {  // a damaged archive may fail in any way
            throw std::runtime_error(std::string("checkpoint: cmaes: unreadable (") + e.what() +
                                     ")");
        }
        const ReferenceSettings& s = l.experiment_.reference;
        if (l.mean_.size() != MlpPolicy::parameterCount(s.inputs, s.hidden))
            throw std::runtime_error("mean: wrong number of weights for the network");
        return l;
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(std::string("checkpoint: ") + e.what());
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("checkpoint: champion policy: ") + e.what());
    }
}

}  // namespace samuel::core
