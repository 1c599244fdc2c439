// Matching a run's experiment with the shipped measurements of the same experiment.
#include "app/studio/run/expectation.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/resources.h"

namespace samuel::app {

namespace {
// An experiment as compared: its name and master seed aside, its seeds by their text (a copy
// of a seed elsewhere is the same seed).
nlohmann::json comparable(const core::Experiment& e) {
    nlohmann::json j = core::experimentToJson(e);
    j.erase("name");
    j.erase("master_seed");
    nlohmann::json seeds = nlohmann::json::array();
    for (const std::string& f : e.seedFiles) {
        std::ifstream in(f);
        std::stringstream text;
        text << in.rdbuf();
        seeds.push_back(text.str());
    }
    j["seeds"] = seeds;
    return j;
}
}  // namespace

Expectation readExpectation(const std::string& path) {
    try {
        const nlohmann::json j = core::readJsonFile(path);
        if (j.value("format", "") != "samuel-expectation-1")
            throw std::runtime_error("key 'format': expected \"samuel-expectation-1\"");
        Expectation x;
        x.experimentFile = QString::fromStdString(j.at("experiment").get<std::string>());
        x.runs = int(j.at("runs").size());
        x.command = QString::fromStdString(j.value("command", ""));
        for (const auto& p : j.at("band"))
            x.band.push_back({p.at("generation"), p.at("median"), p.at("q1"), p.at("q3")});
        x.championMedian = j.at("champion_fresh").at("median");
        return x;
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

std::optional<Expectation> findExpectation(const core::Experiment& e) {
    const std::filesystem::path dir = core::resourcePath("expectations");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return std::nullopt;
    const nlohmann::json mine = comparable(e);
    for (const auto& f : std::filesystem::directory_iterator(dir, ec)) {
        if (f.path().extension() != ".json") continue;
        try {
            Expectation x = readExpectation(f.path().string());
            const core::Experiment shipped = core::loadExperiment(
                core::resourcePath("experiments") / x.experimentFile.toStdString());
            if (comparable(shipped) == mine) return x;
        } catch (const std::exception&) {
            // A damaged or stale file shows no band rather than a wrong one.
        }
    }
    return std::nullopt;
}

}  // namespace samuel::app
