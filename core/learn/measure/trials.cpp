// Trials: the one place a trial becomes an episode, and their summaries.
#include "core/learn/measure/trials.h"

#include <cstring>

namespace samuel::core {

namespace {
template <class T>
void packVector(std::string& out, const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    putBytes(out, v.size());
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}
template <class T>
void unpackVector(ByteReader& in, std::vector<T>& v) {
    v.resize(in.get<std::size_t>());
    if (!v.empty()) std::memcpy(v.data(), in.take(v.size() * sizeof(T)), v.size() * sizeof(T));
}
}  // namespace

void packResult(std::string& out, const TrialRecord& r) {
    putBytes(out, r.result);
    packVector(out, r.active);
    packVector(out, r.matched);
    packVector(out, r.firings);
}

void unpackResult(ByteReader& in, TrialRecord& r) {
    r.result = in.get<EpisodeResult>();
    unpackVector(in, r.active);
    unpackVector(in, r.matched);
    unpackVector(in, r.firings);
}

TrialSeeds trialSeeds(std::uint64_t master, Stream layoutStream,
                      std::initializer_list<std::uint64_t> path) {
    TrialSeeds s;
    s.layout = deriveSeed(master, layoutStream, path);
    // Noise and decisions hang off the layout seed, so a trial is reproducible from it alone.
    s.noise = deriveSeed(s.layout, Stream::Noise);
    s.decision = deriveSeed(s.layout, Stream::Decision);
    return s;
}

EpisodeResult runTrial(Controller& controller, const Task& task, const Profile& profile,
                       const TrialSeeds& seeds, Trace* trace) {
    return runEpisode(task, profile, generateLayout(task, seeds.layout), controller, seeds.noise,
                      seeds.decision, trace);
}

void learnFromTrial(RuleSet& rs, const TrialRecord& trial, const CreditOptions& credit) {
    shareProfit(rs, trial.active, trial.result.payoff, credit);
    for (std::size_t r = 0; r < rs.rules.size() && r < trial.active.size(); ++r) {
        rs.rules[r].matches += trial.matched[r] ? 1 : 0;
        rs.rules[r].fires += trial.active[r] ? 1 : 0;
    }
}

TrialRecord runTrial(const RuleSet& rs, const Task& task, const Profile& profile,
                     const TrialSeeds& seeds, const InterpreterOptions& options, Trace* trace) {
    Interpreter interp(rs, options);
    TrialRecord rec;
    rec.result = runTrial(interp, task, profile, seeds, trace);
    rec.active = interp.active();
    rec.matched = interp.matched();
    if (options.recordFirings) rec.firings = interp.firings();
    return rec;
}

void TrialSummary::add(const EpisodeResult& r) {
    meanPayoff = (meanPayoff * trials + r.payoff) / (trials + 1);
    meanSteps = (meanSteps * trials + r.steps) / (trials + 1);
    ++trials;
    successes += r.outcome == Outcome::Success;
    collisions += r.outcome == Outcome::Collision;
    timeouts += r.outcome == Outcome::Timeout;
}

TrialSummary playTrials(const RuleSet& rs, const Task& task, const Profile& p,
                        const InterpreterOptions& options, int n, int threads,
                        const std::function<TrialSeeds(std::size_t)>& seeds,
                        const std::atomic<bool>* cancel) {
    std::vector<EpisodeResult> results(static_cast<std::size_t>(n));
    distributedFill(results, threads, [&](std::size_t t) {
        if (cancel && cancel->load()) return EpisodeResult{};
        return runTrial(rs, task, p, seeds(t), options).result;
    });
    TrialSummary s;
    for (const EpisodeResult& r : results) s.add(r);
    return s;
}

}  // namespace samuel::core
