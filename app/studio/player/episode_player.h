#pragma once
/// Watches one rule set cross one room: the room view, play / pause / single-step, a speed
/// from real time to as fast as it draws, a timeline to scrub the recorded episode, and beside
/// it the virtual sensors and the rule that fired, highlighted in the rule set.

#include <QStringList>
#include <QWidget>
#include <cstdint>
#include <optional>
#include <utility>

#include "app/studio/player/watch_target.h"
#include "core/learn/run/experiment.h"
#include "core/reference/mlp_policy.h"
#include "core/sim/episode.h"

class QLabel;
class QSpinBox;
class QTableView;
class QTableWidget;
class QComboBox;
class QCheckBox;
class QHBoxLayout;

namespace samuel::simview {
class RoomView;
}
namespace samuel::editor {
class RuleSetModel;
}

namespace samuel::app {

class PlaybackBar;
class SensorPanel;

/// Replays episodes on the GUI thread from a timer (an episode is cheap to simulate).
class EpisodePlayer : public QWidget {
    Q_OBJECT
public:
    explicit EpisodePlayer(QWidget* parent = nullptr);

    /// Task and profile the episodes run in.
    void setExperiment(const core::Experiment& e);
    /// Watches rs (titled `who`) on the trial with layout seed `layoutSeed`.
    void watch(const core::RuleSet& rs, const QString& who, std::uint64_t layoutSeed);
    /// Watches rs on the current trial seed.
    void watch(const core::RuleSet& rs, const QString& who);
    /// Shows `what` in the Watch box without emitting anything.
    void setWatchChoice(const WatchTarget& what);
    /// Watches a hand-coded baseline (core::makeBaseline name) on the current trial seed.
    void watchBaseline(const std::string& name, const QString& who);
    /// Watches a reference learner's policy on the current trial seed.
    void watchPolicy(const core::MlpPolicy& policy, const QString& who);

    void play();
    void pause();
    /// When on, playback starts by itself and loops (used while a run is going).
    void setAutoPlay(bool on);
    /// Shows step k of the recorded episode.
    void showStep(int k);
    int currentStep() const { return step_; }
    const core::Trace& trace() const { return trace_; }
    simview::RoomView* roomView() const { return room_; }

signals:
    /// The user chose a different thing to watch in the Watch box.
    void watchRequested(const samuel::app::WatchTarget& what);
    /// Playback reached the last step of the watched episode.
    void episodeEnded();
    /// Double-click, Enter/F2 or the context menu on a rule: edit the watched rule set there.
    void editRequested(const samuel::core::RuleSet& rs, const QString& who, int rule);

private:
    // The constructor's parts.
    void makeRuleTable();
    QHBoxLayout* makeWatchRow();
    QWidget* makeRightPane();
    void rerun();
    void tick();

    core::Experiment experiment_;
    core::RuleSet rules_;
    std::string baseline_;                   ///< when set, the baseline replaces rules_
    std::optional<core::MlpPolicy> policy_;  ///< when set, the policy replaces rules_
    std::optional<std::pair<core::MlpPolicy, QString>> policyChoice_;  ///< the Watch box's policy
    core::Trace trace_;
    int step_ = 0;
    bool autoPlay_ = false;
    simview::RoomView* room_;
    editor::RuleSetModel* ruleModel_;
    QTableView* ruleTable_;
    SensorPanel* sensors_;
    QLabel* title_;
    QLabel* outcome_;
    PlaybackBar* bar_;
    QSpinBox* seedBox_;
    QComboBox* watchBox_;
};

}  // namespace samuel::app
