// Wilson, Newcombe (paired and unpaired, method 10) and exact McNemar.
#include "core/learn/measure/stats.h"

#include <algorithm>
#include <cmath>

namespace samuel::core {

Interval wilson(int successes, int n, double z) {
    if (n <= 0) return {0, 1};
    const double p = double(successes) / n, z2 = z * z;
    const double centre = (p + z2 / (2.0 * n)) / (1 + z2 / n);
    const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n));
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval newcombePaired(const PairedTable& t, double z) {
    const int n = t.n();
    if (n == 0) return {-1, 1};
    const double a = t.both, b = t.firstOnly, c = t.secondOnly, d = t.neither;
    const double p1 = (a + b) / n, p2 = (a + c) / n;
    const Interval w1 = wilson(t.both + t.firstOnly, n, z);
    const Interval w2 = wilson(t.both + t.secondOnly, n, z);
    // The correlation of the pairs; 0 when a margin is empty (Newcombe's convention).
    const double denom = (a + b) * (c + d) * (a + c) * (b + d);
    const double phi = denom > 0 ? (a * d - b * c) / std::sqrt(denom) : 0.0;
    const double dl1 = p1 - w1.lo, du2 = w2.hi - p2;
    const double du1 = w1.hi - p1, dl2 = p2 - w2.lo;
    const double lower = dl1 * dl1 - 2 * phi * dl1 * du2 + du2 * du2;
    const double upper = du1 * du1 - 2 * phi * du1 * dl2 + dl2 * dl2;
    const double diff = p1 - p2;
    return {std::max(-1.0, diff - std::sqrt(std::max(0.0, lower))),
            std::min(1.0, diff + std::sqrt(std::max(0.0, upper)))};
}

Interval newcombeUnpaired(int s1, int n1, int s2, int n2, double z) {
    if (n1 <= 0 || n2 <= 0) return {-1, 1};
    const double p1 = double(s1) / n1, p2 = double(s2) / n2;
    const Interval w1 = wilson(s1, n1, z), w2 = wilson(s2, n2, z);
    const double diff = p1 - p2;
    return {std::max(-1.0, diff - std::hypot(p1 - w1.lo, w2.hi - p2)),
            std::min(1.0, diff + std::hypot(w1.hi - p1, p2 - w2.lo))};
}

double mcnemarExact(int b, int c) {
    const int n = b + c;
    if (n == 0) return 1.0;
    const int k = std::min(b, c);
    // 2 * P(X <= k) for X ~ Binomial(n, 1/2), summed in logs so large n cannot overflow.
    const double logHalfN = n * std::log(0.5);
    double tail = 0;
    for (int i = 0; i <= k; ++i)
        tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                         logHalfN);
    return std::min(1.0, 2 * tail);
}

}  // namespace samuel::core
