#pragma once
/// The transfer view (issue #26): one subject — the champion, any rule set, a reference policy
/// or a hand-coded controller — on the same trials under several profiles, as bars with their
/// Wilson 95 % intervals and, for each profile after the first, the paired difference with
/// Newcombe's interval and McNemar's p. Measured on a background thread with progress; export
/// as PNG, SVG or CSV. What `samuel test --profile A --profile B` prints, drawn.
#include <QStringList>
#include <QWidget>
#include <memory>
#include <vector>

#include "app/studio/common/background_thread.h"
#include "core/learn/measure/transfer.h"
#include "core/learn/run/experiment.h"

class QChartView;
namespace samuel::core {
struct MlpPolicy;
}
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QVBoxLayout;

namespace samuel::app {

/// A window of its own. GUI thread only.
class TransferWindow : public QWidget {
    Q_OBJECT
public:
    explicit TransferWindow(QWidget* parent = nullptr);
    ~TransferWindow() override;

    /// The subject: a rule set, played with e's task and interpreter settings.
    void setRules(const core::RuleSet& rs, const core::Experiment& e, const QString& label);
    /// A reference learner's policy, with e's task.
    void setPolicy(const core::MlpPolicy& p, const core::Experiment& e, const QString& label);
    /// A hand-coded controller by its name (core::baselineNames()), with e's task.
    void setController(const QString& name, const core::Experiment& e);
    /// The experiment whose task and interpreter settings a subject chosen in the window uses.
    void setExperiment(const core::Experiment& e) { experiment_ = e; }
    /// What is measured, as shown.
    QString subjectLabel() const { return label_; }
    /// A rule-set subject's text as printed (empty for a policy or a controller): what tells
    /// two champions with the same label apart.
    const std::string& subjectRules() const { return rulesText_; }
    /// The profiles measured, in order: names of shipped profiles or paths (the first is what
    /// the others are compared with). Unknown ones are refused with the reason in *error.
    bool setProfiles(const QStringList& profiles, QString* error = nullptr);
    /// The profiles ticked, in order.
    QStringList profiles() const;
    /// Trials per profile and their master seed (`samuel test --trials --seed`).
    void setTrials(int trials, std::uint64_t seed);
    /// Starts measuring (stopping a measurement under way); measured() follows.
    void measure();
    /// True while a measurement runs.
    bool measuring() const { return busy_; }
    /// The last measurement's results per profile (empty before one).
    const std::vector<core::ProfileTrials>& results() const { return runs_; }
    /// Writes the chart as PNG or SVG; false on failure.
    bool exportImage(const QString& path);
    /// Writes the table (profile, success, interval, collisions, timeouts, difference,
    /// interval, McNemar p) as CSV; false on failure.
    bool exportCsv(const QString& path) const;

signals:
    /// A measurement ended: results() holds it, or is empty when there was nothing to
    /// measure (no subject, no profile) or it failed (the window says why). Not after Cancel.
    void measured();

private:
    QVBoxLayout* makeProfileList();
    // Stops a measurement under way; what it still reports is dropped.
    void cancelJob();
    void setSubject(core::PlayTrial play, const core::Experiment& e, const QString& label);
    void chooseSubject();
    void addProfileFile();
    void finished(std::vector<core::ProfileTrials> runs, const QStringList& names);
    void redraw();
    void chooseExport();
    QString csvText() const;

    core::PlayTrial play_;
    core::Experiment experiment_;
    QString label_;
    std::string rulesText_;
    std::vector<core::ProfileTrials> runs_;
    bool busy_ = false;
    int jobId_ = 0;  // the measurement under way; reports of others are dropped
    std::uint64_t measuredSeed_ = 0;
    QLabel* subject_ = nullptr;
    QListWidget* profileList_ = nullptr;
    QSpinBox* trials_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QPushButton* measureButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* note_ = nullptr;
    QChartView* view_ = nullptr;
    QTableWidget* table_ = nullptr;
    BackgroundThread job_;
};

}  // namespace samuel::app
