// The transfer view: a subject on the same trials under several profiles, paired.
#include "app/studio/measure/transfer_window.h"

#include <QChartView>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <filesystem>

#include "app/studio/common/notice.h"
#include "app/studio/common/window_size.h"
#include "core/learn/ga/interpreter.h"
#include "core/reference/mlp_policy.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "core/sim/baselines.h"

namespace samuel::app {

namespace {

// The shipped profiles, by name.
QStringList shippedProfiles() {
    QStringList names;
    for (const std::string& name : core::shippedProfileNames())
        names << QString::fromStdString(name);
    // The paper's profile first: it is what the others are compared with by default.
    if (names.removeAll("paper")) names.prepend("paper");
    return names;
}

}  // namespace

TransferWindow::TransferWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
    setWindowTitle("Transfer");
    subject_ = new QLabel("Nothing to measure yet: choose a subject");
    subject_->setWordWrap(true);
    auto* subjectButton = new QPushButton("Subject…");
    subjectButton->setObjectName("transferSubjectButton");
    QVBoxLayout* profileBox = makeProfileList();
    trials_ = new QSpinBox;
    trials_->setMaximumWidth(140);
    trials_->setRange(10, 100000);
    trials_->setValue(1000);
    trials_->setToolTip("Trials per profile: the same layouts and random streams in each");
    seed_ = new QSpinBox;
    seed_->setMaximumWidth(140);
    seed_->setRange(0, 2147483647);
    seed_->setValue(917733);
    seed_->setToolTip("Master seed of the trials (samuel test --seed)");
    measureButton_ = new QPushButton("Measure");
    measureButton_->setObjectName("transferMeasureButton");
    auto* exportButton = new QPushButton("Export…");
    progress_ = new QProgressBar;
    progress_->setRange(0, 1);
    progress_->setValue(0);
    note_ = new QLabel;
    note_->setWordWrap(true);
    note_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    view_ = new QChartView;
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setMinimumSize(480, 280);
    table_ = new QTableWidget;
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->setAlternatingRowColors(true);
    table_->setMinimumHeight(150);  // the header and four profiles without scrolling

    auto* form = new QFormLayout;
    form->addRow("Trials per profile", trials_);
    form->addRow("Master seed", seed_);
    auto* top = new QHBoxLayout;
    auto* left = new QVBoxLayout;
    auto* subjectRow = new QHBoxLayout;
    subjectRow->addWidget(subject_, 1);
    subjectRow->addWidget(subjectButton);
    left->addLayout(subjectRow);
    left->addLayout(form);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(measureButton_);
    buttons->addWidget(progress_, 1);
    buttons->addWidget(exportButton);
    left->addLayout(buttons);
    top->addLayout(left, 3);
    top->addLayout(profileBox, 2);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(view_);
    split->addWidget(table_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    split->setSizes({440, 170});
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(note_);
    layout->addWidget(split, 1);

    connect(subjectButton, &QPushButton::clicked, this, &TransferWindow::chooseSubject);
    connect(measureButton_, &QPushButton::clicked, this, [this] {
        if (!busy_) return measure();
        cancelJob();
        note_->setText("Cancelled: nothing measured.");
    });
    connect(exportButton, &QPushButton::clicked, this, &TransferWindow::chooseExport);
    fitToScreen(this, QSize(980, 760));
    redraw();
}

// The profiles to measure, ticked and in order, and a button to add one from a file.
QVBoxLayout* TransferWindow::makeProfileList() {
    profileList_ = new QListWidget;
    profileList_->setObjectName("transferProfiles");
    profileList_->setDragDropMode(QAbstractItemView::InternalMove);
    profileList_->setToolTip(
        "Ticked profiles are measured in this order (drag to reorder); the "
        "first is what the others are compared with");
    profileList_->setMaximumHeight(110);
    for (const QString& name : shippedProfiles()) {
        auto* item = new QListWidgetItem(name, profileList_);
        item->setData(Qt::UserRole, name);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(name == "paper" || name == "reality" ? Qt::Checked : Qt::Unchecked);
    }
    auto* addProfile = new QPushButton("Add profile file…");
    auto* profileBox = new QVBoxLayout;
    profileBox->addWidget(profileList_);
    profileBox->addWidget(addProfile);
    connect(addProfile, &QPushButton::clicked, this, &TransferWindow::addProfileFile);
    return profileBox;
}

TransferWindow::~TransferWindow() {
    job_.stop();
}

void TransferWindow::cancelJob() {
    job_.stop();
    ++jobId_;  // what the stopped job still posts is for an earlier measurement
    busy_ = false;
    measureButton_->setText("Measure");
    progress_->setValue(0);
}

void TransferWindow::setSubject(core::PlayTrial play, const core::Experiment& e,
                                const QString& label) {
    cancelJob();
    rulesText_.clear();
    play_ = std::move(play);
    experiment_ = e;
    label_ = label;
    subject_->setText("<b>" + label.toHtmlEscaped() + "</b> — task and interpreter of " +
                      QString::fromStdString(e.name).toHtmlEscaped());
    runs_.clear();
    note_->clear();
    redraw();
}

void TransferWindow::setRules(const core::RuleSet& rs, const core::Experiment& e,
                              const QString& label) {
    const auto rules = std::make_shared<const core::RuleSet>(rs);
    const core::InterpreterOptions options = e.ga.interpreter;
    const core::Task task = e.task;
    setSubject(
        [rules, options, task](const core::TrialSeeds& s, const core::Profile& p) {
            core::Interpreter interpreter(*rules, options);
            return core::runTrial(interpreter, task, p, s);
        },
        e, label);
    rulesText_ = core::printRuleSet(rs);
}

void TransferWindow::setPolicy(const core::MlpPolicy& policy, const core::Experiment& e,
                               const QString& label) {
    const auto shared = std::make_shared<const core::MlpPolicy>(policy);
    const core::Task task = e.task;
    setSubject(
        [shared, task](const core::TrialSeeds& s, const core::Profile& p) {
            core::PolicyController controller(*shared);
            return core::runTrial(controller, task, p, s);
        },
        e, label);
}

void TransferWindow::setController(const QString& name, const core::Experiment& e) {
    const std::string n = name.toStdString();
    const core::Task task = e.task;
    setSubject(
        [n, task](const core::TrialSeeds& s, const core::Profile& p) {
            const auto controller = core::makeBaseline(n);
            return core::runTrial(*controller, task, p, s);
        },
        e, "the hand-coded " + name + " controller");
}

void TransferWindow::chooseSubject() {
    QMenu menu;
    menu.addAction("Rule file…", this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, "Rule set to measure", QString::fromStdString(core::resourcePath("seeds")),
            "Rule sets (*.rules)");
        if (p.isEmpty()) return;
        try {
            setRules(core::loadRuleSet(p.toStdString()), experiment_, QFileInfo(p).fileName());
        } catch (const std::exception& e) {
            warn(this, "Cannot read the rule set", e.what());
        }
    });
    menu.addAction("Reference policy…", this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, "Policy to measure", QString::fromStdString(core::resourcePath("policies")),
            "Policies (*.policy.json)");
        if (p.isEmpty()) return;
        try {
            setPolicy(core::loadPolicy(p.toStdString()), experiment_, QFileInfo(p).fileName());
        } catch (const std::exception& e) {
            warn(this, "Cannot read the policy", e.what());
        }
    });
    QMenu* baselines = menu.addMenu("Hand-coded controller");
    for (std::string_view n : core::baselineNames()) {
        const QString name = QString::fromUtf8(n.data(), qsizetype(n.size()));
        baselines->addAction(name, this, [this, name] { setController(name, experiment_); });
    }
    menu.exec(QCursor::pos());
}

bool TransferWindow::setProfiles(const QStringList& profiles, QString* error) {
    for (const QString& p : profiles) {
        try {
            (void)core::loadProfile(p.toStdString());
        } catch (const std::exception& e) {
            if (error) *error = p + ": " + QString::fromStdString(e.what());
            return false;
        }
    }
    // The asked-for ones ticked, first and in order; the rest unticked after them.
    for (int i = 0; i < profileList_->count(); ++i)
        profileList_->item(i)->setCheckState(Qt::Unchecked);
    for (int k = 0; k < profiles.size(); ++k) {
        QListWidgetItem* item = nullptr;
        for (int i = 0; i < profileList_->count() && !item; ++i)
            if (profileList_->item(i)->data(Qt::UserRole).toString() == profiles[k])
                item = profileList_->takeItem(i);
        if (!item) {
            item = new QListWidgetItem(QFileInfo(profiles[k]).fileName());
            item->setData(Qt::UserRole, profiles[k]);
            item->setToolTip(profiles[k]);
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        }
        profileList_->insertItem(k, item);
        item->setCheckState(Qt::Checked);
    }
    return true;
}

QStringList TransferWindow::profiles() const {
    QStringList out;
    for (int i = 0; i < profileList_->count(); ++i)
        if (profileList_->item(i)->checkState() == Qt::Checked)
            out << profileList_->item(i)->data(Qt::UserRole).toString();
    return out;
}

void TransferWindow::addProfileFile() {
    const QString p = QFileDialog::getOpenFileName(
        this, "Profile to add", QString::fromStdString(core::resourcePath("profiles")),
        "Profiles (*.json)");
    if (p.isEmpty()) return;
    QString why;
    if (!setProfiles(profiles() << p, &why)) warn(this, "Cannot add the profile", why);
}

void TransferWindow::setTrials(int trials, std::uint64_t seed) {
    trials_->setValue(trials);
    seed_->setValue(int(seed));
}

void TransferWindow::measure() {
    cancelJob();
    const QStringList names = profiles();
    if (!play_ || names.isEmpty()) {
        note_->setText(!play_ ? "Choose a subject first." : "Tick at least one profile.");
        emit measured();  // nothing measured: results() is empty
        return;
    }
    runs_.clear();
    busy_ = true;
    measureButton_->setText("Cancel");
    const int n = trials_->value();
    progress_->setRange(0, n * int(names.size()));
    progress_->setValue(0);
    note_->setText(QString("Measuring %1 on %2 trials per profile…").arg(label_).arg(n));
    redraw();
    const core::PlayTrial play = play_;
    const auto seed = std::uint64_t(seed_->value());
    measuredSeed_ = seed;
    QPointer<TransferWindow> self(this);
    const int id = jobId_;
    job_.start([self, id, play, names, n, seed](const std::atomic<bool>& cancel) {
        std::vector<core::ProfileTrials> runs;
        QString error;
        try {
            std::vector<core::Profile> profiles;
            for (const QString& p : names) profiles.push_back(core::loadProfile(p.toStdString()));
            runs = core::playOnProfiles(play, profiles, core::userTrialSeeds(seed, n), 0,
                                        [&](int done, int) {
                                            QMetaObject::invokeMethod(
                                                self,
                                                [self, id, done] {
                                                    if (self && self->jobId_ == id)
                                                        self->progress_->setValue(done);
                                                },
                                                Qt::QueuedConnection);
                                            return !cancel.load();
                                        });
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(
            self,
            [self, id, runs = std::move(runs), names, error]() mutable {
                if (!self || self->jobId_ != id) return;
                if (!error.isEmpty()) self->note_->setText("Could not measure: " + error);
                self->finished(std::move(runs), names);
            },
            Qt::QueuedConnection);
    });
}

void TransferWindow::finished(std::vector<core::ProfileTrials> runs, const QStringList& names) {
    busy_ = false;
    measureButton_->setText("Measure");
    runs_ = std::move(runs);
    // Names as ticked (a path's file name), so the chart says what was chosen.
    for (std::size_t i = 0; i < runs_.size() && i < std::size_t(names.size()); ++i)
        if (runs_[i].profile.empty())
            runs_[i].profile = QFileInfo(names[int(i)]).baseName().toStdString();
    if (!runs_.empty())
        note_->setText(QString("%1 on the same %2 trials (master seed %3) under each profile; "
                               "differences paired against %4.")
                           .arg(label_)
                           .arg(runs_.front().summary.trials)
                           .arg(measuredSeed_)
                           .arg(QString::fromStdString(runs_.front().profile)));
    redraw();
    emit measured();
}

}  // namespace samuel::app
