#pragma once
/// A run directory read as it stands, without running anything: what File → Open run and
/// `samuel-studio --open` show (the curve, the last evaluated population with its statistics,
/// the instruments, the interventions and the champion).

#include <QString>
#include <optional>

#include "app/studio/run/generation_update.h"

namespace samuel::app {

/// Everything a past run shows. Value type: read on a background thread, shown on the GUI's.
struct PastRun {
    QString dir;
    ResumedRun run;  ///< the experiment, the curve, the interventions, how far it got
    /// The last recorded generation as the live run sent it (none before generation 0 ends).
    std::optional<GenerationUpdate> last;
    /// summary.json's champion line ("champion from generation 35, …"); empty when the run
    /// has not finished.
    QString championLine;
    double freshSuccessRate = -1;  ///< the champion's fresh re-test (summary.json), or -1
    int freshTrials = 0;
};

/// Reads dir's checkpoint, run.log and summary.json. Throws std::runtime_error saying what is
/// wrong (no checkpoint, a reference learner's run, a damaged file).
PastRun readPastRun(const QString& dir);

}  // namespace samuel::app
