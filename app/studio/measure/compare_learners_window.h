#pragma once
/// "Compare learners": the Figure-2 curves of several run directories on one chart (SAMUEL's
/// and the reference learner's alike), against generations or against the training episodes
/// used, so learners are compared at equal cost; export as PNG, SVG or CSV.

#include <QWidget>
#include <vector>

#include "core/learn/ga/learner.h"

class QAbstractAxis;
class QChart;
class QChartView;
class QComboBox;
class QListWidget;
class QLabel;

namespace samuel::app {

/// One run directory as the comparison shows it.
struct ComparedRun {
    QString dir;
    QString label;                      ///< experiment, learner, master seed
    QString shortLabel;                 ///< experiment and learner, for the legend
    QString learner;                    ///< "samuel" or "cmaes-mlp"
    unsigned long long masterSeed = 0;  ///< which layouts its test trials are
    int testTrials = 200;               ///< behind each Figure-2 point
    std::vector<core::GenerationRecord> curve;
    double freshRate = -1;  ///< the champion's fresh re-test (summary.json), when finished
};

/// Reads a run directory (experiment.json, curve.csv, summary.json); throws
/// std::runtime_error naming the file and the problem.
ComparedRun readComparedRun(const QString& dir);

/// A window of its own. GUI thread only.
class CompareLearnersWindow : public QWidget {
    Q_OBJECT
public:
    enum class Axis { Generations, Episodes };

    explicit CompareLearnersWindow(QWidget* parent = nullptr);
    /// Adds a run directory; false (with the reason in *error) when it cannot be read.
    bool addRun(const QString& dir, QString* error = nullptr);
    /// Removes run i.
    void removeRun(int i);
    void setAxis(Axis a);
    Axis axis() const { return axis_; }
    const std::vector<ComparedRun>& runs() const { return runs_; }
    /// Number of plotted Figure-2 points over all runs.
    int pointCount() const;
    /// Writes the chart as PNG or SVG; false on failure.
    bool exportImage(const QString& path);
    /// Writes the plotted points as CSV: run, learner, generation, episodes, success.
    bool exportCsv(const QString& path) const;

private:
    // What the hint under the list says of the test trials, for the runs shown.
    QString hintText() const;
    void redraw();
    // The x axis (episodes, logarithmic, or generations) over every run's range [lo, hi].
    QAbstractAxis* makeXAxis(double& lo, double& hi) const;
    void addRun(QChart* chart, std::size_t i, QAbstractAxis* x, QAbstractAxis* y);
    void chooseRuns();
    void chooseExport();

    std::vector<ComparedRun> runs_;
    Axis axis_ = Axis::Episodes;
    QChartView* view_;
    QListWidget* list_;
    QComboBox* axisBox_;
    QLabel* hint_;
};

}  // namespace samuel::app
