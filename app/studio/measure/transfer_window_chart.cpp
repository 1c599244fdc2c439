// The transfer view's chart, table and exports.
#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QTableWidget>
#include <QValueAxis>

#include "app/studio/common/chart_export.h"
#include "app/studio/measure/transfer_window.h"

namespace samuel::app {

namespace {

QString pct(double rate) {
    return QString::number(100 * rate, 'f', 1);
}

QString span(const core::Interval& i) {
    return QString("%1 to %2").arg(100 * i.lo, 0, 'f', 1).arg(100 * i.hi, 0, 'f', 1);
}

QString pValue(double p) {
    return p < 1e-4 ? QString::number(p, 'e', 1) : QString::number(p, 'g', 3);
}

const QStringList kHeader = {"Profile",       "Success %", "Wilson 95 %",
                             "Collisions",    "Timeouts",  "Paired difference (points)",
                             "Newcombe 95 %", "McNemar p"};

}  // namespace

// One row per profile: its figures, and after the first its paired difference to the first.
static std::vector<QStringList> tableRows(const std::vector<core::ProfileTrials>& runs) {
    std::vector<QStringList> rows;
    const auto paired = core::compareWithFirst(runs);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const core::ProfileTrials& r = runs[i];
        QStringList row = {QString::fromStdString(r.profile), pct(r.summary.successRate()),
                           span(r.wilson95()), QString::number(r.summary.collisions),
                           QString::number(r.summary.timeouts)};
        if (i == 0) {
            row << "(reference)"
                << ""
                << "";
        } else {
            const core::PairedComparison& c = paired[i - 1];
            row << QString::asprintf("%+.1f", 100 * c.table.difference()) << span(c.newcombe95)
                << pValue(c.mcnemarP);
        }
        rows.push_back(row);
    }
    return rows;
}

void TransferWindow::redraw() {
    auto* chart = new QChart;
    chart->setTitle(label_.isEmpty() ? "Transfer: success on the same trials per profile"
                                     : "Transfer of " + label_ + ": success on the same trials");
    chart->legend()->hide();
    auto* bars = new QBarSeries;
    auto* set = new QBarSet("success %");
    set->setColor(QColor(70, 120, 200));
    QStringList categories;
    for (const core::ProfileTrials& r : runs_) {
        *set << 100 * r.summary.successRate();
        categories << QString::fromStdString(r.profile);
    }
    bars->append(set);
    bars->setLabelsVisible(true);
    bars->setLabelsPosition(QAbstractBarSeries::LabelsInsideBase);
    bars->setLabelsFormat("@value %");
    set->setLabelColor(Qt::white);
    chart->addSeries(bars);
    auto* x = new QBarCategoryAxis;
    x->append(categories.isEmpty() ? QStringList{"(not measured)"} : categories);
    auto* y = new QValueAxis;
    y->setRange(0, 100);
    y->setTitleText("success % (whiskers: Wilson 95 %)");
    y->setLabelFormat("%d");
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    bars->attachAxis(x);
    bars->attachAxis(y);
    // Each interval as a whisker over its bar: a vertical line with short caps.
    for (std::size_t i = 0; i < runs_.size(); ++i) {
        const core::Interval w = runs_[i].wilson95();
        const double c = double(i), cap = 0.08;
        auto* whisker = new QLineSeries;
        whisker->setPen(QPen(QColor(20, 20, 20), 2));
        whisker->append({{c - cap, 100 * w.lo},
                         {c + cap, 100 * w.lo},
                         {c, 100 * w.lo},
                         {c, 100 * w.hi},
                         {c - cap, 100 * w.hi},
                         {c + cap, 100 * w.hi}});
        chart->addSeries(whisker);
        whisker->attachAxis(x);
        whisker->attachAxis(y);
    }
    QChart* old = view_->chart();
    view_->setChart(chart);
    delete old;  // setChart does not delete the chart it replaces

    const auto rows = tableRows(runs_);
    table_->clear();
    table_->setColumnCount(int(kHeader.size()));
    table_->setHorizontalHeaderLabels(kHeader);
    table_->setRowCount(int(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r)
        for (int c = 0; c < rows[r].size(); ++c)
            table_->setItem(int(r), c, new QTableWidgetItem(rows[r][c]));
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setStretchLastSection(true);
}

QString TransferWindow::csvText() const {
    QString out =
        "subject,profile,trials,success_rate,wilson_lo,wilson_hi,collisions,timeouts,"
        "versus,difference,newcombe_lo,newcombe_hi,mcnemar_p\n";
    const auto paired = core::compareWithFirst(runs_);
    QString subject = label_;
    subject.replace('"', "'");
    for (std::size_t i = 0; i < runs_.size(); ++i) {
        const core::ProfileTrials& r = runs_[i];
        const core::Interval w = r.wilson95();
        out += QString("\"%1\",%2,%3,%4,%5,%6,%7,%8")
                   .arg(subject, QString::fromStdString(r.profile))
                   .arg(r.summary.trials)
                   .arg(r.summary.successRate(), 0, 'g', 6)
                   .arg(w.lo, 0, 'g', 6)
                   .arg(w.hi, 0, 'g', 6)
                   .arg(r.summary.collisions)
                   .arg(r.summary.timeouts);
        if (i == 0) {
            out += ",,,,,\n";
            continue;
        }
        const core::PairedComparison& c = paired[i - 1];
        out += QString(",%1,%2,%3,%4,%5\n")
                   .arg(QString::fromStdString(c.versus))
                   .arg(c.table.difference(), 0, 'g', 6)
                   .arg(c.newcombe95.lo, 0, 'g', 6)
                   .arg(c.newcombe95.hi, 0, 'g', 6)
                   .arg(c.mcnemarP, 0, 'g', 6);
    }
    return out;
}

bool TransferWindow::exportCsv(const QString& path) const {
    QFile f(path);
    if (runs_.empty() || !f.open(QIODevice::WriteOnly | QIODevice::Text)) return false;
    return f.write(csvText().toUtf8()) >= 0;
}

bool TransferWindow::exportImage(const QString& path) {
    return exportWidgetImage(view_, path, "Samuel Studio: transfer");
}

void TransferWindow::chooseExport() {
    if (runs_.empty()) {
        note_->setText("Nothing to export yet: measure first.");
        return;
    }
    askAndExport(
        this, "Export transfer", "transfer.png",
        [this](const QString& p) { return exportImage(p); },
        [this](const QString& p) { return exportCsv(p); });
}

}  // namespace samuel::app
