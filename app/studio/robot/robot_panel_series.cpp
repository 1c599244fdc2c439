// The connection panel's series: what Deploy sends, the trials of a series, its tally beside
// the simulation's, the lost link and the resume, the deploy saved.
#include "app/studio/robot/robot_panel.h"

#include <QCheckBox>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>

#include "app/robot/robot_client.h"
#include "app/studio/robot/robot_operator_bar.h"
#include "core/learn/measure/trials.h"
#include "core/rules/rule_text.h"
#include "core/sim/layout.h"

namespace samuel::app {

namespace {
// What a deployable is called: its name, else the champion of its generation.
QString titleOf(const Deployable& d) {
    if (!d.name.isEmpty()) return d.name;
    return d.generation >= 0 ? QString("champion of generation %1").arg(d.generation)
                             : QString("a rule set");
}
}  // namespace

void RobotPanel::setDeployable(const std::optional<Deployable>& deployable) {
    deployable_ = deployable;
    sends_->setText(deployableText());
    if (deployable_ && !deployable_->file.isEmpty()) sends_->setToolTip(deployable_->file);
    updateState();
}

QString RobotPanel::deployableText() const {
    if (!deployable_) return "Nothing to deploy yet: no champion";
    const Deployable& d = *deployable_;
    const QString name = titleOf(d);
    QStringList about;
    if (!d.file.isEmpty()) about << QFileInfo(d.file).fileName();
    if (d.simulatedSuccess >= 0 && d.simulatedTrials > 0)
        about << QString("%1 % on %2 simulated trials")
                     .arg(d.simulatedSuccess * 100, 0, 'f', 1)
                     .arg(d.simulatedTrials);
    return "Deploy sends: " + name + (about.isEmpty() ? "" : " (" + about.join(", ") + ")");
}

void RobotPanel::setRunDirectory(const QString& dir) {
    runDir_ = dir;
}

void RobotPanel::deploy(int trials) {
    if (!deployable_) {
        addLog("Nothing to deploy yet: no champion");
        return;
    }
    const Deployable& d = *deployable_;
    // The log names what goes: the panel's own line, without its prefix.
    const QString what = deployableText().mid(QString("Deploy sends: ").size());
    beginSeries(d.rules, what, d.file, d.generation, trials);
}

void RobotPanel::championChanged(const Deployable& champion) {
    if (eachChampion_->isChecked() && championQueued_ && deployable_)
        addLog(QString("Skipped the %1: a newer champion came while the robot was busy")
                   .arg(titleOf(*deployable_)));
    setDeployable(champion);
    if (!eachChampion_->isChecked() || !client_->isConnected()) return;
    if (client_->trialRunning() || active_) {
        // Busy: the newest champion goes once the series on the robot ends.
        if (!championQueued_)
            addLog(QString("The %1 waits: the robot is busy").arg(titleOf(champion)));
        championQueued_ = true;
        return;
    }
    championQueued_ = false;
    deploy(1);
}

void RobotPanel::deployRuleSet(const core::RuleSet& rs, const QString& name, int trials,
                               int generation) {
    beginSeries(rs, name, {}, generation, trials);
}

void RobotPanel::beginSeries(const core::RuleSet& rs, const QString& name, const QString& file,
                             int generation, int trials) {
    if (!client_->isConnected() || client_->trialRunning() || active_) return;
    deploying_ = rs;
    series_ = {};
    series_.rulesText = core::printRuleSet(rs);
    series_.name = name.toStdString();
    series_.file = file.toStdString();
    series_.generation = generation;
    series_.url = url_->text().toStdString();
    series_.robot = client_->robot().name;
    series_.simulationProfile = simProfile_.name;
    series_.wanted = trials;
    series_.started = QDateTime::currentDateTime();
    lastFile_.clear();
    active_ = true;
    addLog(QString("Deploying %1 for %2 trial(s)").arg(name).arg(trials));
    client_->clearEstop();
    startTrial(0);
    updateTally();
    updateState();
}

bool RobotPanel::canResume() const {
    return !active_ && !series_.trials.empty() && series_.trials.back().outcome == "interrupted";
}

void RobotPanel::resumeSeries() {
    if (!canResume() || !client_->isConnected() || client_->trialRunning()) return;
    const int from = series_.trials.back().index;
    active_ = true;
    addLog(QString("Resuming the series: trials %1–%2 of %2").arg(from + 1).arg(series_.wanted));
    client_->clearEstop();
    startTrial(from);
    updateTally();
    updateState();
}

void RobotPanel::onTrial(const RobotTrial& t) {
    DeployedTrial d;
    d.index = next_ - 1;
    d.layoutSeed = t.layoutSeed;
    d.outcome = t.outcome;
    d.decisions = t.decisions;
    d.missed = t.missed;
    d.reason = t.reason;
    const bool ended = t.outcome == "success" || t.outcome == "collision" || t.outcome == "timeout";
    if (ended) simulateSameLayout(d, deploying_, task_, simProfile_, series_.masterSeed);
    // A trial run again after an interruption takes the interrupted one's place.
    if (!series_.trials.empty() && series_.trials.back().index == d.index)
        series_.trials.back() = d;
    else
        series_.trials.push_back(d);
    QString line = QString("Trial %1 of %2: %3 after %4 decisions (layout %5)")
                       .arg(d.index + 1)
                       .arg(series_.wanted)
                       .arg(QString::fromStdString(t.outcome))
                       .arg(t.decisions)
                       .arg(t.layoutSeed);
    if (t.missed > 0) line += QString(", %1 reading(s) lost on the link").arg(t.missed);
    if (ended) line += " · simulation: " + QString::fromStdString(d.simulatedOutcome);
    if (!t.reason.empty()) line += ": " + QString::fromStdString(t.reason);
    addLog(line);
    if (ended && hostTrials()) operator_->judged(d.index, QString::fromStdString(t.outcome));
    if (t.outcome == "stopped" || t.outcome == "refused") active_ = false;
    continueSeries(active_ ? next_ : series_.wanted);
}

void RobotPanel::continueSeries(int next) {
    if (next < series_.wanted)
        startTrial(next);
    else
        endSeries();
    updateTally();
    updateState();
    updateRoom();  // the room as it now stands (a trial's layout, or none between trials)
}

void RobotPanel::onInterrupted(const RobotTrial& t) {
    if (!active_) return;
    DeployedTrial d;
    d.index = next_ - 1;
    d.layoutSeed = t.layoutSeed;
    d.outcome = "interrupted";
    d.decisions = t.decisions;
    if (!series_.trials.empty() && series_.trials.back().index == d.index)
        series_.trials.back() = d;
    else
        series_.trials.push_back(d);
    ++series_.interruptions;
    active_ = false;
    addLog(QString("Connection lost during trial %1 of %2: series aborted")
               .arg(d.index + 1)
               .arg(series_.wanted));
    saveSeries();
    updateTally();
    updateState();
}

void RobotPanel::endSeries() {
    active_ = false;
    awaiting_ = -1;
    if (hostTrials()) operator_->done(QString("Series over: %1 reached the goal").arg(tally()));
    saveSeries();
    emit seriesFinished(series_.tally().successes, int(series_.trials.size()));
    // The champion that came during the series, once the robot is free.
    if (championQueued_ && eachChampion_->isChecked() && deployable_) {
        championQueued_ = false;
        QTimer::singleShot(0, this, [this] {
            if (!active_ && client_->isConnected() && !client_->trialRunning()) deploy(1);
        });
    }
}

void RobotPanel::saveSeries() {
    if (runDir_.isEmpty()) return;
    // One file per series: chosen at its first save, rewritten when it is resumed.
    const bool first = lastFile_.isEmpty();
    if (first) lastFile_ = newDeployRecordPath(runDir_, series_.started);
    QString error;
    if (!writeDeployRecord(lastFile_, series_, &error)) {
        addLog("⚠ Deploy not saved: " + error);
        lastFile_.clear();
        return;
    }
    const QString shown = QDir(runDir_).relativeFilePath(lastFile_);
    addLog(first ? "Saved as " + shown : "Saved again as " + shown + " (the series went on)");
}

void RobotPanel::startTrial(int index) {
    const std::uint64_t seed = layoutOf(index);
    boxes_ = core::generateLayout(task_, seed).boxes;
    path_.clear();
    readingsBeforePath_ = 5;
    next_ = index + 1;
    if (hostTrials() && awaiting_ != index) return askOperator(index);
    awaiting_ = -1;
    if (!client_->runTrial(deploying_, seed)) {
        active_ = false;
        addLog(QString("Trial %1 not started: not connected").arg(index + 1));
    }
    updateRoom();
}

std::uint64_t RobotPanel::layoutOf(int trial) {
    return core::trialSeeds(1, core::Stream::User, {std::uint64_t(trial)}).layout;
}

QString RobotPanel::tally() const {
    const DeployTally t = series_.tally();
    QString s = QString("%1 / %2").arg(t.successes).arg(t.completed);
    if (!active_ && t.stopped == 0 && t.interrupted == 0 && t.notRun == 0) return s;
    s += " completed";
    if (t.interrupted) s += QString(", %1 interrupted").arg(t.interrupted);
    if (t.stopped) s += QString(", %1 stopped").arg(t.stopped);
    // While the series runs, the trial on the robot is neither done nor "not run".
    const int pending = active_ ? std::max(0, series_.wanted - next_) : t.notRun;
    if (pending) s += QString(active_ ? ", %1 to go" : ", %1 not run").arg(pending);
    return s;
}

QString RobotPanel::simulatedTally() const {
    const DeployTally t = series_.tally();
    return QString("%1 / %2").arg(t.simulatedSuccesses).arg(t.completed);
}

void RobotPanel::updateTally() {
    if (series_.wanted == 0) {
        tally_->setText("No trials yet");
        return;
    }
    const DeployTally t = series_.tally();
    QString rest = tally();
    rest = rest.indexOf(" completed") >= 0 ? rest.mid(rest.indexOf(" completed") + 11) : "";
    tally_->setText(
        QString("<b>Robot</b>: %1 reached the goal<br><b>Simulation</b> (%2 profile, same "
                "layouts): %3<br><small>95 % Wilson intervals%4</small>")
            .arg(tallyWithInterval(t.successes, t.completed))
            .arg(QString::fromStdString(simProfile_.name))
            .arg(tallyWithInterval(t.simulatedSuccesses, t.completed))
            .arg(rest.isEmpty() ? "" : " · " + rest));
}

}  // namespace samuel::app
