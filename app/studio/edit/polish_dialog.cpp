/// The polish dialog: the search on its own thread, its progress, and its outcome said.
#include "app/studio/edit/polish_dialog.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>

#include "app/studio/common/job_dialog.h"
#include "app/studio/common/window_size.h"
#include "core/sim/profile.h"

namespace samuel::app {

namespace {
QString pct(double rate) {
    return QString::number(100 * rate, 'f', 1) + " %";
}
}  // namespace

PolishDialog::PolishDialog(QString text, std::function<core::Experiment()> experiment,
                           QWidget* parent)
    : QDialog(parent), text_(std::move(text)), experiment_(std::move(experiment)) {
    setWindowTitle("Polish the numbers");
    const QString intro(
        "An evolution strategy (CMA-ES) moves the rule set's numbers — interval bounds and "
        "action values, linked numbers as one — on their grids; every candidate plays the same "
        "training layouts. At the end the result and your rule set play the same 1000 fresh "
        "trials, and your rule set is kept unless the result wins. Structure, order and "
        "comments stay as written.");
    episodes_ = new QSpinBox;
    episodes_->setRange(1000, 2000000);
    episodes_->setSingleStep(10000);
    episodes_->setValue(50000);
    episodes_->setSuffix(" episodes");
    episodes_->setToolTip("The training budget; 200,000 episodes take 20-40 s on two cores");
    profile_ = new QComboBox;
    const QString own = QString::fromStdString(experiment_().trainingProfileName);
    profile_->addItem(own + " (the experiment's)", own);
    for (const std::string& name : core::shippedProfileNames())
        if (own.toStdString() != name)
            profile_->addItem(QString::fromStdString(name), QString::fromStdString(name));
    profile_->setToolTip(
        "The simulator the search trains in; general randomises what the robot's "
        "world may differ in (docs/robot-transfer.md)");
    link_ = new QComboBox;
    link_->addItem("Equal numbers of one attribute", int(core::GeneLinking::Equal));
    link_->addItem("Equal and mirror images", int(core::GeneLinking::Mirror));
    link_->addItem("None: every number on its own", int(core::GeneLinking::None));
    link_->setToolTip(
        "Mirror images: a left_ number with the same right_ number, and bearing and turn "
        "values that differ only in sign, move together, so a left-right symmetric rule set "
        "stays symmetric (docs/results.md#polish)");
    auto* form = new QFormLayout;
    form->addRow("Budget", episodes_);
    form->addRow("Training profile", profile_);
    form->addRow("Linked numbers", link_);
    const JobDialogParts parts = layOutJobDialog(
        this, intro, form, "Polish", "polishStatus", [this] { start(); }, [this] { cancel(); });
    bar_ = parts.bar;
    status_ = parts.status;
    startButton_ = parts.start;
    cancelButton_ = parts.cancel;
    fitToScreen(this, QSize(520, 320));
}

PolishDialog::~PolishDialog() {
    cancel_ = true;
    if (worker_.joinable()) worker_.join();
}

void PolishDialog::setEpisodes(int episodes) {
    episodes_->setValue(episodes);
}

void PolishDialog::setProfile(const QString& name) {
    const int i = profile_->findData(name);
    if (i >= 0) profile_->setCurrentIndex(i);
}

void PolishDialog::setLinking(core::GeneLinking linking) {
    const int i = link_->findData(int(linking));
    if (i >= 0) link_->setCurrentIndex(i);
}

bool PolishDialog::start() {
    if (running()) return false;
    if (worker_.joinable()) worker_.join();
    core::Experiment e = experiment_();
    const std::string profile = profile_->currentData().toString().toStdString();
    try {
        if (profile != e.trainingProfileName) {
            e.trainingProfile = core::loadProfile(profile);
            e.trainingProfileName = profile;
        }
    } catch (const std::exception& ex) {
        status_->setText(QString::fromStdString(ex.what()));
        return false;
    }
    core::PolishSettings s;
    s.episodes = episodes_->value();
    s.linking = core::GeneLinking(link_->currentData().toInt());
    cancel_ = false;
    done_ = false;
    result_.reset();
    error_.clear();
    bar_->setValue(0);
    status_->setText("Polishing under " + QString::fromStdString(profile) + "…");
    startButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    const std::string text = text_.toStdString();
    worker_ = std::thread([this, text, e, s] {
        core::PolishResult r;
        QString error;
        try {
            r = core::polishRuleText(
                text, e, s, 0, &cancel_, [this](const core::PolishProgress& p) {
                    QMetaObject::invokeMethod(
                        this, [this, p] { onProgress(p); }, Qt::QueuedConnection);
                });
        } catch (const std::exception& ex) {
            r.text = text;  // nothing was polished: said with the reason
            error = QString::fromStdString(ex.what());
        }
        QMetaObject::invokeMethod(
            this, [this, r, error] { onFinished(r, error); }, Qt::QueuedConnection);
    });
    return true;
}

void PolishDialog::cancel() {
    if (running()) {
        cancel_ = true;
        status_->setText("Stopping after this candidate; the best so far is still compared…");
    }
}

void PolishDialog::onProgress(const core::PolishProgress& p) {
    bar_->setValue(p.iterations > 0 ? 100 * (p.iteration + 1) / p.iterations : 0);
    // What the best candidate scored, on how many trials, and how many were repaired.
    QString line = QString::fromStdString(core::describe(p));
    line[0] = line[0].toUpper();
    status_->setText(line);
}

void PolishDialog::onFinished(const core::PolishResult& r, const QString& error) {
    done_ = true;
    result_ = r;
    error_ = error;
    startButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    bar_->setValue(100);
    if (!error.isEmpty()) {
        status_->setText("Not polished: " + error);
    } else if (r.improved) {
        const QString line = QString(
                                 "Polished: %1 → %2 on the same %3 fresh trials (%4 numbers, "
                                 "%5 episodes%6)")
                                 .arg(pct(r.inputFresh.successRate()))
                                 .arg(pct(r.searchedFresh.successRate()))
                                 .arg(r.inputFresh.trials)
                                 .arg(r.genes)
                                 .arg(r.episodes)
                                 .arg(r.cancelled ? ", stopped early" : "");
        status_->setText(line + ". The new numbers are in the editor, marked; Ctrl+Z undoes them.");
        emit polished(QString::fromStdString(r.text), line);
    } else {
        status_->setText(QString("Kept your rule set: it scored %1 against the search's %2 on the "
                                 "same %3 fresh trials%4")
                             .arg(pct(r.inputFresh.successRate()))
                             .arg(pct(r.searchedFresh.successRate()))
                             .arg(r.inputFresh.trials)
                             .arg(r.cancelled ? " (stopped early)" : ""));
    }
    emit finished();
}

}  // namespace samuel::app
