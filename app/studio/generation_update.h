#pragma once
/// The values a running learner sends to the GUI after each generation: copies, never
/// references into the learner's memory.

#include <QMetaType>
#include <vector>

#include "learn/learner.h"

namespace samuel::app {

/// One generation's worth of news from the worker thread.
struct GenerationUpdate {
    core::GenerationRecord record;
    std::vector<core::MemberSummary> population;  ///< best first, with their rule sets
    core::Champion champion;
    int generations = 0;  ///< total generations of the run
    double elapsedSeconds = 0;
    std::vector<core::LedgerRow> operatorTotals;  ///< the operator ledger summed over the run
    std::vector<core::LineageEntry> lineage;      ///< the champion's ancestors, oldest first
    std::vector<core::StrengthRow> strengths;     ///< the strength check, one row a generation
};

}  // namespace samuel::app

Q_DECLARE_METATYPE(samuel::app::GenerationUpdate)
