#pragma once
/// The editor's Run -> Polish the numbers...: polish (core/learn/polish/polish.h) on a background
/// thread with progress and Cancel, under a chosen training profile and budget. When the
/// polished numbers win polish's fresh comparison, `polished` hands the text over (the editor
/// applies it as one undoable step); otherwise the dialog says the input was kept.
#include <QDialog>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <thread>

#include "core/learn/ga/settings.h"
#include "core/learn/polish/polish.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace samuel::app {

/// A dialog of its own. GUI thread only; the search runs on a thread of its own.
class PolishDialog : public QDialog {
    Q_OBJECT
public:
    /// Polishes `text` under experiment() (its task, interpreter, test profile; the training
    /// profile as chosen in the dialog).
    PolishDialog(QString text, std::function<core::Experiment()> experiment,
                 QWidget* parent = nullptr);
    ~PolishDialog() override;

    /// Starts the search with the dialog's settings; false when one is running.
    bool start();
    /// Stops the search after its current candidate; the best so far is still compared.
    void cancel();
    bool running() const { return worker_.joinable() && !done_; }
    /// The outcome, once finished.
    const std::optional<core::PolishResult>& result() const { return result_; }
    /// Why nothing was polished (the rule set could not be read, …), once finished; empty
    /// when the search ran.
    const QString& error() const { return error_; }
    void setEpisodes(int episodes);
    /// Chooses the training profile by name ("paper", "reality", "general", ...).
    void setProfile(const QString& name);
    /// Chooses which numbers move as one (equal ones by default).
    void setLinking(core::GeneLinking linking);

signals:
    /// The polished text won: text, and a line saying by how much.
    void polished(const QString& text, const QString& summary);
    /// The search ended (won, kept, or cancelled).
    void finished();

private:
    void onProgress(const core::PolishProgress& p);
    void onFinished(const core::PolishResult& r, const QString& error);

    QString text_;
    std::function<core::Experiment()> experiment_;
    QSpinBox* episodes_ = nullptr;
    QComboBox* profile_ = nullptr;
    QComboBox* link_ = nullptr;
    QProgressBar* bar_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* startButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool done_ = false;
    std::optional<core::PolishResult> result_;
    QString error_;
};

}  // namespace samuel::app
