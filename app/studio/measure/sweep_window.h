#pragma once
/// "Open sweep": a sweep directory's Figure-2 curves (docs/sweeps.md) — each configuration's
/// median across master seeds with its interquartile band, the single runs on demand — and the
/// champions' fresh figures in a table; export as PNG, SVG or CSV. How the paper's figure
/// should be read when runs differ by several points.
#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <vector>

class QChartView;
class QCheckBox;
class QLabel;
class QTableWidget;

namespace samuel::app {

/// A window of its own. GUI thread only.
class SweepWindow : public QWidget {
    Q_OBJECT
public:
    explicit SweepWindow(QWidget* parent = nullptr);
    /// Reads dir/sweep.csv and dir/summary.csv; false (the reason in *error) when it cannot.
    bool openSweep(const QString& dir, QString* error = nullptr);
    /// Configurations (with their overrides) drawn as medians and bands.
    int configurationCount() const { return int(groups_.size()); }
    /// Runs listed in the table.
    int runCount() const { return int(runs_.size()); }
    /// Shows or hides each run's own curve beside the medians.
    void setSingleRunsShown(bool on);
    /// Series drawn on the chart (for tests).
    int seriesCount() const;
    /// Writes the chart as PNG or SVG; false on failure.
    bool exportImage(const QString& path);
    /// Writes summary.csv's rows (the medians and quartiles) as CSV; false on failure.
    bool exportCsv(const QString& path) const;

private:
    struct Group {
        QString name;  // configuration, and its overrides when it has any
        int runs = 0;
        QList<QPointF> median, q1, q3;  // generation, success %
        QString freshMedian;            // the champions' fresh re-test, median %
    };
    struct Run {
        QString group;
        QList<QPointF> points;
    };
    void redraw();
    void fillTable(const std::vector<std::vector<QString>>& rows);
    void chooseExport();

    QString dir_;
    std::vector<Group> groups_;
    std::vector<Run> runs_;
    QString summaryText_;
    bool singles_ = false;
    QChartView* view_ = nullptr;
    QTableWidget* table_ = nullptr;
    QCheckBox* singlesBox_ = nullptr;
    QLabel* title_ = nullptr;
};

}  // namespace samuel::app
