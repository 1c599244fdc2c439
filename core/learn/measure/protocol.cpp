// The measurement protocol: test trials, baselines and the Figure-2 point (spec §7).
#include "core/learn/measure/protocol.h"

#include <algorithm>

#include "core/learn/ga/interpreter.h"
#include "core/parallel.h"
#include "core/sim/baselines.h"

namespace samuel::core {

namespace {

std::vector<EpisodeResult> playControllerTrials(
    const Experiment& e, const Profile& p, Stream stream, int n, int threads,
    const std::atomic<bool>* cancel, const std::function<std::unique_ptr<Controller>()>& make) {
    std::vector<EpisodeResult> results(std::size_t(std::max(n, 0)));
    distributedFill(results, threads, [&](std::size_t t) {
        if (cancel && cancel->load()) return EpisodeResult{};
        const TrialSeeds seeds = trialSeeds(e.masterSeed, stream, {std::uint64_t(t)});
        auto controller = make();
        return runTrial(*controller, e.task, p, seeds);
    });
    return results;
}

}  // namespace

TrialSummary testControllerOnTrials(const Experiment& e, Stream stream, int n, int threads,
                                    const std::atomic<bool>* cancel,
                                    const std::function<std::unique_ptr<Controller>()>& make) {
    TrialSummary s;
    for (const auto& r : playControllerTrials(e, e.testProfile, stream, n, threads, cancel, make))
        s.add(r);
    return s;
}

std::vector<EpisodeResult> playTestTrials(const Experiment& e, const Profile& p, const RuleSet& rs,
                                          Stream stream, int n, int threads,
                                          const std::atomic<bool>* cancel) {
    return playControllerTrials(e, p, stream, n, threads, cancel, [&] {
        return std::make_unique<Interpreter>(rs, e.ga.interpreter);
    });
}

std::vector<BaselineScore> measureBaselines(const Experiment& e, int threads,
                                            const std::atomic<bool>* cancel) {
    std::vector<BaselineScore> out;
    for (const char* name : {"gap", "side-aware"})
        out.push_back(
            {name, testControllerOnTrials(e, Stream::TestLayout200, e.protocol.finalTrials, threads,
                                          cancel, [&] { return makeBaseline(name); })});
    return out;
}

TrialSummary testOnTrials(const Experiment& e, const RuleSet& rs, Stream stream, int n, int threads,
                          const std::atomic<bool>* cancel) {
    return testControllerOnTrials(e, stream, n, threads, cancel, [&] {
        return std::make_unique<Interpreter>(rs, e.ga.interpreter);
    });
}

std::optional<Figure2Point> measureFigure2(const Experiment& e,
                                           const std::vector<const RuleSet*>& candidates,
                                           int threads, const std::atomic<bool>* cancel) {
    // The top candidates on the screening trials, the best of them on the final ones.
    const ProtocolSettings& p = e.protocol;
    Figure2Point point;
    point.screenSuccesses = -1;
    for (int c = 0; c < p.candidates && c < static_cast<int>(candidates.size()); ++c) {
        const TrialSummary s =
            testOnTrials(e, *candidates[c], Stream::TestLayout50, p.screenTrials, threads, cancel);
        if (s.successes > point.screenSuccesses)
            point.screenSuccesses = s.successes, point.candidate = c;
    }
    if (point.candidate < 0) return std::nullopt;
    point.final = testOnTrials(e, *candidates[point.candidate], Stream::TestLayout200,
                               p.finalTrials, threads, cancel);
    if (cancel && cancel->load()) return std::nullopt;
    return point;
}

}  // namespace samuel::core
