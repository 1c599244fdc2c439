// A sweep plan read, checked and expanded into its runs.
#include "core/sweep/sweep_plan.h"

#include <cctype>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "core/config_reader.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"

namespace samuel::core {

namespace {

// j with value at the dotted path (objects made on the way), as the experiment file spells it.
void setPath(nlohmann::json& j, const std::string& path, const nlohmann::json& value) {
    nlohmann::json* at = &j;
    std::size_t from = 0;
    for (std::size_t dot; (dot = path.find('.', from)) != std::string::npos; from = dot + 1) {
        nlohmann::json& next = (*at)[path.substr(from, dot - from)];
        if (!next.is_object()) next = nlohmann::json::object();
        at = &next;
    }
    (*at)[path.substr(from)] = value;
}

bool goodName(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
            return false;
    return true;
}

struct Grid {
    std::vector<std::string> keys;
    std::vector<std::vector<nlohmann::json>> values;
    std::size_t size() const {
        std::size_t n = 1;
        for (const auto& v : values) n *= v.size();
        return n;
    }
    // Combination k: the first key varies slowest.
    std::vector<nlohmann::json> at(std::size_t k) const {
        std::vector<nlohmann::json> out(keys.size());
        for (std::size_t i = keys.size(); i-- > 0;) {
            out[i] = values[i][k % values[i].size()];
            k /= values[i].size();
        }
        return out;
    }
};

Grid readGrid(const nlohmann::json& set, const std::string& where, ConfigErrors& errors) {
    Grid g;
    if (set.is_null()) return g;
    if (!set.is_object()) {
        errors.messages.push_back("key '" + where + "': expected an object of key paths");
        return g;
    }
    for (const auto& [key, v] : set.items()) {
        if (!v.is_array() || v.empty()) {
            std::string m = "key '" + where;
            m += "." + key;
            m += "': expected a non-empty list of values (an empty grid runs nothing)";
            errors.messages.push_back(m);
            continue;
        }
        g.keys.push_back(key);
        g.values.emplace_back(v.begin(), v.end());
    }
    return g;
}

std::string overridesText(const Grid& g, const std::vector<nlohmann::json>& values) {
    std::string out;
    for (std::size_t i = 0; i < g.keys.size(); ++i)
        out += (i ? ";" : "") + g.keys[i] + "=" + values[i].dump();
    return out;
}

// Every run of configuration c (at index i) into plan, or its problems into errors.
void expandConfiguration(const nlohmann::json& c, std::size_t i,
                         const std::vector<std::uint64_t>& seeds,
                         const std::filesystem::path& baseDir, SweepPlan& plan,
                         ConfigErrors& errors) {
    const std::string where = "configurations[" + std::to_string(i) + "]";
    if (!c.is_object()) {
        errors.messages.push_back("key '" + where + "': expected an object");
        return;
    }
    ConfigReader r(c, where, errors);
    std::string name, experiment;
    r.string("name", name);
    r.string("experiment", experiment);
    if (!goodName(name))
        errors.messages.push_back("key '" + where +
                                  ".name': expected a name of letters, digits, '-', '_' or '.'");
    const Grid grid =
        readGrid(c.contains("set") ? c.at("set") : nlohmann::json(), where + ".set", errors);
    (void)r.has("set");
    r.finish();
    std::filesystem::path file(experiment);
    if (file.is_relative()) file = baseDir / file;
    if (experiment.empty() || !std::filesystem::exists(file)) {
        errors.messages.push_back("key '" + where + ".experiment': file '" + experiment +
                                  "' not found");
        return;
    }
    const nlohmann::json base = readJsonFile(file);
    for (std::size_t k = 0; k < grid.size(); ++k) {
        const std::vector<nlohmann::json> values = grid.at(k);
        nlohmann::json j = base;
        for (std::size_t v = 0; v < values.size(); ++v) setPath(j, grid.keys[v], values[v]);
        ConfigErrors e;
        Experiment x = experimentFromJson(j, file.parent_path(), e);
        std::string prefix = where;  // "configurations[0] (tuned, ga.alpha=0.01): "
        prefix += " (" + name;
        if (!values.empty()) prefix += ", " + overridesText(grid, values);
        prefix += "): ";
        for (const std::string& m : e.messages) errors.messages.push_back(prefix + m);
        if (!e.empty()) continue;
        for (std::uint64_t seed : seeds) {
            SweepRun run{name, overridesText(grid, values), seed, "", x};
            run.experiment.masterSeed = seed;
            run.dirName = name + (grid.size() > 1 ? "-" + std::to_string(k + 1) : "") + "-s" +
                          std::to_string(seed);
            plan.runs.push_back(std::move(run));
        }
    }
}

}  // namespace

SweepPlan loadSweepPlan(const std::filesystem::path& path) {
    const nlohmann::json j = readJsonFile(path);
    ConfigErrors errors;
    SweepPlan plan;
    ConfigReader r(j, "", errors);
    std::string format;
    r.string("format", format);
    if (format != "samuel-sweep")
        errors.messages.push_back("key 'format': expected \"samuel-sweep\"");
    plan.name = path.stem().stem().string();
    r.string("name", plan.name);
    std::vector<std::uint64_t> seeds;
    const nlohmann::json& sj = j.contains("master_seeds") ? j.at("master_seeds") : nlohmann::json();
    (void)r.has("master_seeds");
    if (!sj.is_array() || sj.empty())
        errors.messages.push_back("key 'master_seeds': expected a non-empty list of numbers");
    else
        for (std::size_t i = 0; i < sj.size(); ++i) {
            if (sj[i].is_number_unsigned())
                seeds.push_back(sj[i].get<std::uint64_t>());
            else
                errors.messages.push_back("key 'master_seeds[" + std::to_string(i) +
                                          "]': expected a whole number >= 0, not " + sj[i].dump());
        }
    const nlohmann::json& cj =
        j.contains("configurations") ? j.at("configurations") : nlohmann::json();
    (void)r.has("configurations");
    r.finish();
    if (!cj.is_array() || cj.empty())
        errors.messages.push_back("key 'configurations': expected a non-empty list");
    else
        for (std::size_t i = 0; i < cj.size(); ++i)
            expandConfiguration(cj[i], i, seeds, path.parent_path(), plan, errors);
    std::set<std::string> names;
    for (const SweepRun& run : plan.runs)
        if (!names.insert(run.dirName).second)
            errors.messages.push_back("run '" + run.dirName +
                                      "' twice: give each configuration its own name and each "
                                      "seed once");
    if (!errors.empty()) throw std::runtime_error(errors.join(path.string()));
    return plan;
}

}  // namespace samuel::core
