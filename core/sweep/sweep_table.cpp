// sweep.csv and summary.csv from a sweep's rows.
#include "core/sweep/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "core/rules/rule_text.h"

namespace samuel::core {

namespace {

// A CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string number(double v) {
    return std::isnan(v) || v < 0 ? "" : formatNumber(v);
}

std::set<int> pointGenerations(const std::vector<SweepRow>& rows) {
    std::set<int> gens;
    for (const SweepRow& r : rows)
        for (const auto& [g, v] : r.points) gens.insert(g);
    return gens;
}

double pointAt(const SweepRow& r, int g) {
    for (const auto& [gen, v] : r.points)
        if (gen == g) return v;
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::vector<std::map<std::string, std::string>> readCsvTable(const std::string& text) {
    // Cells by line, quotes undone (a quoted cell may hold commas, quotes and line breaks).
    std::vector<std::vector<std::string>> lines(1, std::vector<std::string>(1));
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted && c == '"' && i + 1 < text.size() && text[i + 1] == '"')
            lines.back().back() += '"', ++i;
        else if (c == '"')
            quoted = !quoted;
        else if (!quoted && c == ',')
            lines.back().emplace_back();
        else if (!quoted && c == '\n')
            lines.emplace_back(1);
        else if (c != '\r' || quoted)
            lines.back().back() += c;
    }
    while (!lines.empty() && lines.back().size() == 1 && lines.back()[0].empty()) lines.pop_back();
    std::vector<std::map<std::string, std::string>> rows;
    for (std::size_t l = 1; l < lines.size(); ++l) {
        if (lines[l].size() != lines[0].size())
            throw std::runtime_error("line " + std::to_string(l + 1) + ": " +
                                     std::to_string(lines[l].size()) + " cells for " +
                                     std::to_string(lines[0].size()) + " columns");
        std::map<std::string, std::string> row;
        for (std::size_t c = 0; c < lines[0].size(); ++c) row[lines[0][c]] = lines[l][c];
        rows.push_back(std::move(row));
    }
    return rows;
}

double quantile(std::vector<double> values, double q) {
    values.erase(std::remove_if(values.begin(), values.end(),
                                [](double v) { return std::isnan(v) || v < 0; }),
                 values.end());
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(values.begin(), values.end());
    const double at = q * double(values.size() - 1);
    const auto lo = std::size_t(std::floor(at));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (at - double(lo)) * (values[hi] - values[lo]);
}

std::string sweepCsv(const std::vector<SweepRow>& rows) {
    const std::set<int> gens = pointGenerations(rows);
    std::string out = "run,configuration,overrides,master_seed";
    for (int g : gens) out += ",fig2_g" + std::to_string(g);
    out +=
        ",champion_generation,champion_test,champion_fresh,champion_transfer,episodes,seconds,"
        "host\n";
    for (const SweepRow& r : rows) {
        out += field(r.run) + "," + field(r.configuration) + "," + field(r.overrides) + "," +
               std::to_string(r.masterSeed);
        for (int g : gens) out += "," + number(pointAt(r, g));
        out += "," + std::to_string(r.championGeneration) + "," + number(r.championTest) + "," +
               number(r.championFresh) + "," + number(r.championTransfer) + "," +
               std::to_string(r.episodes) + "," + formatNumber(std::round(r.seconds * 10) / 10) +
               "," + field(r.host) + "\n";
    }
    return out;
}

std::string sweepSummaryCsv(const std::vector<SweepRow>& rows) {
    const std::set<int> gens = pointGenerations(rows);
    std::vector<std::pair<std::string, std::string>> groups;  // in the order first seen
    std::map<std::pair<std::string, std::string>, std::vector<const SweepRow*>> members;
    for (const SweepRow& r : rows) {
        const auto key = std::make_pair(r.configuration, r.overrides);
        if (members[key].empty()) groups.push_back(key);
        members[key].push_back(&r);
    }
    std::string out = "configuration,overrides,runs";
    auto columns = [&](const std::string& name) {
        out += "," + name + "_median," + name + "_q1," + name + "_q3";
    };
    for (int g : gens) columns("fig2_g" + std::to_string(g));
    for (const char* c : {"champion_test", "champion_fresh", "champion_transfer"}) columns(c);
    out += "\n";
    for (const auto& key : groups) {
        const auto& m = members[key];
        out += field(key.first) + "," + field(key.second) + "," + std::to_string(m.size());
        auto stats = [&](auto get) {
            std::vector<double> v;
            for (const SweepRow* r : m) v.push_back(get(*r));
            // Six decimals: the interpolation's binary noise is no part of the figure.
            for (double q : {0.5, 0.25, 0.75})
                out += "," + number(std::round(quantile(v, q) * 1e6) / 1e6);
        };
        for (int g : gens) stats([&](const SweepRow& r) { return pointAt(r, g); });
        stats([](const SweepRow& r) { return r.championTest; });
        stats([](const SweepRow& r) { return r.championFresh; });
        stats([](const SweepRow& r) { return r.championTransfer; });
        out += "\n";
    }
    return out;
}

}  // namespace samuel::core
