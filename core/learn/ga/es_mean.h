#pragma once
/// The mean an evolution strategy moves to: log-rank weights over the better half of an
/// iteration's samples, best first (CMA-ES's default recombination). Shared by the reference
/// learner and polish, which both keep their own copy of the mean pagmo does not expose.

#include <cmath>
#include <cstddef>
#include <functional>
#include <numeric>
#include <vector>

namespace samuel::core {

/// The recombined mean of samples x(order[0]), x(order[1]), … (best first).
inline std::vector<double> logRankMean(
    std::size_t count, const std::vector<std::size_t>& order,
    const std::function<const std::vector<double>&(std::size_t)>& x) {
    const std::size_t mu = count / 2;
    std::vector<double> w(mu);
    for (std::size_t i = 0; i < mu; ++i)
        w[i] = std::log(double(mu) + 0.5) - std::log(double(i) + 1);
    const double wsum = std::accumulate(w.begin(), w.end(), 0.0);
    std::vector<double> mean(x(order.front()).size(), 0.0);
    for (std::size_t i = 0; i < mu; ++i)
        for (std::size_t d = 0; d < mean.size(); ++d) mean[d] += w[i] / wsum * x(order[i])[d];
    return mean;
}

}  // namespace samuel::core
