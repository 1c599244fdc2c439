#pragma once
/// What a shipped experiment is measured to do: its Figure-2 points over ten master seeds
/// (resources/expectations/NAME.json, written by scripts/expectations.py). The chart draws the
/// median and the interquartile band beside a run of the same experiment.

#include <QString>
#include <optional>
#include <vector>

#include "core/learn/run/experiment.h"

namespace samuel::app {

/// The measured spread of one experiment's curve.
struct Expectation {
    struct Point {
        int generation = 0;
        double median = 0, q1 = 0, q3 = 0;  ///< success, fractions
    };
    QString experimentFile;  ///< e.g. "paper.experiment.json"
    int runs = 0;            ///< master seeds behind each point
    std::vector<Point> band;
    double championMedian = -1;  ///< the champions' fresh re-test, median
    QString command;             ///< what measures it again
};

/// The expectation of the shipped experiment that e is (master seed and name aside: every
/// key and every seed rule set the same), or none. Reads resources/expectations.
std::optional<Expectation> findExpectation(const core::Experiment& e);

/// Reads one expectation file; throws std::runtime_error naming the file and the key.
Expectation readExpectation(const std::string& path);

}  // namespace samuel::app
