#pragma once
/// The values a running learner sends to the GUI after each generation: copies, never
/// references into the learner's memory.

#include <QMetaType>
#include <vector>

#include "core/learn/ga/learner.h"

namespace samuel::app {

/// One generation's worth of news from the worker thread.
struct GenerationUpdate {
    core::GenerationRecord record;
    std::vector<core::MemberSummary> population;  ///< best first, with their rule sets
    core::Champion champion;
    int generations = 0;        ///< total generations of the run
    double elapsedSeconds = 0;  ///< run time, earlier sessions of a resumed run included
    /// This session's time since it began, pauses excluded but waits for the watched episode
    /// included: what the next generations will take, for the time-left estimate.
    double sessionSeconds = 0;
    std::vector<core::LedgerRow> operatorTotals;  ///< the operator ledger summed over the run
    std::vector<core::LineageEntry> lineage;      ///< the champion's ancestors, oldest first
    std::vector<core::StrengthRow> strengths;     ///< the strength check, one row a generation
    /// The controller's session that sent it (LearnerController::session()): a report that
    /// arrives after its run was stopped still names the run it belongs to.
    int session = 0;
};

/// What a resumed run is, sent once by the worker after it has read the checkpoint (on its
/// thread: a long run's checkpoint is large), before its first generation.
struct ResumedRun {
    core::Experiment experiment;
    std::vector<core::GenerationRecord> curve;
    std::vector<int> interventionGenerations;
    int generation = 0;  ///< the next generation to evaluate
    bool finished = false;
    double elapsedSeconds = 0;  ///< run time of the run so far (run.log)
};

}  // namespace samuel::app

Q_DECLARE_METATYPE(samuel::app::GenerationUpdate)
Q_DECLARE_METATYPE(samuel::app::ResumedRun)
