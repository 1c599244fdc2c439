/// The reference learner's run directory, on RunDirectory's shared writers.
#include "core/reference/reference_run.h"

#include <nlohmann/json.hpp>

#include "core/resources.h"

namespace samuel::core {

std::vector<BaselineScore> startReferenceRun(RunDirectory& dir, const ReferenceLearner& l) {
    return startRun(dir, l.experiment(), l.checkpointJson(), l.curve(), l.threads());
}

void recordReferenceRun(RunDirectory& dir, const ReferenceLearner& l, const GenerationRecord& rec,
                        double elapsedSeconds) {
    dir.progress(l.checkpointJson(), l.curve());
    const PolicyChampion& c = l.champion();
    if (c.generation >= 0) {
        MlpPolicy p = c.policy;
        p.trainedJson = nlohmann::json{
            {"experiment", l.experiment().name},
            {"master_seed", l.experiment().masterSeed},
            {"generation", c.generation},
            {"episodes", l.curve().at(std::size_t(c.generation)).episodes},
            {"test_trials", l.experiment().protocol.finalTrials},
            {"test_success_rate",
             c.successRate}}.dump();
        if (dir.writes()) savePolicy(p, dir.path() / "champion.policy.json");
    }
    dir.logGeneration(rec, elapsedSeconds);
}

TrialSummary finishReferenceRun(RunDirectory& dir, const ReferenceLearner& l, int freshTrials) {
    const PolicyChampion& c = l.champion();
    TrialSummary fresh;
    if (c.generation >= 0) fresh = l.test(c.policy, Stream::FreshTest, freshTrials);
    dir.summarize(c.generation, l.experiment().protocol.finalTrials, c.successRate, fresh);
    return fresh;
}

std::string referenceChampionLine(const ReferenceLearner& l, const TrialSummary& fresh) {
    const PolicyChampion& c = l.champion();
    return RunDirectory::championLine(c.generation, l.experiment().protocol.finalTrials,
                                      c.successRate, fresh);
}

bool isReferenceRun(const std::filesystem::path& dir) {
    const auto path = dir / "checkpoint.json";
    if (!std::filesystem::exists(path)) return false;
    return readJsonFile(path).value("format", "") == "samuel-reference-checkpoint-1";
}

ReferenceLearner resumeReferenceRun(const std::filesystem::path& dir, int threads) {
    return ReferenceLearner::fromCheckpoint(readJsonFile(dir / "checkpoint.json"), threads);
}

}  // namespace samuel::core
