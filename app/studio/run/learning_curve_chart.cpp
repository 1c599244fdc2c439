// The Figure-2 chart: points, fitness lines, overlays, baselines, export.
#include "app/studio/run/learning_curve_chart.h"

#include <QAreaSeries>
#include <QFile>
#include <QFontMetrics>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QToolTip>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "app/studio/common/chart_export.h"
#include "app/studio/common/chart_lines.h"
#include "core/learn/run/run_directory.h"

namespace samuel::app {

namespace {
const char* kPaperTip =
    "Schultz & Grefenstette's Figure 2: one learning curve of SAMUEL in NRL's Nomad 200 "
    "simulator, 72.5 % at generation 0 and 93.5 % at generation 50. The shaded band, when "
    "shown, is this experiment measured here over ten master seeds.";
const QString kTitle = "Learning curve (Figure 2)";
}  // namespace

LearningCurveChart::LearningCurveChart(QWidget* parent) : QChartView(parent) {
    auto* chart = new QChart;
    chart->setTitle(kTitle);
    chart->setToolTip(kPaperTip);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignBottom);
    makeSeries();
    addToChart(chart);
    connect(chart, &QChart::plotAreaChanged, this, [this] { placeReferenceLabels(); });
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(320, 180);

    connectHovers();
    batch_.setSingleShot(true);
    batch_.setInterval(40);
    connect(&batch_, &QTimer::timeout, this, &LearningCurveChart::redraw);
    redraw();
}

void LearningCurveChart::makeSeries() {
    // Short legend names: the chart shares the window's width with the population table.
    fig2_ = chartLine("Figure 2: success (%)", QColor(30, 90, 200), 2.6);
    fig2_->setProperty("shortName", "Fig. 2 %");
    fig2Points_ = new QScatterSeries;
    fig2Points_->setMarkerSize(8);
    fig2Points_->setColor(QColor(30, 90, 200));
    fig2Points_->setBorderColor(Qt::white);
    best_ = chartLine("Best fitness", QColor(220, 120, 30), 1.6);
    best_->setProperty("shortName", "Best");
    mean_ = chartLine("Mean fitness", QColor(140, 140, 140), 1.4);
    mean_->setProperty("shortName", "Mean");
    paperStart_ = chartLine("Paper 72.5 %", QColor(30, 90, 200, 150), 1.3, Qt::DashLine);
    paperBest_ = chartLine("Paper 93.5 %", QColor(30, 150, 60, 170), 1.3, Qt::DashLine);
    // What this experiment does here, over master seeds: the median and the quartiles.
    expectedLow_ = new QLineSeries(this);
    expectedHigh_ = new QLineSeries(this);
    expectedBand_ = new QAreaSeries(expectedHigh_, expectedLow_);
    expectedBand_->setName("Measured here: median and IQR");
    expectedBand_->setProperty("shortName", "Measured");
    expectedBand_->setColor(QColor(30, 90, 200, 60));
    expectedBand_->setBorderColor(QColor(30, 90, 200, 90));
    expectedMedian_ = chartLine("Measured median", QColor(30, 90, 200, 120), 1.2, Qt::DotLine);
    reality_ = chartLine("Same trials under reality (%)", QColor(200, 60, 40), 1.8, Qt::DashLine);
    reality_->setProperty("shortName", "Reality %");
    polish_ = new QScatterSeries;
    polish_->setName("Polished");
    polish_->setProperty("shortName", "Polish");
    polish_->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    polish_->setMarkerSize(10);
    polish_->setColor(QColor(20, 150, 140));
    polish_->setBorderColor(Qt::white);
    // Generations where a person put an edited rule set into the run: a mark on the top edge.
    edits_ = new QScatterSeries;
    edits_->setName("Edited by hand");
    edits_->setProperty("shortName", "Edited");
    edits_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    edits_->setMarkerSize(9);
    edits_->setColor(QColor(200, 40, 120));
    edits_->setBorderColor(Qt::white);
}

// The series on their axes; the legend shows the lines, not their marks or the references.
void LearningCurveChart::addToChart(QChart* chart) {
    for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{
             expectedBand_, expectedMedian_, fig2_, fig2Points_, reality_, best_, mean_,
             paperStart_, paperBest_, edits_, polish_})
        chart->addSeries(s);
    x_ = new QValueAxis;
    x_->setTitleText("Generation");
    x_->setLabelFormat("%d");
    yPercent_ = new QValueAxis;
    yPercent_->setTitleText("Success rate (%)");
    yPercent_->setRange(0, 100);
    yPercent_->setLabelFormat("%d");
    yFitness_ = new QValueAxis;
    yFitness_->setTitleText("Fitness (mean payoff)");
    yFitness_->setRange(0, 1);
    chart->addAxis(x_, Qt::AlignBottom);
    chart->addAxis(yPercent_, Qt::AlignLeft);
    chart->addAxis(yFitness_, Qt::AlignRight);
    for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{
             expectedBand_, expectedMedian_, fig2_, fig2Points_, reality_, paperStart_, paperBest_,
             edits_, polish_}) {
        s->attachAxis(x_);
        s->attachAxis(yPercent_);
    }
    for (QAbstractSeries* s : {best_, mean_}) {
        s->attachAxis(x_);
        s->attachAxis(yFitness_);
    }
    // The scatter duplicates the line's legend entry.
    chart->legend()->markers(fig2Points_).first()->setVisible(false);
    chart->legend()->markers(edits_).first()->setVisible(false);
    chart->legend()->markers(polish_).first()->setVisible(false);
    chart->legend()->markers(reality_).first()->setVisible(false);
    // Reference lines are named where they are drawn, not in the legend.
    for (QAbstractSeries* s :
         std::initializer_list<QAbstractSeries*>{paperStart_, paperBest_, expectedMedian_})
        chart->legend()->markers(s).first()->setVisible(false);
    referenceLabels_.push_back(
        {paperBest_, referenceLabel(chart, paperBest_, "paper, gen. 50: 93.5 %", kPaperTip)});
    referenceLabels_.push_back(
        {paperStart_, referenceLabel(chart, paperStart_, "paper, gen. 0: 72.5 %", kPaperTip)});
}

void LearningCurveChart::connectHovers() {
    auto hover = [this](const QString& what) {
        return [this, what](const QPointF& p, bool state) {
            if (state)
                QToolTip::showText(QCursor::pos(),
                                   QString("generation %1\n%2 %3")
                                       .arg(qRound(p.x()))
                                       .arg(what)
                                       .arg(p.y(), 0, 'f', what.endsWith('%') ? 1 : 3));
            else
                QToolTip::hideText();
        };
    };
    connect(fig2Points_, &QScatterSeries::hovered, this, hover("success %"));
    connect(fig2_, &QLineSeries::hovered, this, hover("success %"));
    connect(reality_, &QLineSeries::hovered, this, hover("under reality %"));
    connect(polish_, &QScatterSeries::hovered, this, [](const QPointF& p, bool state) {
        if (state)
            QToolTip::showText(QCursor::pos(),
                               QString("generation %1: the Lamarckian polish worked on the "
                                       "fittest members, or the best of its pick (curve.csv: "
                                       "polished)")
                                   .arg(qRound(p.x())));
        else
            QToolTip::hideText();
    });
    connect(best_, &QLineSeries::hovered, this, hover("best fitness"));
    connect(mean_, &QLineSeries::hovered, this, hover("mean fitness"));
    connect(expectedBand_, &QAreaSeries::hovered, this, [this](const QPointF&, bool state) {
        if (state)
            QToolTip::showText(QCursor::pos(), expectedBand_->property("tip").toString());
        else
            QToolTip::hideText();
    });
}

void LearningCurveChart::setCurve(const std::vector<core::GenerationRecord>& curve,
                                  int generations) {
    curve_ = curve;
    generations_ = generations;
    redraw();
}

void LearningCurveChart::addRecord(const core::GenerationRecord& r, int generations) {
    curve_.push_back(r);
    generations_ = generations;
    if (!batch_.isActive()) batch_.start();
}

void LearningCurveChart::setBaselinesShown(bool on) {
    showBaselines_ = on;
    redraw();
}

void LearningCurveChart::setPaperOverlay(bool on) {
    overlay_ = on;
    redraw();
}

int LearningCurveChart::figurePointCount() const {
    return static_cast<int>(fig2Points_->count());
}

void LearningCurveChart::resizeEvent(QResizeEvent* e) {
    QChartView::resizeEvent(e);
    updateLegendNames();
}

void LearningCurveChart::updateLegendNames() {
    // Full names when the legend's row holds them all, else short ones (full on hover).
    // The legend gives its entries equal widths: the widest decides. Its entries are the
    // run's own series (reference lines are named where they are drawn).
    const QFontMetrics fm(chart()->legend()->font());
    std::vector<QAbstractSeries*> entries{fig2_, best_, mean_};
    if (!editGenerations_.empty()) entries.push_back(edits_);
    if (reality_->count() > 0) entries.push_back(reality_);
    if (polish_->count() > 0) entries.push_back(polish_);
    if (expectation_) entries.push_back(expectedBand_);
    for (QAbstractSeries* s : chart()->series())
        if (s->property("shortName").isValid() && !s->property("fullName").isValid())
            s->setProperty("fullName", s->name());
    int widest = 0;
    for (QAbstractSeries* s : entries) {
        widest = std::max(widest, fm.horizontalAdvance(s->property("fullName").toString()) +
                                      3 * fm.height());  // the marker and the spacing
    }
    const bool narrow = int(entries.size()) * widest > width() - 24;
    // The axis titles run along the chart's height: short ones when the full ones do not fit.
    const bool low = fm.horizontalAdvance("Fitness (mean payoff)") > height() - 120;
    if (yPercent_ && yFitness_) {
        yPercent_->setTitleText(low ? "Success (%)" : "Success rate (%)");
        yFitness_->setTitleText(low ? "Fitness" : "Fitness (mean payoff)");
    }
    for (QAbstractSeries* s : chart()->series())
        if (s->property("shortName").isValid())
            s->setName(s->property(narrow ? "shortName" : "fullName").toString());
}

void LearningCurveChart::setInterventions(const std::vector<int>& generations) {
    editGenerations_ = generations;
    redraw();
}

void LearningCurveChart::markIntervention(int generation) {
    editGenerations_.push_back(generation);
    redraw();
}

QString LearningCurveChart::belowStartNote() const {
    return QString::fromStdString(core::RunDirectory::belowStartLine(curve_, testTrials_));
}

void LearningCurveChart::redraw() {
    batch_.stop();
    QList<QPointF> fig, best, mean;
    QList<QPointF> reality, polished;
    for (const auto& r : curve_) {
        if (r.checkpoint) fig.append({double(r.generation), 100 * r.test200SuccessRate});
        if (r.checkpoint && r.reality200SuccessRate >= 0 && showTransfer_)
            reality.append({double(r.generation), 100 * r.reality200SuccessRate});
        // Along the foot of the plot, clear of the reference lines' labels at the top.
        if (r.polished > 0) polished.append({double(r.generation), 4.0});
        best.append({double(r.generation), r.bestFitness});
        mean.append({double(r.generation), r.meanFitness});
    }
    // Whole-list replace: one repaint per batch, not one per point.
    fig2_->replace(fig);
    fig2Points_->replace(fig);
    QList<QPointF> edits;
    for (int g : editGenerations_) edits.append({double(g), 98.0});
    edits_->replace(edits);
    for (auto* m : chart()->legend()->markers(edits_)) m->setVisible(!edits.isEmpty());
    reality_->replace(reality);
    for (auto* m : chart()->legend()->markers(reality_)) m->setVisible(!reality.isEmpty());
    polish_->replace(polished);
    for (auto* m : chart()->legend()->markers(polish_)) m->setVisible(!polished.isEmpty());
    best_->replace(best);
    mean_->replace(mean);
    // What run.log says when the point has fallen below generation 0's, under the title.
    const QString below = belowStartNote();
    chart()->setTitle(below.isEmpty()
                          ? kTitle
                          : kTitle + "<br><span style='color:#b00020; font-size:small'>" +
                                QString(below).replace(" (", "<br>(") + "</span>");
    const double gx = std::max(generations_, 1);
    // Room of about half a point's marker at each end, so a mark at generation 0 or at the
    // last one is drawn whole; ticks stay on round generations.
    x_->setTickType(QValueAxis::TicksDynamic);
    x_->setTickAnchor(0);
    x_->setTickInterval(std::max(1.0, std::ceil(gx / 10)));
    const double x0 = -gx / 80, x1 = gx + gx / 80;
    x_->setRange(x0, x1);
    // Reference lines across the whole plot, margins included.
    paperStart_->replace(overlay_ ? QList<QPointF>{{x0, 72.5}, {x1, 72.5}} : QList<QPointF>{});
    paperBest_->replace(overlay_ ? QList<QPointF>{{x0, 93.5}, {x1, 93.5}} : QList<QPointF>{});
    paperStart_->setVisible(overlay_);
    paperBest_->setVisible(overlay_);
    for (std::size_t i = 0; i < baselineLines_.size(); ++i) {
        const double y = 100 * baselines_[i].summary.successRate();
        baselineLines_[i]->replace(showBaselines_ ? QList<QPointF>{{x0, y}, {x1, y}}
                                                  : QList<QPointF>{});
        baselineLines_[i]->setVisible(showBaselines_);
    }
    updateLegendNames();
    placeReferenceLabels();
}

void LearningCurveChart::setTransferShown(bool on) {
    showTransfer_ = on;
    redraw();
}

int LearningCurveChart::transferPointCount() const {
    return int(reality_->count());
}

QList<int> LearningCurveChart::polishGenerations() const {
    QList<int> out;
    for (const QPointF& p : polish_->points()) out << int(p.x());
    return out;
}

bool LearningCurveChart::exportImage(const QString& path, QSize size, double scale) {
    redraw();
    return exportWidgetImage(this, path, "Samuel Studio learning curve", size, scale);
}

bool LearningCurveChart::exportCsv(const QString& path) const {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    const std::string csv = core::RunDirectory::curveCsv(curve_);
    return f.write(csv.data(), qint64(csv.size())) == qint64(csv.size());
}

}  // namespace samuel::app
