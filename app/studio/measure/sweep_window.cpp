/// The sweep window: medians and interquartile bands of a sweep's Figure-2 curves.
#include "app/studio/measure/sweep_window.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <map>

#include "app/studio/common/chart_export.h"
#include "app/studio/common/window_size.h"
#include "core/resources.h"
#include "core/sweep/sweep_table.h"

namespace samuel::app {

namespace {

const QColor kColors[] = {QColor(30, 90, 200),  QColor(200, 60, 40),  QColor(30, 150, 60),
                          QColor(150, 60, 180), QColor(220, 140, 20), QColor(20, 150, 160)};

using Row = std::map<std::string, std::string>;

// The Figure-2 generations of a table's columns ("fig2_g5", "fig2_g5_median", ...).
std::vector<int> pointGenerations(const Row& row, const std::string& suffix) {
    std::vector<int> gens;
    for (const auto& [k, v] : row)
        if (k.rfind("fig2_g", 0) == 0 && k.size() > 6 + suffix.size() &&
            k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0) {
            const std::string g = k.substr(6, k.size() - 6 - suffix.size());
            if (g.find_first_not_of("0123456789") == std::string::npos)
                gens.push_back(std::stoi(g));
        }
    std::sort(gens.begin(), gens.end());
    return gens;
}

QString groupName(const Row& r) {
    const QString c = QString::fromStdString(r.at("configuration"));
    const QString o = QString::fromStdString(r.at("overrides"));
    return o.isEmpty() ? c : c + " (" + o + ")";
}

QString pct(const std::string& v) {
    return v.empty() ? QString("–") : QString::number(100 * std::stod(v), 'f', 1);
}

}  // namespace

SweepWindow::SweepWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
    setWindowTitle("Sweep");
    title_ = new QLabel;
    title_->setWordWrap(true);
    singlesBox_ = new QCheckBox("Single runs");
    singlesBox_->setToolTip("Each master seed's own curve beside the configuration's median");
    auto* exportButton = new QPushButton("Export…");
    view_ = new QChartView;
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setMinimumSize(480, 300);
    table_ = new QTableWidget;
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->setAlternatingRowColors(true);
    auto* top = new QHBoxLayout;
    top->addWidget(title_, 1);
    top->addWidget(singlesBox_);
    top->addWidget(exportButton);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(view_);
    split->addWidget(table_);
    split->setSizes({3, 2});
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(split, 1);
    connect(singlesBox_, &QCheckBox::toggled, this, &SweepWindow::setSingleRunsShown);
    connect(exportButton, &QPushButton::clicked, this, &SweepWindow::chooseExport);
    fitToScreen(this, QSize(1100, 760));
    redraw();
}

bool SweepWindow::openSweep(const QString& dir, QString* error) {
    const std::filesystem::path d = dir.toStdString();
    std::vector<Row> rows, summary;
    try {
        rows = core::readCsvTable(core::readTextFile(d / "sweep.csv"));
        summaryText_ = QString::fromStdString(core::readTextFile(d / "summary.csv"));
        summary = core::readCsvTable(summaryText_.toStdString());
        if (rows.empty()) throw std::runtime_error("sweep.csv: no finished run");
        for (const Row& r : rows)
            for (const char* k : {"run", "configuration", "overrides", "master_seed",
                                  "champion_generation", "champion_fresh", "champion_transfer"})
                if (!r.count(k)) throw std::runtime_error(std::string("sweep.csv: no column ") + k);
    } catch (const std::exception& e) {
        if (error) *error = dir + ": " + QString::fromStdString(e.what());
        return false;
    }
    dir_ = dir;
    groups_.clear();
    runs_.clear();
    for (const Row& s : summary) {
        Group g{groupName(s), std::stoi(s.at("runs")), {}, {}, {}, {}};
        if (s.count("champion_fresh_median")) g.freshMedian = pct(s.at("champion_fresh_median"));
        for (int gen : pointGenerations(s, "_median")) {
            const std::string k = "fig2_g" + std::to_string(gen);
            if (s.at(k + "_median").empty()) continue;
            g.median.append({double(gen), 100 * std::stod(s.at(k + "_median"))});
            g.q1.append({double(gen), 100 * std::stod(s.at(k + "_q1"))});
            g.q3.append({double(gen), 100 * std::stod(s.at(k + "_q3"))});
        }
        groups_.push_back(std::move(g));
    }
    std::vector<std::vector<QString>> cells;
    for (const Row& r : rows) {
        Run run{groupName(r), {}};
        for (int gen : pointGenerations(r, "")) {
            const std::string& v = r.at("fig2_g" + std::to_string(gen));
            if (!v.empty()) run.points.append({double(gen), 100 * std::stod(v)});
        }
        runs_.push_back(std::move(run));
        cells.push_back({QString::fromStdString(r.at("run")), groupName(r),
                         QString::fromStdString(r.at("master_seed")),
                         QString::fromStdString(r.at("champion_generation")),
                         pct(r.at("champion_fresh")), pct(r.at("champion_transfer"))});
    }
    fillTable(cells);
    title_->setText(QString("<b>%1</b> — %2 runs in %3 configurations: medians of the Figure-2 "
                            "points with their interquartile bands across master seeds")
                        .arg(QFileInfo(dir).fileName())
                        .arg(runs_.size())
                        .arg(groups_.size()));
    setWindowTitle("Sweep — " + QFileInfo(dir).fileName());
    redraw();
    return true;
}

void SweepWindow::fillTable(const std::vector<std::vector<QString>>& rows) {
    const QStringList heads{"Run",
                            "Configuration",
                            "Master seed",
                            "Champion from generation",
                            "Champion fresh %",
                            "Fresh under transfer profile %"};
    table_->clear();
    table_->setColumnCount(int(heads.size()));
    table_->setHorizontalHeaderLabels(heads);
    table_->setRowCount(int(rows.size()));
    for (int r = 0; r < int(rows.size()); ++r)
        for (int c = 0; c < int(rows[std::size_t(r)].size()); ++c) {
            auto* item = new QTableWidgetItem(rows[std::size_t(r)][std::size_t(c)]);
            if (c >= 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(r, c, item);
        }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setStretchLastSection(true);
}

void SweepWindow::setSingleRunsShown(bool on) {
    singles_ = on;
    {
        const QSignalBlocker block(singlesBox_);
        singlesBox_->setChecked(on);
    }
    redraw();
}

int SweepWindow::seriesCount() const {
    return int(view_->chart()->series().size());
}

void SweepWindow::redraw() {
    auto* chart = new QChart;
    chart->setTitle("Figure 2 across master seeds");
    chart->legend()->setAlignment(Qt::AlignBottom);
    auto* x = new QValueAxis;
    x->setTitleText("Generation");
    x->setLabelFormat("%d");
    auto* y = new QValueAxis;
    y->setTitleText("Success on the 200 test trials (%)");
    y->setRange(0, 100);
    y->setLabelFormat("%d");
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    double last = 1;
    auto add = [&](QAbstractSeries* s, bool inLegend) {
        chart->addSeries(s);
        s->attachAxis(x);
        s->attachAxis(y);
        for (QLegendMarker* m : chart->legend()->markers(s)) m->setVisible(inLegend);
    };
    for (std::size_t i = 0; i < groups_.size(); ++i) {
        const Group& g = groups_[i];
        const QColor c = kColors[i % std::size(kColors)];
        if (!g.median.isEmpty()) last = std::max(last, g.median.back().x());
        auto* lo = new QLineSeries(chart);
        auto* hi = new QLineSeries(chart);
        lo->replace(g.q1);
        hi->replace(g.q3);
        auto* band = new QAreaSeries(hi, lo);
        band->setName(QString("%1: IQR").arg(g.name));
        band->setColor(QColor(c.red(), c.green(), c.blue(), 50));
        band->setBorderColor(QColor(c.red(), c.green(), c.blue(), 90));
        add(band, false);
        for (const Run& r : runs_) {
            if (!singles_ || r.group != g.name) continue;
            auto* s = new QLineSeries;
            s->replace(r.points);
            s->setPen(QPen(QColor(c.red(), c.green(), c.blue(), 110), 1.0));
            add(s, false);
        }
        auto* med = new QLineSeries;
        med->setName(QString("%1 — median of %2 (champions %3 % fresh)")
                         .arg(g.name)
                         .arg(g.runs)
                         .arg(g.freshMedian));
        med->replace(g.median);
        med->setPen(QPen(c, 2.6));
        med->setPointsVisible(true);
        add(med, true);
    }
    x->setRange(0, last);
    x->setTickType(QValueAxis::TicksDynamic);  // 0, 10, 20 ...: generations, not fractions
    x->setTickAnchor(0);
    x->setTickInterval(last > 20 ? 10 : last > 10 ? 5 : 1);
    QChart* old = view_->chart();
    view_->setChart(chart);  // the view takes the new chart and lets go of the old
    delete old;
}

bool SweepWindow::exportImage(const QString& path) {
    return exportWidgetImage(view_, path, "Samuel Studio: sweep");
}

bool SweepWindow::exportCsv(const QString& path) const {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    const QByteArray b = summaryText_.toUtf8();
    return f.write(b) == b.size();
}

void SweepWindow::chooseExport() {
    askAndExport(
        this, "Export sweep", "sweep.png", [this](const QString& p) { return exportImage(p); },
        [this](const QString& p) { return exportCsv(p); });
}

}  // namespace samuel::app
