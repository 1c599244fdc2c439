// The editor's test-drive pane: background trials, their tally, and a replay of any of them.
#include "app/studio/edit/test_drive_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "core/learn/ga/interpreter.h"
#include "core/learn/measure/trials.h"
#include "core/rules/rule_text.h"
#include "simview/room_snapshot.h"
#include "simview/room_view.h"

namespace samuel::app {

namespace {

// The experiment's test trials: the layouts of its Figure-2 points and baselines.
core::TrialSeeds driveSeeds(const core::Experiment& e, int t) {
    return core::trialSeeds(e.masterSeed, core::Stream::TestLayout200, {std::uint64_t(t)});
}

}  // namespace

TestDrivePanel::TestDrivePanel(std::function<core::Experiment()> experiment, QWidget* parent)
    : QWidget(parent), experimentOf_(std::move(experiment)) {
    trials_ = new QSpinBox;
    trials_->setRange(1, 10000);
    trials_->setValue(200);
    trials_->setToolTip(
        "Test trials of the current experiment (the layouts of its Figure-2 "
        "points), strengths frozen");
    run_ = new QPushButton("Test drive");
    stop_ = new QPushButton("Cancel");
    progress_ = new QProgressBar;
    progress_->setTextVisible(true);
    summary_ = new QLabel("Run the rule set on test trials to see how it does.");
    summary_->setObjectName("driveSummary");
    summary_->setWordWrap(true);
    table_ = new QTableWidget(0, 4);
    table_->setObjectName("driveTrials");
    table_->setHorizontalHeaderLabels({"trial", "outcome", "steps", "payoff"});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setToolTip("Click a trial to watch it; the editor highlights the rule that fires");
    room_ = new simview::RoomView;
    room_->setMinimumSize(260, 200);
    slider_ = new QSlider(Qt::Horizontal);
    play_ = new QPushButton("Play");
    stepLabel_ = new QLabel;
    timer_ = new QTimer(this);
    timer_->setInterval(120);

    layOut();
    connectSignals();
    stop_->setEnabled(false);
    slider_->setEnabled(false);
    play_->setEnabled(false);
}

// The trials and their buttons over the table of trials beside the replay.
void TestDrivePanel::layOut() {
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel("Trials"));
    top->addWidget(trials_);
    top->addWidget(run_);
    top->addWidget(stop_);
    top->addWidget(progress_, 1);
    auto* watchBox = new QWidget;
    auto* watch = new QVBoxLayout(watchBox);
    watch->setContentsMargins(0, 0, 0, 0);
    watch->addWidget(room_, 1);
    auto* bar = new QHBoxLayout;
    bar->addWidget(play_);
    bar->addWidget(slider_, 1);
    bar->addWidget(stepLabel_);
    watch->addLayout(bar);
    auto* split = new QSplitter;
    split->addWidget(table_);
    split->addWidget(watchBox);
    split->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(summary_);
    layout->addWidget(split, 1);
}

void TestDrivePanel::connectSignals() {
    connect(run_, &QPushButton::clicked, this, &TestDrivePanel::runRequested);
    connect(stop_, &QPushButton::clicked, this, &TestDrivePanel::cancel);
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row >= 0) watchTrial(row);
    });
    connect(slider_, &QSlider::valueChanged, this, &TestDrivePanel::showStep);
    connect(play_, &QPushButton::clicked, this, [this] {
        if (timer_->isActive()) {
            timer_->stop();
        } else {
            if (slider_->value() >= slider_->maximum()) slider_->setValue(0);
            timer_->start();
        }
        play_->setText(timer_->isActive() ? "Pause" : "Play");
    });
    connect(timer_, &QTimer::timeout, this, [this] {
        if (slider_->value() >= slider_->maximum()) {
            timer_->stop();
            play_->setText("Play");
            return;
        }
        slider_->setValue(slider_->value() + 1);
    });
}

TestDrivePanel::~TestDrivePanel() = default;

int TestDrivePanel::trialsWanted() const {
    return trials_->value();
}

void TestDrivePanel::start(const core::RuleSet& rs, int trials) {
    worker_.stop();
    rules_ = rs;
    outOfDate_ = false;
    experiment_ = experimentOf_();
    trials_->setValue(trials);
    wanted_ = trials;
    results_.clear();
    table_->setRowCount(0);
    progress_->setRange(0, trials);
    progress_->setValue(0);
    running_ = true;
    run_->setEnabled(false);
    stop_->setEnabled(true);
    const int drive = ++drive_;
    // The job owns copies and reports through queued calls; the panel's destructor joins it
    // first, and a deleted panel's queued calls are dropped with it.
    worker_.start([self = this, drive, rs, e = experiment_,
                   trials](const std::atomic<bool>& cancel) {
        for (int t = 0; t < trials && !cancel; ++t) {
            core::Interpreter controller(rs, e.ga.interpreter);
            const core::EpisodeResult r =
                core::runTrial(controller, e.task, e.testProfile, driveSeeds(e, t));
            QMetaObject::invokeMethod(
                self, [self, drive, t, r] { self->onResult(drive, t, r); }, Qt::QueuedConnection);
        }
    });
    updateSummary();
}

void TestDrivePanel::cancel() {
    if (!running_) return;
    worker_.stop();
    running_ = false;
    run_->setEnabled(true);
    stop_->setEnabled(false);
    updateSummary();
}

void TestDrivePanel::onResult(int drive, int t, const core::EpisodeResult& r) {
    if (drive != drive_ || !running_ || t != int(results_.size())) return;
    results_.push_back(r);
    const int row = table_->rowCount();
    table_->insertRow(row);
    auto cell = [&](int c, const QString& s) {
        auto* item = new QTableWidgetItem(s);
        if (c != 1) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(row, c, item);
    };
    const auto name = core::outcomeName(r.outcome);
    cell(0, QString::number(t + 1));  // counted from 1, as trials are everywhere else
    cell(1, QString::fromUtf8(name.data(), qsizetype(name.size())));
    cell(2, QString::number(r.steps));
    cell(3, QString::number(r.payoff, 'f', 3));
    if (r.outcome != core::Outcome::Success)
        table_->item(row, 1)->setForeground(QColor(0xb0, 0x10, 0x10));
    progress_->setValue(int(results_.size()));
    if (int(results_.size()) == wanted_) {
        running_ = false;
        worker_.stop();  // its loop has ended: this only joins
        run_->setEnabled(true);
        stop_->setEnabled(false);
        emit finished();
    }
    updateSummary();
}

QString TestDrivePanel::summary() const {
    int s = 0, c = 0, to = 0;
    double payoff = 0;
    for (const auto& r : results_) {
        s += r.outcome == core::Outcome::Success;
        c += r.outcome == core::Outcome::Collision;
        to += r.outcome == core::Outcome::Timeout;
        payoff += r.payoff;
    }
    const int n = int(results_.size());
    if (n == 0) return running_ ? "Running…" : "No trials yet";
    return QString(
               "%1 of %2 trials: %3 successes (%4 %), %5 collisions, %6 timeouts, mean payoff %7")
        .arg(n)
        .arg(wanted_)
        .arg(s)
        .arg(100.0 * s / n, 0, 'f', 1)
        .arg(c)
        .arg(to)
        .arg(payoff / n, 0, 'f', 3);
}

void TestDrivePanel::updateSummary() {
    QString text = summary();
    if (!running_ && !results_.empty() && int(results_.size()) < wanted_) text += " (cancelled)";
    if (outOfDate_ && !results_.empty())
        text += " — out of date: the rule set has changed since (run the test drive again)";
    summary_->setText(text);
}

void TestDrivePanel::setCurrentRules(const core::RuleSet& now) {
    const bool stale = core::printRuleSet(now) != core::printRuleSet(rules_);
    if (stale == outOfDate_) return;
    outOfDate_ = stale;
    updateSummary();
}

void TestDrivePanel::watchTrial(int t) {
    if (t < 0 || t >= int(results_.size())) return;
    // An episode is cheap: run it again with a trace (deterministic, so it is the same trial).
    core::Interpreter controller(rules_, experiment_.ga.interpreter);
    trace_ = core::Trace{};
    core::runTrial(controller, experiment_.task, experiment_.testProfile,
                   driveSeeds(experiment_, t), &trace_);
    slider_->setEnabled(true);
    play_->setEnabled(true);
    slider_->setRange(0, int(trace_.steps.size()));
    slider_->setValue(0);
    showStep(0);
}

void TestDrivePanel::showStep(int k) {
    if (trace_.steps.empty() && trace_.result.steps == 0) return;
    if (slider_->value() != k) {
        const QSignalBlocker quiet(slider_);
        slider_->setValue(k);
    }
    room_->setSnapshot(simview::snapshotAt(experiment_.task, trace_, k));
    const bool last = k >= int(trace_.steps.size());
    int rule = -1;
    if (!last) {
        const core::Decision& d = trace_.steps[std::size_t(k)].decision;
        rule = d.speedRule >= 0 ? d.speedRule : d.turnRule;
    }
    const auto name = core::outcomeName(trace_.result.outcome);
    stepLabel_->setText(
        last ? QString("end: %1").arg(QString::fromUtf8(name.data(), qsizetype(name.size())))
             : QString("step %1%2")
                   .arg(k)
                   .arg(rule >= 0 ? QString(" · rule %1").arg(rule + 1) : QString()));
    emit ruleFired(rule);
}

}  // namespace samuel::app
