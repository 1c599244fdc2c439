#pragma once
/// Selection (spec §6.1): SAMUEL's moving baseline with stochastic universal sampling, and
/// linear ranking as an option.

#include <vector>

#include "core/random.h"

namespace samuel::core {

/// Mean and standard deviation of values (population sd).
struct MeanSd {
    double mean = 0;
    double sd = 0;
};
MeanSd meanSd(const std::vector<double>& v);

/// The next baseline: b' = (1 - rate) b + rate (mean - sd).
double nextBaseline(double baseline, double mean, double sd, double rate);

/// Stochastic universal sampling: n indices drawn with probability proportional to weights
/// (uniform when all weights are zero). Returned in pointer order.
std::vector<int> stochasticUniversalSampling(const std::vector<double>& weights, int n, Rng& rng);

/// Weights for proportional selection on (fitness - baseline); below the baseline: zero.
std::vector<double> baselineWeights(const std::vector<double>& fitness, double baseline);

/// Weights of linear ranking: the best gets `pressure`, the worst 2 - pressure.
std::vector<double> rankingWeights(const std::vector<double>& fitness, double pressure);

}  // namespace samuel::core
