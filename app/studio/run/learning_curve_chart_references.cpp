// The Figure-2 chart's references: the hand-coded baselines, the measured band, and the
// labels that name reference lines where they are drawn.
#include <QAreaSeries>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QLegendMarker>
#include <QLineSeries>
#include <QToolTip>
#include <QValueAxis>
#include <algorithm>

#include "app/studio/common/chart_lines.h"
#include "app/studio/run/learning_curve_chart.h"

namespace samuel::app {

QLineSeries* chartLine(const QString& name, const QColor& c, qreal width, Qt::PenStyle style) {
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(c, width, style);
    pen.setCapStyle(Qt::RoundCap);
    s->setPen(pen);
    return s;
}

// A reference line's name, drawn beside it in its colour (placeReferenceLabels() puts it).
QGraphicsSimpleTextItem* referenceLabel(QChart* chart, QLineSeries* s, const QString& text,
                                        const QString& tip) {
    // On a pale plate, so the lines it sits among do not run through its letters.
    auto* plate = new QGraphicsRectItem(chart);
    plate->setBrush(QColor(255, 255, 255, 215));
    plate->setPen(Qt::NoPen);
    plate->setZValue(10);
    plate->hide();
    auto* t = new QGraphicsSimpleTextItem(text, plate);
    QColor c = s->pen().color();
    c.setAlpha(255);
    t->setBrush(c.darker(115));
    QFont f = t->font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    t->setFont(f);
    t->setToolTip(tip);
    plate->setRect(t->boundingRect().adjusted(-2, 0, 2, 0));
    return t;
}

void LearningCurveChart::setBaselines(const std::vector<core::BaselineScore>& baselines) {
    baselines_ = baselines;
    // The old lines go, and their labels with them.
    std::erase_if(referenceLabels_, [this](const auto& l) {
        if (std::find(baselineLines_.begin(), baselineLines_.end(), l.first) ==
            baselineLines_.end())
            return false;
        delete l.second->parentItem();  // the plate, and the text on it
        return true;
    });
    for (QLineSeries* s : baselineLines_) {
        chart()->removeSeries(s);
        delete s;
    }
    baselineLines_.clear();
    const QColor colours[] = {QColor(130, 60, 170, 190), QColor(0, 130, 130, 190)};
    const Qt::PenStyle styles[] = {Qt::DotLine, Qt::DashDotLine};
    for (std::size_t i = 0; i < baselines_.size(); ++i) {
        const auto& b = baselines_[i];
        const double rate = 100 * b.summary.successRate();
        const QString name = b.name == "gap"          ? "gap seeker"
                             : b.name == "side-aware" ? "side-aware"
                                                      : QString::fromStdString(b.name);
        const QString sees = b.name == "gap" ? "reads the whole sonar ring"
                                             : "reads the virtual sensors, like rules";
        auto* s = chartLine(QString("%1 %2 %").arg(name).arg(rate, 0, 'f', 1), colours[i % 2], 1.5,
                            styles[i % 2]);
        const int trials = b.summary.trials;
        const QString id = QString::fromStdString(b.name);
        const QString tip = QString(
                                "Hand-coded baseline '%1' (%2):\n%3 % success on "
                                "the %4 test trials of the Figure-2 points")
                                .arg(id, sees)
                                .arg(rate, 0, 'f', 1)
                                .arg(trials);
        connect(s, &QLineSeries::hovered, this, [tip](const QPointF&, bool state) {
            if (state)
                QToolTip::showText(QCursor::pos(), tip);
            else
                QToolTip::hideText();
        });
        chart()->addSeries(s);
        s->attachAxis(x_);
        s->attachAxis(yPercent_);
        for (auto* m : chart()->legend()->markers(s)) m->setVisible(false);
        baselineLines_.push_back(s);
        referenceLabels_.push_back(
            {s,
             referenceLabel(chart(), s, QString("%1: %2 %").arg(name).arg(rate, 0, 'f', 1), tip)});
    }
    redraw();
}

void LearningCurveChart::setExpectation(const std::optional<Expectation>& x) {
    expectation_ = x;
    QList<QPointF> low, high, median;
    if (x)
        for (const Expectation::Point& p : x->band) {
            low.append({double(p.generation), 100 * p.q1});
            high.append({double(p.generation), 100 * p.q3});
            median.append({double(p.generation), 100 * p.median});
        }
    expectedLow_->replace(low);
    expectedHigh_->replace(high);
    expectedMedian_->replace(median);
    expectedBand_->setVisible(bool(x));
    expectedMedian_->setVisible(bool(x));
    for (auto* m : chart()->legend()->markers(expectedBand_)) m->setVisible(bool(x));
    for (auto* m : chart()->legend()->markers(expectedMedian_)) m->setVisible(false);
    if (x) {
        const QString name = QString("Measured here: median and IQR of %1 runs").arg(x->runs);
        expectedBand_->setName(name);
        expectedBand_->setProperty("fullName", name);
        expectedBand_->setProperty(
            "tip", QString("%1 measured over master seeds 1–%2 (%3): the median and the "
                           "quartiles of the Figure-2 points; the champions' median on fresh "
                           "trials %4 %")
                       .arg(x->experimentFile)
                       .arg(x->runs)
                       .arg(x->command)
                       .arg(100 * x->championMedian, 0, 'f', 1));
    }
    updateLegendNames();
}

QStringList LearningCurveChart::referenceLabels() const {
    QStringList out;
    for (const auto& [s, item] : referenceLabels_)
        if (item->parentItem()->isVisible()) out << item->text();
    return out;
}

void LearningCurveChart::placeReferenceLabels() {
    const QRectF area = chart()->plotArea();
    std::vector<std::pair<double, QGraphicsSimpleTextItem*>> shown;  // the line's y, label
    for (const auto& [s, item] : referenceLabels_) {
        if (!s->isVisible() || s->count() == 0) {
            item->parentItem()->hide();
            continue;
        }
        shown.push_back({chart()->mapToPosition(s->at(s->count() - 1), s).y(), item});
    }
    std::sort(shown.begin(), shown.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    // Each label sits just above its line, or below the label above it when they would
    // overlap; it is right-aligned in the plot.
    double free = area.top();
    for (const auto& [y, item] : shown) {
        const QRectF r = item->boundingRect();
        const double top = std::max(y - r.height(), free);
        item->parentItem()->setPos(area.right() - r.width() - 6, top);
        item->parentItem()->show();
        free = top + r.height();
    }
}

}  // namespace samuel::app
