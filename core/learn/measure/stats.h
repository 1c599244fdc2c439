#pragma once
/// Intervals and tests for success proportions (spec §8: transfer measured paired): Wilson's
/// score interval, Newcombe's intervals for a difference of paired or independent proportions
/// (his methods 10, Statistics in Medicine 17, 1998) and McNemar's exact test.

namespace samuel::core {

/// The normal quantile of a two-sided 95 % interval.
inline constexpr double kZ95 = 1.959963984540054;

/// A closed interval [lo, hi].
struct Interval {
    double lo = 0;
    double hi = 0;
};

/// Wilson score interval for `successes` of `n` trials; [0, 1] when n is 0.
Interval wilson(int successes, int n, double z = kZ95);

/// Paired trials as a 2x2 table: `both` succeeded under the two settings, `firstOnly` and
/// `secondOnly` under one of them, `neither` under none.
struct PairedTable {
    int both = 0;
    int firstOnly = 0;
    int secondOnly = 0;
    int neither = 0;
    int n() const { return both + firstOnly + secondOnly + neither; }
    /// Success rate of the first setting minus the second's.
    double difference() const { return n() ? double(firstOnly - secondOnly) / n() : 0.0; }
};

/// Newcombe's method 10 interval for difference() (each rate's Wilson interval, combined
/// with the pairs' phi correlation); [-1, 1] when the table is empty.
Interval newcombePaired(const PairedTable& t, double z = kZ95);

/// Newcombe's method 10 interval for p1 − p2 of two independent proportions (s1 of n1, s2 of
/// n2): each rate's Wilson interval, combined; [-1, 1] when either is empty. On paired trials
/// it is conservative (wider than newcombePaired).
Interval newcombeUnpaired(int s1, int n1, int s2, int n2, double z = kZ95);

/// Exact two-sided McNemar p-value: the binomial test of b against c with p = 1/2, on the
/// discordant pairs only; 1 when there are none.
double mcnemarExact(int b, int c);

}  // namespace samuel::core
