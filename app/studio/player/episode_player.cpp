// The episode player: the room view, playback and the watched rule set.
#include "app/studio/player/episode_player.h"

#include "app/studio/player/playback_bar.h"
#include "app/studio/player/sensor_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QShortcut>
#include <QSpinBox>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "app/studio/player/playback_bar.h"
#include "core/learn/measure/trials.h"
#include "core/sim/baselines.h"
#include "editor/rule_set_model.h"
#include "simview/room_view.h"

namespace samuel::app {

EpisodePlayer::EpisodePlayer(QWidget* parent) : QWidget(parent) {
    room_ = new simview::RoomView;
    makeRuleTable();
    sensors_ = new SensorPanel;

    title_ = new QLabel("No rule set");
    QFont tf = title_->font();
    tf.setBold(true);
    title_->setFont(tf);
    outcome_ = new QLabel;
    outcome_->setWordWrap(true);
    outcome_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    QHBoxLayout* top = makeWatchRow();
    bar_ = new PlaybackBar;
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addLayout(top);
    leftLayout->addWidget(room_, 1);
    leftLayout->addWidget(bar_);

    QWidget* right = makeRightPane();
    auto* split = new QSplitter;
    split->setObjectName("playerSplit");
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 5);
    split->setStretchFactor(1, 4);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(split);

    connect(bar_, &PlaybackBar::ticked, this, &EpisodePlayer::tick);
    connect(bar_, &PlaybackBar::playRequested, this, &EpisodePlayer::play);
    connect(bar_, &PlaybackBar::stepRequested, this, [this](int k) {
        if (k != step_) showStep(k);
    });
}

void EpisodePlayer::makeRuleTable() {
    ruleModel_ = new editor::RuleSetModel(this);
    ruleTable_ = new QTableView;
    ruleTable_->setObjectName("watchedRules");
    ruleTable_->setModel(ruleModel_);
    ruleTable_->verticalHeader()->hide();
    ruleTable_->setSelectionMode(QAbstractItemView::NoSelection);
    ruleTable_->setWordWrap(true);
    ruleTable_->horizontalHeader()->setSectionResizeMode(editor::RuleSetModel::Text,
                                                         QHeaderView::Stretch);
    ruleTable_->horizontalHeader()->setSectionResizeMode(editor::RuleSetModel::Index,
                                                         QHeaderView::ResizeToContents);
    ruleTable_->setColumnHidden(editor::RuleSetModel::Origin, true);
    ruleTable_->horizontalHeader()->setSectionResizeMode(editor::RuleSetModel::Strength,
                                                         QHeaderView::ResizeToContents);
    ruleTable_->horizontalHeader()->setSectionResizeMode(editor::RuleSetModel::Fires,
                                                         QHeaderView::ResizeToContents);
    ruleTable_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // A rule of the watched set opens it in the editor, at that rule.
    ruleTable_->setToolTip("Double-click (or F2, or right-click) a rule to edit the rule set");
    auto edit = [this](int row) {
        if (row >= 0 && row < int(rules_.rules.size()))
            emit editRequested(rules_, title_->text(), row);
    };
    connect(ruleTable_, &QAbstractItemView::doubleClicked, this,
            [edit](const QModelIndex& i) { edit(i.row()); });
    connect(ruleTable_, &QAbstractItemView::activated, this,
            [edit](const QModelIndex& i) { edit(i.row()); });
    auto* f2 = new QShortcut(QKeySequence(Qt::Key_F2), ruleTable_);
    f2->setContext(Qt::WidgetShortcut);
    connect(f2, &QShortcut::activated, this, [this, edit] {
        edit(ruleTable_->currentIndex().isValid() ? ruleTable_->currentIndex().row() : 0);
    });
    ruleTable_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(ruleTable_, &QWidget::customContextMenuRequested, this, [this, edit](const QPoint& at) {
        const int row = ruleTable_->indexAt(at).row();
        if (row < 0) return;
        QMenu menu;
        menu.addAction(QString("Open in the editor at rule %1").arg(row + 1), this,
                       [edit, row] { edit(row); });
        menu.exec(ruleTable_->viewport()->mapToGlobal(at));
    });
}

// What to watch, which trial, and what the room shows.
QHBoxLayout* EpisodePlayer::makeWatchRow() {
    watchBox_ = new QComboBox;
    for (const WatchTarget::Choice& c : WatchTarget::choices()) watchBox_->addItem(c.label);
    seedBox_ = new QSpinBox;
    // Counted from 1, as rules and test-drive trials are; trial n plays the stream's layout
    // n - 1.
    seedBox_->setRange(1, 999999);
    seedBox_->setPrefix("trial ");
    seedBox_->setToolTip("Trial number; the layout seed is shown below the outcome");
    auto* newTrial = new QToolButton;
    newTrial->setText("Next trial");

    auto* sonar = new QCheckBox("Sonar");
    auto* ir = new QCheckBox("IR");
    auto* path = new QCheckBox("Path");
    for (auto* c : {sonar, ir, path}) c->setChecked(true);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel("Watch:"));
    top->addWidget(watchBox_);
    top->addWidget(seedBox_);
    top->addWidget(newTrial);
    top->addStretch();
    top->addWidget(sonar);
    top->addWidget(ir);
    top->addWidget(path);
    connect(seedBox_, &QSpinBox::valueChanged, this, [this] { rerun(); });
    connect(newTrial, &QToolButton::clicked, this,
            [this] { seedBox_->setValue(seedBox_->value() + 1); });
    connect(watchBox_, &QComboBox::activated, this, [this](int i) {
        const auto& choices = WatchTarget::choices();
        if (i >= int(choices.size()) && policyChoice_)  // the policy item, once there
            watchPolicy(policyChoice_->first, policyChoice_->second);
        else if (i >= 0 && i < int(choices.size()))
            emit watchRequested(choices[std::size_t(i)].target);
    });
    connect(sonar, &QCheckBox::toggled, room_, &simview::RoomView::setShowSonar);
    connect(ir, &QCheckBox::toggled, room_, &simview::RoomView::setShowIr);
    connect(path, &QCheckBox::toggled, room_, &simview::RoomView::setShowPath);
    return top;
}

// The watched rule set: its title, the outcome, the sensors and the rules.
QWidget* EpisodePlayer::makeRightPane() {
    auto* right = new QWidget;
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(title_);
    rightLayout->addWidget(outcome_);
    auto* rulesBox = new QWidget;
    auto* rulesLayout = new QVBoxLayout(rulesBox);
    rulesLayout->setContentsMargins(0, 0, 0, 0);
    auto* rulesLabel =
        new QLabel("Rules (the one that fired is highlighted; amber = partial match)");
    rulesLabel->setWordWrap(true);
    rulesLayout->addWidget(rulesLabel);
    rulesLayout->addWidget(ruleTable_, 1);
    auto* rightSplit = new QSplitter(Qt::Vertical);
    rightSplit->setObjectName("playerSensorsSplit");
    rightSplit->setChildrenCollapsible(false);
    rightSplit->addWidget(sensors_);
    rightSplit->addWidget(rulesBox);
    rightSplit->setStretchFactor(0, 0);
    rightSplit->setStretchFactor(1, 1);
    rightSplit->setSizes({sensors_->wholeHeight(), 10 * sensors_->wholeHeight()});
    rightLayout->addWidget(rightSplit, 1);
    right->setMinimumWidth(380);
    return right;
}

void EpisodePlayer::setExperiment(const core::Experiment& e) {
    experiment_ = e;
    rerun();
}

void EpisodePlayer::watch(const core::RuleSet& rs, const QString& who, std::uint64_t trial) {
    QSignalBlocker block(seedBox_);
    seedBox_->setValue(int(trial) + 1);
    watch(rs, who);
}

void EpisodePlayer::watch(const core::RuleSet& rs, const QString& who) {
    rules_ = rs;
    baseline_.clear();
    policy_.reset();
    title_->setText(who);
    ruleModel_->setRuleSet(rs);
    rerun();
}

void EpisodePlayer::setWatchChoice(const WatchTarget& what) {
    QSignalBlocker block(watchBox_);
    if (const int i = what.choiceIndex(); i >= 0) watchBox_->setCurrentIndex(i);
}

void EpisodePlayer::watchBaseline(const std::string& name, const QString& who) {
    if (!core::makeBaseline(name)) return;
    rules_ = core::RuleSet{};
    baseline_ = name;
    policy_.reset();
    title_->setText(who);
    ruleModel_->setRuleSet(rules_);
    rerun();
}

void EpisodePlayer::watchPolicy(const core::MlpPolicy& policy, const QString& who) {
    rules_ = core::RuleSet{};
    baseline_.clear();
    policy_ = policy;
    policyChoice_ = {policy, who};
    {
        // The Watch box says what is on show: an item of its own after the fixed choices.
        QSignalBlocker block(watchBox_);
        const QString item = "Policy: " + QString::fromStdString(policy.name);
        if (watchBox_->count() == int(WatchTarget::choices().size()))
            watchBox_->addItem(item);
        else
            watchBox_->setItemText(watchBox_->count() - 1, item);
        watchBox_->setCurrentIndex(watchBox_->count() - 1);
    }
    title_->setText(who);
    ruleModel_->setRuleSet(rules_);
    rerun();
}

void EpisodePlayer::rerun() {
    const bool playing = bar_->running();
    const core::TrialSeeds seeds = core::trialSeeds(experiment_.masterSeed, core::Stream::User,
                                                    {std::uint64_t(seedBox_->value() - 1)});
    trace_ = core::Trace{};
    if (policy_) {
        core::PolicyController controller(*policy_);
        core::runTrial(controller, experiment_.task, experiment_.testProfile, seeds, &trace_);
    } else if (auto baseline = baseline_.empty() ? nullptr : core::makeBaseline(baseline_))
        core::runTrial(*baseline, experiment_.task, experiment_.testProfile, seeds, &trace_);
    else
        core::runTrial(rules_, experiment_.task, experiment_.testProfile, seeds,
                       experiment_.ga.interpreter, &trace_);
    const auto& r = trace_.result;
    outcome_->setText(
        QString("<b>%1</b> after %2 steps, payoff %3 — %4 profile<br><small>layout seed %5</small>")
            .arg(QString::fromUtf8(core::outcomeName(r.outcome).data()))
            .arg(r.steps)
            .arg(r.payoff, 0, 'f', 3)
            .arg(QString::fromStdString(experiment_.testProfile.name))
            .arg(seeds.layout));
    { bar_->setLength(int(trace_.steps.size())); }
    showStep(0);
    if (playing || autoPlay_) play();
}

void EpisodePlayer::setAutoPlay(bool on) {
    autoPlay_ = on;
    if (on && !bar_->running()) play();
}

void EpisodePlayer::showStep(int k) {
    k = std::clamp(k, 0, int(trace_.steps.size()));
    step_ = k;
    bar_->setPosition(k);
    room_->setSnapshot(simview::snapshotAt(experiment_.task, trace_, k));
    if (k < int(trace_.steps.size())) {
        const core::TraceStep& s = trace_.steps[std::size_t(k)];
        sensors_->showStep(s.sensors, s.decision.action);
        const int rule = s.decision.turnRule >= 0 ? s.decision.turnRule : s.decision.speedRule;
        ruleModel_->setHighlight(rule, s.decision.match == core::MatchKind::Partial);
        if (rule >= 0) ruleTable_->scrollTo(ruleModel_->index(rule, 0));
    } else {
        ruleModel_->setHighlight(-1);
    }
}

void EpisodePlayer::play() {
    if (step_ >= int(trace_.steps.size())) showStep(0);
    bar_->play();
}

void EpisodePlayer::pause() {
    bar_->pause();
}

void EpisodePlayer::tick() {
    if (step_ >= int(trace_.steps.size())) {
        emit episodeEnded();
        if (!autoPlay_) return pause();
        // Loop, holding the last frame for a moment so the outcome can be seen.
        bar_->hold();
        QTimer::singleShot(1200, this, [this] {
            if (autoPlay_) showStep(0), bar_->play();
        });
        return;
    }
    showStep(step_ + 1);
}

}  // namespace samuel::app
