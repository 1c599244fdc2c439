// Selection: the moving baseline, proportional and ranking weights, SUS.
#include "core/learn/ga/selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace samuel::core {

MeanSd meanSd(const std::vector<double>& v) {
    MeanSd r;
    if (v.empty()) return r;
    r.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    double ss = 0;
    for (double x : v) ss += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(ss / v.size());
    return r;
}

double nextBaseline(double baseline, double mean, double sd, double rate) {
    return (1 - rate) * baseline + rate * (mean - sd);
}

std::vector<double> baselineWeights(const std::vector<double>& fitness, double baseline) {
    std::vector<double> w(fitness.size());
    for (std::size_t i = 0; i < fitness.size(); ++i) w[i] = std::max(0.0, fitness[i] - baseline);
    return w;
}

std::vector<double> rankingWeights(const std::vector<double>& fitness, double pressure) {
    const int n = static_cast<int>(fitness.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    // Stable: equal fitness keeps index order, so the result is deterministic.
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return fitness[a] > fitness[b]; });
    std::vector<double> w(n);
    for (int rank = 0; rank < n; ++rank)
        w[order[rank]] = n == 1 ? 1.0 : pressure - (2 * pressure - 2) * rank / double(n - 1);
    return w;
}

std::vector<int> stochasticUniversalSampling(const std::vector<double>& weights, int n, Rng& rng) {
    std::vector<int> out;
    if (weights.empty() || n <= 0) return out;
    std::vector<double> w = weights;
    double total = std::accumulate(w.begin(), w.end(), 0.0);
    if (!(total > 0)) {
        std::fill(w.begin(), w.end(), 1.0);
        total = static_cast<double>(w.size());
    }
    const double spacing = total / n;
    double pointer = rng.uniform() * spacing;
    double cumulative = 0;
    std::size_t i = 0;
    out.reserve(n);
    for (int k = 0; k < n; ++k) {
        while (i + 1 < w.size() && cumulative + w[i] <= pointer) cumulative += w[i++];
        out.push_back(static_cast<int>(i));
        pointer += spacing;
    }
    return out;
}

}  // namespace samuel::core
