// The experiment as a file: read from one, written for one (seeds relative to its folder).
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/config_reader.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"

namespace samuel::core {

nlohmann::json experimentToJson(const Experiment& e, const std::filesystem::path& dir) {
    nlohmann::json j = experimentToJson(e);
    const std::filesystem::path base = std::filesystem::absolute(dir).lexically_normal();
    std::vector<std::string> seeds;
    for (const std::string& f : e.seedFiles) {
        const std::filesystem::path rel =
            std::filesystem::absolute(f).lexically_normal().lexically_relative(base);
        seeds.push_back(rel.empty() ? f : rel.generic_string());
    }
    j["seeds"] = seeds;
    return j;
}

Experiment loadExperiment(const std::filesystem::path& path) {
    const nlohmann::json j = readJsonFile(path);
    ConfigErrors errors;
    Experiment e = experimentFromJson(j, path.parent_path(), errors);
    if (!errors.empty()) throw std::runtime_error(errors.join(path.string()));
    return e;
}

}  // namespace samuel::core
