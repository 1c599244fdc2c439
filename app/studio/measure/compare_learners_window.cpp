/// The learner comparison window: Figure-2 curves of run directories on one chart.
#include "app/studio/measure/compare_learners_window.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QListWidget>
#include <QLogValueAxis>
#include <QPushButton>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <nlohmann/json.hpp>

#include "app/studio/common/chart_export.h"
#include "app/studio/common/notice.h"
#include "app/studio/common/window_size.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"

namespace samuel::app {

namespace {

const QColor kColors[] = {QColor(30, 90, 200),   QColor(200, 60, 40),  QColor(30, 150, 60),
                          QColor(150, 60, 180),  QColor(220, 140, 20), QColor(20, 150, 160),
                          QColor(120, 120, 120), QColor(190, 40, 120)};

QString learnerTitle(const QString& learner) {
    return learner == "cmaes-mlp" ? "CMA-ES MLP" : "SAMUEL";
}

}  // namespace

ComparedRun readComparedRun(const QString& dir) {
    const std::filesystem::path d = dir.toStdString();
    ComparedRun run;
    run.dir = dir;
    const nlohmann::json e = core::readJsonFile(d / "experiment.json");
    if (!e.is_object())
        throw std::runtime_error(dir.toStdString() + "/experiment.json: not an object");
    run.learner = QString::fromStdString(e.value("learner", std::string("samuel")));
    std::string extra;
    if (e.contains("reference") && e["reference"].is_object())
        extra = ", " + e["reference"].value("inputs", std::string("virtual")) + " inputs";
    run.label = QString("%1 (%2%3, seed %4)")
                    .arg(QString::fromStdString(e.value("name", std::string("run"))))
                    .arg(learnerTitle(run.learner))
                    .arg(QString::fromStdString(extra))
                    .arg(e.value("master_seed", 0ULL));
    run.shortLabel = QString("%1 · %2")
                         .arg(QString::fromStdString(e.value("name", std::string("run"))))
                         .arg(learnerTitle(run.learner));
    run.masterSeed = e.value("master_seed", 0ULL);
    if (e.contains("protocol") && e["protocol"].is_object())
        run.testTrials = e["protocol"].value("final_trials", 200);
    try {
        run.curve = core::RunDirectory::curveFromCsv(core::readTextFile(d / "curve.csv"));
    } catch (const std::exception& ex) {
        throw std::runtime_error(dir.toStdString() + "/" + ex.what());
    }
    if (std::filesystem::exists(d / "summary.json")) {
        const nlohmann::json s = core::readJsonFile(d / "summary.json");
        if (s.contains("champion") && s["champion"].contains("fresh_success_rate"))
            run.freshRate = s["champion"]["fresh_success_rate"].get<double>();
    }
    return run;
}

QString CompareLearnersWindow::hintText() const {
    // The same test trials only when the runs share the master seed and the trial count.
    bool same = true;
    for (const ComparedRun& r : runs_)
        same &=
            r.masterSeed == runs_.front().masterSeed && r.testTrials == runs_.front().testTrials;
    const QString trials = runs_.empty() ? QString("its test trials")
                           : same
                               ? QString("the same %1 test trials").arg(runs_.front().testTrials)
                               : QString(
                                     "its own run's test trials (the master seeds or trial counts "
                                     "differ, so the layouts do too)");
    return "Each line is a run's Figure-2 curve: the success of its tested rule set or policy on " +
           trials +
           ". Episodes count every training episode the learner used, so learners meet at equal "
           "cost.";
}

CompareLearnersWindow::CompareLearnersWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
    setWindowTitle("Compare learners");
    auto* add = new QPushButton("Add run…");
    add->setToolTip("Add a run directory written by samuel learn or the studio");
    auto* remove = new QPushButton("Remove");
    auto* exportButton = new QPushButton("Export…");
    axisBox_ = new QComboBox;
    axisBox_->addItem("x: training episodes (log)");
    axisBox_->addItem("x: generations");
    list_ = new QListWidget;
    list_->setMinimumWidth(300);
    list_->setWordWrap(true);
    list_->setSpacing(3);
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    hint_->setText(hintText());
    auto* side = new QVBoxLayout;
    side->addWidget(list_, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(add);
    buttons->addWidget(remove);
    side->addLayout(buttons);
    side->addWidget(axisBox_);
    side->addWidget(exportButton);
    side->addWidget(hint_);
    view_ = new QChartView;
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setMinimumSize(480, 320);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(side);
    layout->addWidget(view_, 1);
    connect(add, &QPushButton::clicked, this, &CompareLearnersWindow::chooseRuns);
    connect(remove, &QPushButton::clicked, this, [this] {
        if (list_->currentRow() >= 0) removeRun(list_->currentRow());
    });
    connect(exportButton, &QPushButton::clicked, this, &CompareLearnersWindow::chooseExport);
    connect(axisBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { setAxis(i == 0 ? Axis::Episodes : Axis::Generations); });
    fitToScreen(this, QSize(1100, 620));
    redraw();
}

bool CompareLearnersWindow::addRun(const QString& dir, QString* error) {
    try {
        runs_.push_back(readComparedRun(dir));
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    redraw();
    return true;
}

void CompareLearnersWindow::removeRun(int i) {
    if (i < 0 || i >= int(runs_.size())) return;
    runs_.erase(runs_.begin() + i);
    redraw();
}

void CompareLearnersWindow::setAxis(Axis a) {
    axis_ = a;
    {
        const QSignalBlocker block(axisBox_);
        axisBox_->setCurrentIndex(a == Axis::Episodes ? 0 : 1);
    }
    redraw();
}

int CompareLearnersWindow::pointCount() const {
    int n = 0;
    for (const auto& r : runs_)
        for (const auto& g : r.curve) n += g.checkpoint;
    return n;
}

namespace {
void attachTo(QChart* chart, QXYSeries* s, QAbstractAxis* x, QAbstractAxis* y) {
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
}
}  // namespace

QAbstractAxis* CompareLearnersWindow::makeXAxis(double& lo, double& hi) const {
    lo = 1e300, hi = 0;
    for (const auto& r : runs_)
        for (const auto& g : r.curve) {
            const double v =
                axis_ == Axis::Episodes ? double(std::max(1LL, g.episodes)) : g.generation;
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
    if (hi <= 0) lo = axis_ == Axis::Episodes ? 1000 : 0, hi = axis_ == Axis::Episodes ? 1e6 : 50;
    if (axis_ == Axis::Episodes) {
        auto* log = new QLogValueAxis;
        log->setBase(10);
        log->setLabelFormat("%.0f");  // 1000, not 1e+03
        log->setTitleText("Training episodes used");
        log->setRange(std::pow(10, std::floor(std::log10(lo))),
                      std::pow(10, std::ceil(std::log10(hi))));
        log->setMinorTickCount(8);
        return log;
    }
    auto* lin = new QValueAxis;
    lin->setLabelFormat("%d");
    lin->setTitleText("Generation");
    // Ticks at round generations (0, 10, 20, …), never 12 or 37.
    const double step = hi <= 10 ? 1 : hi <= 25 ? 5 : hi <= 100 ? 10 : hi <= 250 ? 25 : 50;
    lin->setRange(0, std::ceil(hi / step) * step);
    lin->setTickType(QValueAxis::TicksDynamic);
    lin->setTickAnchor(0);
    lin->setTickInterval(step);
    return lin;
}

// Run i's Figure-2 points on the chart, and its line in the list.
void CompareLearnersWindow::addRun(QChart* chart, std::size_t i, QAbstractAxis* x,
                                   QAbstractAxis* y) {
    const ComparedRun& r = runs_[i];
    const QColor c = kColors[i % std::size(kColors)];
    auto* line = new QLineSeries;
    // Two runs of one experiment and learner are told apart by their master seeds.
    const bool twin = std::count_if(runs_.begin(), runs_.end(), [&](const ComparedRun& o) {
                          return o.shortLabel == r.shortLabel;
                      }) > 1;
    line->setName(twin ? QString("%1 · seed %2").arg(r.shortLabel).arg(r.masterSeed)
                       : r.shortLabel);
    line->setPen(QPen(c, 2.2));
    auto* dots = new QScatterSeries;
    dots->setMarkerSize(6);
    dots->setColor(c);
    dots->setBorderColor(Qt::white);
    for (const auto& g : r.curve) {
        if (!g.checkpoint) continue;
        const double v = axis_ == Axis::Episodes ? double(std::max(1LL, g.episodes)) : g.generation;
        line->append(v, 100 * g.test200SuccessRate);
        dots->append(v, 100 * g.test200SuccessRate);
    }
    attachTo(chart, line, x, y);
    attachTo(chart, dots, x, y);
    QString text = r.label + "\n" + QDir::toNativeSeparators(QFileInfo(r.dir).fileName());
    if (r.freshRate >= 0)
        text += QString(" · champion %1 % on fresh trials").arg(100 * r.freshRate, 0, 'f', 1);
    auto* item = new QListWidgetItem(text, list_);
    item->setForeground(c);
    item->setToolTip(r.dir);
    for (QLegendMarker* m : chart->legend()->markers(dots)) m->setVisible(false);
}

void CompareLearnersWindow::redraw() {
    auto* chart = new QChart;
    chart->setTitle("Figure 2 by learner");
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setMargins(QMargins(4, 4, 4, 4));
    double lo = 0, hi = 0;
    QAbstractAxis* x = makeXAxis(lo, hi);
    auto* y = new QValueAxis;
    y->setRange(0, 100);
    y->setTitleText("Success on the test trials (%)");
    y->setLabelFormat("%d");
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    hint_->setText(hintText());
    list_->clear();
    for (std::size_t i = 0; i < runs_.size(); ++i) addRun(chart, i, x, y);
    for (auto [level, label] : {std::pair{72.5, "Paper 72.5 %"}, std::pair{93.5, "Paper 93.5 %"}}) {
        auto* ref = new QLineSeries;
        ref->setName(label);
        ref->setPen(QPen(QColor(90, 90, 90, 140), 1.2, Qt::DashLine));
        ref->append(axis_ == Axis::Episodes ? std::pow(10, std::floor(std::log10(lo))) : 0, level);
        ref->append(axis_ == Axis::Episodes ? std::pow(10, std::ceil(std::log10(hi))) : hi, level);
        attachTo(chart, ref, x, y);
    }
    QChart* old = view_->chart();
    view_->setChart(chart);
    delete old;
}

void CompareLearnersWindow::chooseRuns() {
    const QString dir = QFileDialog::getExistingDirectory(this, "Add a run directory");
    if (dir.isEmpty()) return;
    QString error;
    if (!addRun(dir, &error)) warn(this, "Cannot add the run", error);
}

void CompareLearnersWindow::chooseExport() {
    askAndExport(
        this, "Export comparison", "compare-learners.png",
        [this](const QString& p) { return exportImage(p); },
        [this](const QString& p) { return exportCsv(p); });
}

bool CompareLearnersWindow::exportImage(const QString& path) {
    return exportWidgetImage(view_, path, "Samuel Studio: compare learners");
}

bool CompareLearnersWindow::exportCsv(const QString& path) const {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    QString out = "run,learner,generation,episodes,test200_success_rate\n";
    for (const auto& r : runs_)
        for (const auto& g : r.curve)
            if (g.checkpoint)
                out += QString("%1,%2,%3,%4,%5\n")
                           .arg(QString(r.label).replace(',', ';'))
                           .arg(r.learner)
                           .arg(g.generation)
                           .arg(g.episodes)
                           .arg(g.test200SuccessRate, 0, 'g', 17);
    const QByteArray bytes = out.toUtf8();
    return f.write(bytes) == bytes.size();
}

}  // namespace samuel::app
