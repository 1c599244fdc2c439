// A run's curve.csv: written every save, read back by the Studio and the scripts.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/learn/measure/stats.h"
#include "core/learn/run/run_directory.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

std::string RunDirectory::belowStartLine(const std::vector<GenerationRecord>& curve,
                                         int testTrials) {
    if (curve.size() < 2 || !curve.front().checkpoint || !curve.back().checkpoint) return "";
    const GenerationRecord &start = curve.front(), &now = curve.back();
    const int s0 = int(std::lround(start.test200SuccessRate * testTrials));
    const int s1 = int(std::lround(now.test200SuccessRate * testTrials));
    if (s1 >= s0) return "";
    const Interval d = newcombeUnpaired(s1, testTrials, s0, testTrials);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "generation %d's point, %.1f %%, is %.1f points below generation %d's %.1f %% "
                  "(95 %% interval of the difference %.1f to %.1f points, unpaired: "
                  "conservative)",
                  now.generation, 100.0 * s1 / testTrials, 100.0 * (s0 - s1) / testTrials,
                  start.generation, 100.0 * s0 / testTrials, 100 * d.lo, 100 * d.hi);
    return buf;
}

std::string RunDirectory::curveCsv(const std::vector<GenerationRecord>& curve) {
    std::string out =
        "generation,best_fitness,mean_fitness,worst_fitness,mean_rules,min_rules,max_rules,"
        "baseline,best_successes,test50_best_successes,test200_success_rate,tested_rule_set,"
        "episodes,reality200_success_rate,polished\n";
    for (const auto& r : curve) {
        out += std::to_string(r.generation) + "," + formatNumber(r.bestFitness) + "," +
               formatNumber(r.meanFitness) + "," + formatNumber(r.worstFitness) + "," +
               formatNumber(r.meanRules) + "," + std::to_string(r.minRules) + "," +
               std::to_string(r.maxRules) + "," + formatNumber(r.baseline) + "," +
               std::to_string(r.bestSuccesses) + ",";
        if (r.checkpoint)
            out += std::to_string(r.test50BestSuccesses) + "," +
                   formatNumber(r.test200SuccessRate) + "," + r.testedRuleSet;
        else
            out += ",,";
        out += "," + std::to_string(r.episodes) + ",";
        if (r.checkpoint && r.reality200SuccessRate >= 0)
            out += formatNumber(r.reality200SuccessRate);
        out += "," + std::to_string(r.polished) + "\n";
    }
    return out;
}

namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> cells(1);
    for (char c : line) {
        if (c == ',')
            cells.emplace_back();
        else if (c != '\r')
            cells.back() += c;
    }
    return cells;
}

}  // namespace

namespace {

// Columns a curve may lack (older runs, other learners): absent or empty cells keep the
// record's default.
struct OptionalColumn {
    const char* name;
    void (*set)(GenerationRecord&, double);
};
const OptionalColumn kOptional[] = {
    {"mean_rules", [](GenerationRecord& r, double v) { r.meanRules = v; }},
    {"min_rules", [](GenerationRecord& r, double v) { r.minRules = int(v); }},
    {"max_rules", [](GenerationRecord& r, double v) { r.maxRules = int(v); }},
    {"baseline", [](GenerationRecord& r, double v) { r.baseline = v; }},
    {"best_successes", [](GenerationRecord& r, double v) { r.bestSuccesses = int(v); }},
    {"episodes", [](GenerationRecord& r, double v) { r.episodes = static_cast<long long>(v); }},
    {"reality200_success_rate", [](GenerationRecord& r, double v) { r.reality200SuccessRate = v; }},
    {"polished", [](GenerationRecord& r, double v) { r.polished = int(v); }},
};

}  // namespace

std::vector<GenerationRecord> RunDirectory::curveFromCsv(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error("curve.csv: empty");
    const std::vector<std::string> header = splitCsvLine(line);
    auto column = [&](const char* name, bool required) {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end() && required)
            throw std::runtime_error(std::string("curve.csv: no column '") + name + "'");
        return it == header.end() ? -1 : int(it - header.begin());
    };
    const int gen = column("generation", true), best = column("best_fitness", true),
              mean = column("mean_fitness", true), worst = column("worst_fitness", true),
              t50 = column("test50_best_successes", true),
              t200 = column("test200_success_rate", true),
              tested = column("tested_rule_set", false);
    std::vector<int> optional;
    for (const OptionalColumn& c : kOptional) optional.push_back(column(c.name, false));
    std::vector<GenerationRecord> curve;
    for (int lineNo = 2; std::getline(in, line); ++lineNo) {
        if (line.empty()) continue;
        const std::vector<std::string> cells = splitCsvLine(line);
        auto cell = [&](int c) -> const std::string& {
            static const std::string none;
            return c >= 0 && c < int(cells.size()) ? cells[std::size_t(c)] : none;
        };
        auto number = [&](int c, const char* what) {
            // from_chars: the C locale whatever the process's (Qt sets the user's).
            const std::string& t = cell(c);
            double v = 0;
            const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
            if (ec != std::errc() || end != t.data() + t.size() || t.empty())
                throw std::runtime_error("curve.csv: line " + std::to_string(lineNo) + ", " + what +
                                         ": not a number: '" + t + "'");
            return v;
        };
        GenerationRecord r;
        r.generation = int(number(gen, "generation"));
        r.bestFitness = number(best, "best_fitness");
        r.meanFitness = number(mean, "mean_fitness");
        r.worstFitness = number(worst, "worst_fitness");
        for (std::size_t k = 0; k < optional.size(); ++k)
            if (!cell(optional[k]).empty())
                kOptional[k].set(r, number(optional[k], kOptional[k].name));
        r.checkpoint = !cell(t200).empty();
        if (r.checkpoint) {
            r.test50BestSuccesses = int(number(t50, "test50_best_successes"));
            r.test200SuccessRate = number(t200, "test200_success_rate");
            r.testedRuleSet = cell(tested);
        }
        curve.push_back(r);
    }
    return curve;
}

}  // namespace samuel::core
