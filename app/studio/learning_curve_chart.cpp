#include "app/studio/learning_curve_chart.h"

#include <QFile>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QSvgGenerator>
#include <QToolTip>
#include <QValueAxis>

#include "learn/run_directory.h"

namespace samuel::app {

namespace {
QLineSeries* line(const QString& name, const QColor& c, qreal width,
                  Qt::PenStyle style = Qt::SolidLine) {
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(c, width, style);
    pen.setCapStyle(Qt::RoundCap);
    s->setPen(pen);
    return s;
}
}  // namespace

LearningCurveChart::LearningCurveChart(QWidget* parent) : QChartView(parent) {
    auto* chart = new QChart;
    chart->setTitle("Learning curve (Figure 2)");
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignBottom);
    fig2_ = line("Success of the checkpoint's best, 200 trials (%)", QColor(30, 90, 200), 2.6);
    fig2Points_ = new QScatterSeries;
    fig2Points_->setMarkerSize(8);
    fig2Points_->setColor(QColor(30, 90, 200));
    fig2Points_->setBorderColor(Qt::white);
    best_ = line("Best fitness", QColor(220, 120, 30), 1.6);
    mean_ = line("Mean fitness", QColor(140, 140, 140), 1.4);
    paperStart_ = line("Paper: 72.5 % start", QColor(30, 90, 200, 110), 1.2, Qt::DashLine);
    paperBest_ = line("Paper: 93.5 % best", QColor(30, 150, 60, 140), 1.2, Qt::DashLine);
    for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{
             fig2_, fig2Points_, best_, mean_, paperStart_, paperBest_})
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
    for (QAbstractSeries* s :
         std::initializer_list<QAbstractSeries*>{fig2_, fig2Points_, paperStart_, paperBest_}) {
        s->attachAxis(x_);
        s->attachAxis(yPercent_);
    }
    for (QAbstractSeries* s : {best_, mean_}) {
        s->attachAxis(x_);
        s->attachAxis(yFitness_);
    }
    // The scatter duplicates the line's legend entry.
    chart->legend()->markers(fig2Points_).first()->setVisible(false);
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(360, 260);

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
    connect(best_, &QLineSeries::hovered, this, hover("best fitness"));
    connect(mean_, &QLineSeries::hovered, this, hover("mean fitness"));

    batch_.setSingleShot(true);
    batch_.setInterval(40);
    connect(&batch_, &QTimer::timeout, this, &LearningCurveChart::redraw);
    redraw();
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

void LearningCurveChart::setPaperOverlay(bool on) {
    overlay_ = on;
    redraw();
}

int LearningCurveChart::figurePointCount() const {
    return static_cast<int>(fig2Points_->count());
}

void LearningCurveChart::redraw() {
    batch_.stop();
    QList<QPointF> fig, best, mean;
    for (const auto& r : curve_) {
        if (r.checkpoint) fig.append({double(r.generation), 100 * r.test200SuccessRate});
        best.append({double(r.generation), r.bestFitness});
        mean.append({double(r.generation), r.meanFitness});
    }
    // Whole-list replace: one repaint per batch, not one per point.
    fig2_->replace(fig);
    fig2Points_->replace(fig);
    best_->replace(best);
    mean_->replace(mean);
    const double gx = std::max(generations_, 1);
    x_->setRange(0, gx);
    x_->setTickCount(std::min(11, generations_ + 1));
    paperStart_->replace(overlay_ ? QList<QPointF>{{0, 72.5}, {gx, 72.5}} : QList<QPointF>{});
    paperBest_->replace(overlay_ ? QList<QPointF>{{0, 93.5}, {gx, 93.5}} : QList<QPointF>{});
    paperStart_->setVisible(overlay_);
    paperBest_->setVisible(overlay_);
    for (auto* s : {paperStart_, paperBest_})
        for (auto* m : chart()->legend()->markers(s)) m->setVisible(overlay_);
}

bool LearningCurveChart::exportImage(const QString& path) {
    redraw();
    if (path.endsWith(".svg", Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size());
        svg.setViewBox(rect());
        svg.setTitle("Samuel Studio learning curve");
        QPainter p(&svg);
        render(&p);
        return p.end();
    }
    return grab().save(path);
}

bool LearningCurveChart::exportCsv(const QString& path) const {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    const std::string csv = core::RunDirectory::curveCsv(curve_);
    return f.write(csv.data(), qint64(csv.size())) == qint64(csv.size());
}

}  // namespace samuel::app
