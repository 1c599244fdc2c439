#pragma once
/// Test-drive from the editor: runs the rule set being edited on N test trials of the current
/// experiment in the background (progress, cancel; the GUI never waits), shows successes,
/// collisions, timeouts and payoff, and replays any trial in a room view of its own while the
/// editor highlights the rule that fires at each step.

#include <QWidget>
#include <functional>
#include <vector>

#include "app/studio/common/background_thread.h"
#include "core/learn/run/experiment.h"
#include "core/rules/rule_set.h"
#include "core/sim/episode.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace samuel::simview {
class RoomView;
}

namespace samuel::app {

/// A test-drive pane. GUI thread only; the trials run on a thread of its own.
class TestDrivePanel : public QWidget {
    Q_OBJECT
public:
    /// `experiment` gives the task, profile and test trials when a drive starts.
    explicit TestDrivePanel(std::function<core::Experiment()> experiment,
                            QWidget* parent = nullptr);
    ~TestDrivePanel() override;

    /// Starts a drive of `rs` on `trials` test trials (stops one under way first).
    void start(const core::RuleSet& rs, int trials);
    /// Stops the drive under way; the trials done so far stay listed.
    void cancel();
    /// The rule set as it is now (after an edit or a polish): the tally on show says it is out
    /// of date when it was driven with other rules.
    void setCurrentRules(const core::RuleSet& now);
    /// True while the tally on show is of rules other than the current ones.
    bool outOfDate() const { return outOfDate_; }
    bool running() const { return running_; }
    /// Results so far, trial by trial.
    const std::vector<core::EpisodeResult>& results() const { return results_; }
    /// Replays trial `t` (its row) in the room view, from step 0.
    void watchTrial(int t);
    /// Shows step k of the trial being watched.
    void showStep(int k);
    const core::Trace& trace() const { return trace_; }
    QString summary() const;
    int trialsWanted() const;

signals:
    /// The rule that fired at the step shown (speed's, else turn's), -1 for none.
    void ruleFired(int rule);
    void finished();
    /// The Test drive button: the owner starts a drive of its current rule set.
    void runRequested();

private:
    void layOut();
    void connectSignals();
    void onResult(int generation, int t, const core::EpisodeResult& r);
    void updateSummary();

    std::function<core::Experiment()> experimentOf_;
    core::Experiment experiment_;
    core::RuleSet rules_;
    bool outOfDate_ = false;
    std::vector<core::EpisodeResult> results_;
    core::Trace trace_;
    int wanted_ = 0;
    int drive_ = 0;  // numbers drives, so a late result of a cancelled one is dropped
    bool running_ = false;
    BackgroundThread worker_;

    QSpinBox* trials_;
    QPushButton* run_;
    QPushButton* stop_;
    QProgressBar* progress_;
    QLabel* summary_;
    QTableWidget* table_;
    simview::RoomView* room_;
    QSlider* slider_;
    QPushButton* play_;
    QTimer* timer_;
    QLabel* stepLabel_;
};

}  // namespace samuel::app
