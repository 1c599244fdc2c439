#pragma once
/// The editor's File -> New from a policy...: distill (core/distill/distill.h) on a background
/// thread with progress and Cancel, from a chosen policy file under a rule budget and a
/// training profile. When it ends, `distilled` hands the annotated rule set over; the editor
/// opens it as a new, unsaved rule set.
#include <QDialog>
#include <QString>
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "core/distill/distill.h"
#include "core/learn/ga/settings.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace samuel::app {

/// A dialog of its own. GUI thread only; distilling runs on a thread of its own.
class DistillDialog : public QDialog {
    Q_OBJECT
public:
    /// Distils under experiment() (its task and interpreter; the profile as chosen here).
    explicit DistillDialog(std::function<core::Experiment()> experiment, QWidget* parent = nullptr);
    ~DistillDialog() override;

    /// Starts with the dialog's settings; false (said) when one is running or the policy
    /// cannot be read.
    bool start();
    /// Ends after the current stage; the best rule set so far is still handed over.
    void cancel();
    bool running() const { return worker_.joinable() && !done_; }
    /// The outcome, once finished.
    const std::optional<core::DistillResult>& result() const { return result_; }
    /// Why nothing was distilled, once finished; empty when it ran.
    const QString& error() const { return error_; }
    void setPolicy(const QString& path);
    void setRules(int rules);
    void setEpisodes(int episodes);
    /// Chooses the training profile by name ("paper", "general", ...).
    void setProfile(const QString& name);

signals:
    /// The rule set's text, its name, and a line saying how well it did.
    void distilled(const QString& text, const QString& name, const QString& summary);
    /// Distilling ended (done, cancelled or failed).
    void finished();

private:
    void onProgress(const core::DistillRound& r, long long budget);
    void onFinished(const core::DistillResult& r, const QString& error);

    std::function<core::Experiment()> experiment_;
    QLineEdit* policy_ = nullptr;
    QSpinBox* rules_ = nullptr;
    QSpinBox* episodes_ = nullptr;
    QComboBox* profile_ = nullptr;
    QProgressBar* bar_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* startButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool done_ = false;
    std::optional<core::DistillResult> result_;
    QString error_;
};

}  // namespace samuel::app
