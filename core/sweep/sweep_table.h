#pragma once
/// A sweep's tables (docs/sweeps.md): sweep.csv, one row per run, and summary.csv, the
/// median and interquartile range per configuration of every Figure-2 point and of the
/// champions' figures. Timing lives only in the `seconds` and `host` columns.
#include <map>
#include <string>
#include <vector>

#include "core/sweep/sweep_run.h"

namespace samuel::core {

/// sweep.csv's text: a column per Figure-2 generation any run measured (`fig2_g5`, ...).
std::string sweepCsv(const std::vector<SweepRow>& rows);
/// summary.csv's text: one row per configuration and overrides, in the order first seen.
std::string sweepSummaryCsv(const std::vector<SweepRow>& rows);
/// A CSV table as these files write it (RFC 4180 quoting): one map of column to cell per row.
/// Throws std::runtime_error naming the line whose cells do not match the header.
std::vector<std::map<std::string, std::string>> readCsvTable(const std::string& text);
/// The q-quantile of values (linear between order statistics, as numpy's default); NaN
/// when empty.
double quantile(std::vector<double> values, double q);

}  // namespace samuel::core
