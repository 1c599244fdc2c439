#pragma once
/// One deploy as it is kept on disk (`deploys/YYYYMMDD-HHMMSS.json` in a run directory): the
/// rule set, what it is, where it ran, each trial's layout, outcome and decisions beside the
/// simulation's verdict on the same layout, and the tallies. Written by the connection panel
/// and by `samuel deploy --out`.

#include <QDateTime>
#include <QString>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/learn/measure/stats.h"
#include "core/rules/rule_set.h"
#include "core/sim/profile.h"
#include "core/sim/task.h"

namespace samuel::app {

/// One trial of a deploy.
struct DeployedTrial {
    int index = 0;  ///< trial t of the series (its layout is trial t's of the master seed)
    std::uint64_t layoutSeed = 0;
    std::string outcome;  ///< as RobotTrial::outcome
    int decisions = 0;
    int missed = 0;                ///< periods whose reading was lost on the link
    std::string simulatedOutcome;  ///< the simulation's on the same layout
    int simulatedSteps = 0;
    std::string reason;  ///< why it was refused or interrupted, when it was
    /// The outcome the host or the robot judged, when the operator corrected it (a box touched
    /// that the lidar did not report): `outcome` is then the operator's.
    std::string judged;
};

/// Counts of a series; "completed" trials ended on their own (success, collision, timeout).
struct DeployTally {
    int successes = 0, completed = 0, stopped = 0, interrupted = 0, notRun = 0;
    int refused = 0;             ///< the robot would not start them (also counted as stopped)
    int skipped = 0;             ///< the operator skipped them (also counted as not run)
    int corrected = 0;           ///< outcomes the operator corrected
    int simulatedSuccesses = 0;  ///< over the completed trials' layouts
    core::PairedTable paired;    ///< completed trials: first the robot, second the simulation
};

/// A whole deploy.
struct DeployRecord {
    std::string rulesText;  ///< the rule set exactly as sent
    std::string name;       ///< what it is ("champion of generation 35", "the seed …")
    std::string file;       ///< the file it came from, when any
    int generation = -1;
    std::string url;                      ///< the robot's rosbridge URL
    std::string robot = "samuel-robotd";  ///< the robot file's name
    std::string simulationProfile = "reality";
    std::uint64_t masterSeed = 1;  ///< the layouts: trial t's of this seed (as samuel test)
    int wanted = 0;
    std::vector<DeployedTrial> trials;  ///< in series order; trials not run are absent
    int interruptions = 0;              ///< times the link went down during the series
    QDateTime started;
    /// The tally; an interrupted trial not yet run again counts as interrupted.
    DeployTally tally() const;
};

/// Trial t of a series on the simulator, on the layout the robot was given: the outcome and
/// its steps go into `trial`.
void simulateSameLayout(DeployedTrial& trial, const core::RuleSet& rs, const core::Task& task,
                        const core::Profile& profile, std::uint64_t masterSeed);

/// The robot's and the simulation's tallies on the same completed layouts, each with its
/// Wilson 95 % interval, and paired: the robot's rate minus the simulation's with Newcombe's
/// interval and McNemar's exact p (`samuel deploy --json`'s and the deploy file's "compared").
nlohmann::json comparedJson(const DeployRecord& record);

/// Every trial of a record as JSON (the deploy file's and `samuel deploy --json`'s per_trial).
nlohmann::json perTrialJson(const DeployRecord& record);
/// A new file for a deploy in `dir`: DIR/deploys/YYYYMMDD-HHMMSS.json (the series' start,
/// local time), with -2, -3 … when a deploy of the same second is there already.
QString newDeployRecordPath(const QString& dir, const QDateTime& started);
/// Writes `record` to `path` (creating its directory); false with the reason in `error`.
bool writeDeployRecord(const QString& path, const DeployRecord& record, QString* error);

/// "k / n" with its Wilson 95 % interval in percent, e.g. "3 / 4 (30–95 %)"; "0 / 0" alone.
QString tallyWithInterval(int successes, int trials);

}  // namespace samuel::app
