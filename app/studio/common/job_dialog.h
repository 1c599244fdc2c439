#pragma once
/// What the dialogs that run one job in the background share (polish, distill): an intro, a
/// form of settings, a progress bar, a status line and Start / Cancel / Close, laid out alike.
#include <QString>
#include <functional>

class QDialog;
class QFormLayout;
class QLabel;
class QProgressBar;
class QPushButton;

namespace samuel::app {

/// The widgets a job dialog drives while its job runs.
struct JobDialogParts {
    QProgressBar* bar = nullptr;
    QLabel* status = nullptr;  ///< named `statusName`, for tests
    QPushButton* start = nullptr;
    QPushButton* cancel = nullptr;  ///< disabled until a job runs
};

/// Lays out `dialog`: the intro (wrapped), the form, the bar, the status ("Not started") and
/// the buttons. Start and Cancel call `start` and `cancel`; Close calls `cancel`, then rejects.
JobDialogParts layOutJobDialog(QDialog* dialog, const QString& intro, QFormLayout* form,
                               const QString& startText, const QString& statusName,
                               const std::function<void()>& start,
                               const std::function<void()>& cancel);

}  // namespace samuel::app
