/// The distill dialog: the policy, budget and profile; the work on its own thread, its progress
/// and its outcome said.
#include "app/studio/edit/distill_dialog.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>

#include "app/studio/common/job_dialog.h"
#include "app/studio/common/window_size.h"
#include "core/resources.h"
#include "core/sim/profile.h"

namespace samuel::app {

namespace {
QString pct(double rate) {
    return QString::number(100 * rate, 'f', 1) + " %";
}

QSpinBox* spinBox(int lo, int hi, int step, int value, const QString& suffix) {
    auto* s = new QSpinBox;
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setValue(value);
    s->setSuffix(suffix);
    return s;
}
}  // namespace

DistillDialog::DistillDialog(std::function<core::Experiment()> experiment, QWidget* parent)
    : QDialog(parent), experiment_(std::move(experiment)) {
    setWindowTitle("New rule set from a policy");
    const QString intro(
        "Reads a trained policy (*.policy.json, from the reference learner) into rules you can "
        "read and edit. The policy drives first, then each new rule set drives while the policy "
        "says what it would do (DAgger); rules are grown on the sensors' grids within the "
        "budget, the best round is chosen on common layouts and its numbers polished.");
    policy_ = new QLineEdit(QString::fromStdString(
        core::resourcePath("policies/reference-virtual.policy.json").string()));
    auto* browse = new QPushButton("Choose…");
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, "Policy", QFileInfo(policy_->text()).path(), "Policies (*.policy.json)");
        if (!p.isEmpty()) policy_->setText(p);
    });
    auto* policyRow = new QHBoxLayout;
    policyRow->addWidget(policy_, 1);
    policyRow->addWidget(browse);
    core::DistillSettings defaults;
    rules_ = spinBox(2, 1000, 10, defaults.tree.rules, " rules");
    rules_->setToolTip("At most this many rules, speed and turn together");
    episodes_ = spinBox(int(core::DistillSettings{}.episodes / 4), 2000000, 10000,
                        int(defaults.episodes), " episodes");
    episodes_->setToolTip(
        "Every episode counts: rollouts, validation and polish (40,000 take "
        "about 30 s on two cores)");
    profile_ = new QComboBox;
    for (const std::string& name : core::shippedProfileNames())
        profile_->addItem(QString::fromStdString(name), QString::fromStdString(name));
    setProfile(QString::fromStdString(experiment_().trainingProfileName));
    profile_->setToolTip(
        "Where the rollouts run; general spans what a real robot's world may "
        "differ in (docs/robot-transfer.md)");
    auto* form = new QFormLayout;
    form->addRow("Policy", policyRow);
    form->addRow("Rule budget", rules_);
    form->addRow("Budget", episodes_);
    form->addRow("Training profile", profile_);
    const JobDialogParts parts = layOutJobDialog(
        this, intro, form, "Distil", "distillStatus", [this] { start(); }, [this] { cancel(); });
    bar_ = parts.bar;
    status_ = parts.status;
    startButton_ = parts.start;
    cancelButton_ = parts.cancel;
    fitToScreen(this, QSize(560, 340));
}

DistillDialog::~DistillDialog() {
    cancel_ = true;
    if (worker_.joinable()) worker_.join();
}

void DistillDialog::setPolicy(const QString& path) {
    policy_->setText(path);
}
void DistillDialog::setRules(int rules) {
    rules_->setValue(rules);
}
void DistillDialog::setEpisodes(int episodes) {
    episodes_->setValue(episodes);
}

void DistillDialog::setProfile(const QString& name) {
    const int i = profile_->findData(name);
    if (i >= 0) profile_->setCurrentIndex(i);
}

bool DistillDialog::start() {
    if (running()) return false;
    if (worker_.joinable()) worker_.join();
    core::MlpPolicy policy;
    std::vector<core::Profile> profiles;
    const QString path = policy_->text();
    try {
        policy = core::loadPolicy(path.toStdString());
        profiles.push_back(core::loadProfile(profile_->currentData().toString().toStdString()));
    } catch (const std::exception& ex) {
        status_->setText(QString::fromStdString(ex.what()));
        return false;
    }
    policy.name = QFileInfo(path).fileName().section('.', 0, 0).toStdString();
    core::DistillSettings s;
    s.tree.rules = rules_->value();
    s.episodes = episodes_->value();
    cancel_ = false;
    done_ = false;
    result_.reset();
    error_.clear();
    bar_->setValue(0);
    status_->setText("Distilling " + QFileInfo(path).fileName() + "…");
    startButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    const core::Experiment e = experiment_();
    worker_ = std::thread([this, policy, profiles, e, s] {
        core::DistillResult r;
        QString error;
        try {
            r = core::distillPolicy(policy, e, profiles, s, 0, &cancel_,
                                    [this, budget = s.episodes](const core::DistillRound& d) {
                                        QMetaObject::invokeMethod(
                                            this, [this, d, budget] { onProgress(d, budget); },
                                            Qt::QueuedConnection);
                                    });
        } catch (const std::exception& ex) {
            error = QString::fromStdString(ex.what());
        }
        QMetaObject::invokeMethod(
            this, [this, r, error] { onFinished(r, error); }, Qt::QueuedConnection);
    });
    return true;
}

void DistillDialog::cancel() {
    if (!running()) return;
    cancel_ = true;
    status_->setText("Stopping after this stage; the best rule set so far is still opened…");
}

void DistillDialog::onProgress(const core::DistillRound& r, long long budget) {
    if (budget > 0) bar_->setValue(int(std::min(99LL, 100 * r.episodes / budget)));
    QString line = QString::fromStdString(core::describe(r));
    line[0] = line[0].toUpper();
    status_->setText(line);
}

void DistillDialog::onFinished(const core::DistillResult& r, const QString& error) {
    done_ = true;
    error_ = error;
    startButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    bar_->setValue(100);
    if (!error.isEmpty()) {
        status_->setText("Not distilled: " + error);
        emit finished();
        return;
    }
    result_ = r;
    const QString figure = r.polishedValidation < 0
                               ? QString("not validated")
                               : QString("%1 on %2 validation layouts")
                                     .arg(pct(r.polishedValidation))
                                     .arg(core::DistillSettings{}.validationTrials);
    const QString line = QString("%1 rules, %2 (%3 episodes%4)")
                             .arg(r.rules.rules.size())
                             .arg(figure)
                             .arg(r.episodes)
                             .arg(r.cancelled ? ", stopped early" : "");
    status_->setText("Distilled: " + line + ". It is open in the editor, not yet saved.");
    emit distilled(QString::fromStdString(r.text), QString::fromStdString(r.rules.name), line);
    emit finished();
}

}  // namespace samuel::app
