// A run directory read as it stands: the checkpoint, the log's run time, the summary.
#include "app/studio/run/past_run.h"

#include <QFileInfo>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/learn/run/run_directory.h"
#include "core/reference/reference_run.h"
#include "core/resources.h"

namespace samuel::app {

PastRun readPastRun(const QString& dirPath) {
    const std::filesystem::path dir = dirPath.toStdString();
    if (!QFileInfo::exists(dirPath + "/checkpoint.json"))
        throw std::runtime_error(dirPath.toStdString() +
                                 ": no checkpoint.json here (not a run directory)");
    if (core::isReferenceRun(dir))
        throw std::runtime_error(dirPath.toStdString() +
                                 " is a reference learner's run: show it with File → Compare "
                                 "learners, or watch its champion.policy.json");
    const core::Learner l = core::RunDirectory::resume(dir, 1);
    PastRun p;
    p.dir = dirPath;
    p.run.experiment = l.experiment();
    p.run.curve = l.curve();
    for (const auto& iv : l.interventions()) p.run.interventionGenerations.push_back(iv.generation);
    p.run.generation = l.generation();
    p.run.finished = l.finished();
    p.run.elapsedSeconds = core::RunDirectory::loggedElapsed(dir, l.generation() - 1);
    if (!l.curve().empty()) {
        GenerationUpdate u;
        u.record = l.curve().back();
        u.population = l.lastSummaries();
        u.champion = l.champion();
        u.generations = l.experiment().ga.generations;
        u.elapsedSeconds = p.run.elapsedSeconds;
        u.operatorTotals = l.ledger().totals();
        u.lineage = l.ledger().lineage(u.champion.rules.name);
        u.strengths = l.ledger().strengths();
        p.last = std::move(u);
    }
    if (std::filesystem::exists(dir / "summary.json")) {
        try {
            const nlohmann::json c = core::readJsonFile(dir / "summary.json").at("champion");
            core::TrialSummary fresh;
            fresh.trials = c.at("fresh_trials");
            fresh.successes = int(double(c.at("fresh_success_rate")) * fresh.trials + 0.5);
            p.freshTrials = fresh.trials;
            p.freshSuccessRate = c.at("fresh_success_rate");
            p.championLine = QString::fromStdString(
                core::RunDirectory::championLine(c.at("generation"), c.at("test_trials"),
                                                 c.at("test_success_rate"), fresh) +
                core::RunDirectory::retestLine(c));
        } catch (const std::exception& e) {
            throw std::runtime_error(dirPath.toStdString() + "/summary.json: " + e.what());
        }
    }
    return p;
}

}  // namespace samuel::app
