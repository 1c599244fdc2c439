#pragma once
/// A reference learner's run directory: the same files as SAMUEL's (experiment.json,
/// checkpoint.json, curve.csv, baselines.json, summary.json, run.log), with the champion as
/// champion.policy.json instead of champion.rules.

#include <filesystem>

#include "core/learn/run/run_directory.h"
#include "core/reference/reference_learner.h"

namespace samuel::core {

/// Writes what a new reference run starts with; returns the baselines.
std::vector<BaselineScore> startReferenceRun(RunDirectory& dir, const ReferenceLearner& l);
/// Records one generation: checkpoint, curve, champion.policy.json, log line.
void recordReferenceRun(RunDirectory& dir, const ReferenceLearner& l, const GenerationRecord& rec,
                        double elapsedSeconds);
/// Tests the champion on fresh trials, writes summary.json; returns the fresh test.
TrialSummary finishReferenceRun(RunDirectory& dir, const ReferenceLearner& l,
                                int freshTrials = 1000);
/// The champion line for people.
std::string referenceChampionLine(const ReferenceLearner& l, const TrialSummary& fresh);
/// True when dir's checkpoint.json is a reference learner's.
bool isReferenceRun(const std::filesystem::path& dir);
/// Resumes a reference learner from dir/checkpoint.json.
ReferenceLearner resumeReferenceRun(const std::filesystem::path& dir, int threads);

}  // namespace samuel::core
