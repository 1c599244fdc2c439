#pragma once
/// The learning curve of Figure 2: the 200-trial success of each checkpoint's best rule set,
/// with best and mean fitness per generation, updating live; the paper's reference figures as
/// an optional overlay; hover for values; export as PNG, SVG and CSV.

#include <QChartView>
#include <QTimer>
#include <optional>
#include <vector>

#include "app/studio/run/expectation.h"
#include "core/learn/ga/learner.h"

class QAreaSeries;
class QGraphicsSimpleTextItem;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace samuel::app {

/// A QChartView over a vector of generation records. GUI thread only.
class LearningCurveChart : public QChartView {
    Q_OBJECT
public:
    explicit LearningCurveChart(QWidget* parent = nullptr);

    /// Replaces the whole curve.
    void setCurve(const std::vector<core::GenerationRecord>& curve, int generations);
    /// The trials of each Figure-2 point (protocol.final_trials), for the note below.
    void setTestTrials(int n) { testTrials_ = n; }
    /// When the last point is below generation 0's: by how much, with its interval (the
    /// line run.log writes, RunDirectory::belowStartLine), shown under the title; else empty.
    QString belowStartNote() const;
    /// Appends one record; redraws are coalesced on a short timer.
    void addRecord(const core::GenerationRecord& r, int generations);
    /// Shows or hides the paper's 72.5 % and 93.5 % reference lines.
    void setPaperOverlay(bool on);
    bool paperOverlay() const { return overlay_; }
    /// Sets the hand-coded baselines measured on the run's test trials (dotted lines).
    void setBaselines(const std::vector<core::BaselineScore>& baselines);
    const std::vector<core::BaselineScore>& baselines() const { return baselines_; }
    /// Shows or hides the baseline lines.
    void setBaselinesShown(bool on);
    bool baselinesShown() const { return showBaselines_; }
    /// Shows or hides the Figure-2 points played again under the transfer profile (reality).
    void setTransferShown(bool on);
    bool transferShown() const { return showTransfer_; }
    /// Number of transfer points plotted (0 when hidden or none measured).
    int transferPointCount() const;
    /// Generations marked where the Lamarckian polish worked on members.
    QList<int> polishGenerations() const;
    /// What this experiment is measured to do (the median and interquartile band over master
    /// seeds, expectation.h), drawn behind the run's points; none hides it.
    void setExpectation(const std::optional<Expectation>& x);
    const std::optional<Expectation>& expectation() const { return expectation_; }
    /// The reference lines' labels as drawn (paper, baselines), for tests: text and whether
    /// each is visible.
    QStringList referenceLabels() const;

    const std::vector<core::GenerationRecord>& curve() const { return curve_; }
    /// Number of Figure-2 points currently plotted.
    int figurePointCount() const;
    /// Marks the generations where edited rule sets were put into the run.
    void setInterventions(const std::vector<int>& generations);
    void markIntervention(int generation);
    const std::vector<int>& interventions() const { return editGenerations_; }

    /// Writes the chart as an image (PNG) or vector graphic (SVG), laid out at `size` (empty:
    /// as on screen) with `scale` times the pixels; false on failure.
    bool exportImage(const QString& path, QSize size = {}, double scale = 1.0);
    /// Writes the data as CSV (the run directory's curve.csv format).
    bool exportCsv(const QString& path) const;

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    // The constructor's parts.
    void makeSeries();
    void addToChart(QChart* chart);
    void connectHovers();
    void redraw();
    void updateLegendNames();
    // The reference lines carry their names at their right ends, pushed apart so that lines a
    // few points apart stay readable; the legend keeps the run's own series.
    void placeReferenceLabels();

    std::vector<core::GenerationRecord> curve_;
    int generations_ = 50;
    int testTrials_ = 200;
    bool overlay_ = true;
    bool showBaselines_ = true;
    bool showTransfer_ = true;
    QLineSeries* reality_ = nullptr;    // the Figure-2 points under the transfer profile
    QScatterSeries* polish_ = nullptr;  // generations the Lamarckian polish acted
    std::vector<core::BaselineScore> baselines_;
    QTimer batch_;
    QLineSeries* fig2_ = nullptr;
    QScatterSeries* fig2Points_ = nullptr;
    QScatterSeries* edits_ = nullptr;
    std::vector<int> editGenerations_;
    QLineSeries* best_ = nullptr;
    QLineSeries* mean_ = nullptr;
    QLineSeries* paperStart_ = nullptr;
    QLineSeries* paperBest_ = nullptr;
    std::vector<QLineSeries*> baselineLines_;
    std::optional<Expectation> expectation_;
    QLineSeries* expectedMedian_ = nullptr;
    QLineSeries* expectedLow_ = nullptr;
    QLineSeries* expectedHigh_ = nullptr;
    QAreaSeries* expectedBand_ = nullptr;
    std::vector<std::pair<QLineSeries*, QGraphicsSimpleTextItem*>> referenceLabels_;
    QValueAxis* x_ = nullptr;
    QValueAxis* yPercent_ = nullptr;
    QValueAxis* yFitness_ = nullptr;
};

}  // namespace samuel::app
