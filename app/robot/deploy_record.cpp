// A deploy on disk, and the simulation's verdict on the same layouts.
#include "app/robot/deploy_record.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/learn/measure/stats.h"
#include "core/learn/measure/trials.h"

namespace samuel::app {

DeployTally DeployRecord::tally() const {
    DeployTally t;
    for (const DeployedTrial& d : trials) {
        t.corrected += !d.judged.empty();
        if (d.outcome == "interrupted") {
            ++t.interrupted;
        } else if (d.outcome == "skipped") {
            ++t.skipped, ++t.notRun;
        } else if (d.outcome == "stopped" || d.outcome == "refused") {
            ++t.stopped;
            t.refused += d.outcome == "refused";
        } else {
            ++t.completed;
            const bool real = d.outcome == "success", sim = d.simulatedOutcome == "success";
            t.successes += real;
            t.simulatedSuccesses += sim;
            (real && sim ? t.paired.both
             : real      ? t.paired.firstOnly
             : sim       ? t.paired.secondOnly
                         : t.paired.neither) += 1;
        }
    }
    t.notRun += std::max(0, wanted - int(trials.size()));
    return t;
}

void simulateSameLayout(DeployedTrial& trial, const core::RuleSet& rs, const core::Task& task,
                        const core::Profile& profile, std::uint64_t masterSeed) {
    const auto seeds =
        core::trialSeeds(masterSeed, core::Stream::User, {std::uint64_t(trial.index)});
    const auto sim = core::runTrial(rs, task, profile, seeds, {});
    trial.simulatedOutcome = std::string(core::outcomeName(sim.result.outcome));
    trial.simulatedSteps = sim.result.steps;
}

QString newDeployRecordPath(const QString& dir, const QDateTime& started) {
    const QString base = QDir(dir).filePath("deploys/" + started.toString("yyyyMMdd-HHmmss"));
    QString path = base + ".json";
    for (int k = 2; QFile::exists(path); ++k) path = base + QString("-%1.json").arg(k);
    return path;
}

nlohmann::json comparedJson(const DeployRecord& r) {
    const DeployTally t = r.tally();
    const core::Interval robot = core::wilson(t.successes, t.completed);
    const core::Interval sim = core::wilson(t.simulatedSuccesses, t.completed);
    const core::Interval d = core::newcombePaired(t.paired);
    return {
        {"trials", t.completed},
        {"robot_success_rate", t.completed ? double(t.successes) / t.completed : 0.0},
        {"robot_wilson95", {robot.lo, robot.hi}},
        {"simulation_profile", r.simulationProfile},
        {"simulated_success_rate", t.completed ? double(t.simulatedSuccesses) / t.completed : 0.0},
        {"simulated_wilson95", {sim.lo, sim.hi}},
        {"difference", t.paired.difference()},
        {"newcombe95", {d.lo, d.hi}},
        {"mcnemar_p", core::mcnemarExact(t.paired.secondOnly, t.paired.firstOnly)},
        {"discordant", {t.paired.secondOnly, t.paired.firstOnly}}};
}

nlohmann::json perTrialJson(const DeployRecord& r) {
    nlohmann::json per = nlohmann::json::array();
    for (const DeployedTrial& x : r.trials)
        per.push_back({{"trial", x.index},
                       {"layout_seed", x.layoutSeed},
                       {"outcome", x.outcome},
                       {"decisions", x.decisions},
                       {"missed_readings", x.missed},
                       {"simulated_outcome", x.simulatedOutcome},
                       {"simulated_steps", x.simulatedSteps}});
    for (std::size_t i = 0; i < r.trials.size(); ++i) {
        if (!r.trials[i].reason.empty()) per[i]["reason"] = r.trials[i].reason;
        if (!r.trials[i].judged.empty()) per[i]["judged_outcome"] = r.trials[i].judged;
        per[i]["corrected"] = !r.trials[i].judged.empty();
    }
    return per;
}

bool writeDeployRecord(const QString& path, const DeployRecord& r, QString* error) {
    const QString folder = QFileInfo(path).absolutePath();
    if (!QDir().mkpath(folder)) {
        if (error) *error = "cannot create " + folder;
        return false;
    }
    using nlohmann::json;
    const DeployTally t = r.tally();
    const json per = perTrialJson(r);
    const json j = {
        {"started", r.started.toString(Qt::ISODate).toStdString()},
        {"rules_name", r.name},
        {"rules_file", r.file},
        {"generation", r.generation},
        {"rules", r.rulesText},
        {"robot_url", r.url},
        {"robot", r.robot},
        {"simulation_profile", r.simulationProfile},
        // Trial t ran layout t of this seed's user stream (samuel test --seed).
        {"layout_master_seed", r.masterSeed},
        {"trials_wanted", r.wanted},
        {"interruptions", r.interruptions},
        {"per_trial", per},
        {"tally",
         {{"successes", t.successes},
          {"completed", t.completed},
          {"stopped", t.stopped},
          {"interrupted", t.interrupted},
          {"refused", t.refused},
          {"skipped", t.skipped},
          {"corrected", t.corrected},
          {"not_run", t.notRun}}},
        {"simulated_tally", {{"successes", t.simulatedSuccesses}, {"trials", t.completed}}},
        {"compared", comparedJson(r)}};
    QSaveFile f(path);
    const std::string text = j.dump(2) + "\n";
    if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), qint64(text.size())) < 0 ||
        !f.commit()) {
        if (error) *error = "cannot write " + path + ": " + f.errorString();
        return false;
    }
    return true;
}

QString tallyWithInterval(int successes, int trials) {
    const QString kn = QString("%1 / %2").arg(successes).arg(trials);
    if (trials <= 0) return kn;
    const auto [lo, hi] = core::wilson(successes, trials);
    return kn + QString(" (%1–%2 %)").arg(std::lround(lo * 100)).arg(std::lround(hi * 100));
}

}  // namespace samuel::app
