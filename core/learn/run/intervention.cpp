// Interventions: their JSON form, checked entry by entry.
#include "core/learn/run/intervention.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/learn/ga/population.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

nlohmann::json interventionsToJson(const std::vector<Intervention>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const Intervention& i : list)
        out.push_back({{"generation", i.generation},
                       {"mode", i.mode},
                       {"member", i.member},
                       {"source", i.source},
                       {"rules", i.text}});
    return out;
}

std::vector<Intervention> interventionsFromJson(const nlohmann::json& j, const std::string& where) {
    if (!j.is_array()) throw std::runtime_error(where + ": expected a list of interventions");
    std::vector<Intervention> out;
    for (std::size_t k = 0; k < j.size(); ++k) {
        const nlohmann::json& e = j[k];
        const std::string at = where + ": entry " + std::to_string(k + 1) + ": ";
        if (!e.is_object()) throw std::runtime_error(at + "expected an object");
        auto whole = [&](const char* key) {
            if (!e.contains(key) || !e.at(key).is_number_integer() ||
                e.at(key).get<long long>() < 0 || e.at(key).get<long long>() > 1000000)
                throw std::runtime_error(at + "'" + key + "' must be a whole number >= 0");
            return e.at(key).get<int>();
        };
        auto text = [&](const char* key, bool required) {
            if (!e.contains(key)) {
                if (required) throw std::runtime_error(at + "'" + key + "' is missing");
                return std::string();
            }
            if (!e.at(key).is_string())
                throw std::runtime_error(at + "'" + key + "' must be a string");
            return e.at(key).get<std::string>();
        };
        Intervention i;
        i.generation = whole("generation");
        i.mode = e.contains("mode") ? text("mode", true) : "replace";
        if (i.mode != "replace" && i.mode != "add")
            throw std::runtime_error(at + "'mode' must be \"replace\" or \"add\"");
        i.member = i.mode == "replace" ? whole("member") : 0;
        i.source = text("source", false);
        i.text = text("rules", true);
        const ParseResult parsed = parseRuleSet(i.text);
        if (!parsed.ok())
            for (const Diagnostic& d : parsed.diagnostics)
                if (!d.warning) throw std::runtime_error(at + d.format("rules"));
        out.push_back(std::move(i));
    }
    return out;
}

void applyIntervention(std::vector<Member>& population, const Intervention& iv) {
    const ParseResult parsed = parseRuleSet(iv.text);
    if (!parsed.ok())
        throw std::runtime_error("intervention at generation " + std::to_string(iv.generation) +
                                 ": " + parsed.diagnostics.front().format("rules"));
    Member m;
    m.rules = parsed.ruleSet;
    m.rules.origin = "edited " + (iv.source.empty() ? std::string("by hand") : iv.source);
    m.born = iv.generation;
    if (iv.mode == "add") {
        m.rules.name =
            "g" + std::to_string(iv.generation) + "-" + std::to_string(population.size());
        population.push_back(std::move(m));
        return;
    }
    if (iv.member < 0 || std::size_t(iv.member) >= population.size())
        throw std::runtime_error("intervention at generation " + std::to_string(iv.generation) +
                                 ": there is no member " + std::to_string(iv.member));
    // The slot keeps its name, so the population's names stay unique.
    m.rules.name = population[std::size_t(iv.member)].rules.name;
    population[std::size_t(iv.member)] = std::move(m);
}

std::vector<Intervention> loadInterventions(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot read");
    std::stringstream ss;
    ss << in.rdbuf();
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(ss.str());
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(path.string() + ": not JSON: " + e.what());
    }
    return interventionsFromJson(j, path.string());
}

}  // namespace samuel::core
