#pragma once
/// The operator of `samuel deploy` on a robot the host judges: before each trial the room must
/// be set up, so someone is asked. `ask`: a person at the terminal (a prompt on stderr naming
/// the trial and its layout; Enter starts, s skips, q stops the series). `json`: a program (one
/// line on stderr that is a JSON object {"event": "setup", ...}; one line back on stdin:
/// start, skip or stop). No other stderr line of deploy starts with '{'.

#include <QObject>
#include <QStringList>
#include <cstdint>

#include "core/sim/task.h"

namespace samuel::app {
class LineReader;
}

namespace samuel::app::cli {

/// What the operator said.
enum class OperatorAnswer { Start, Skip, Stop };

/// Asks before each trial; answers arrive as signals.
class DeployOperator : public QObject {
    Q_OBJECT
public:
    enum class Mode { Ask, Json };
    DeployOperator(Mode mode, const core::Task& task, QObject* parent = nullptr);

    /// Asks to set the room of `layoutSeed` up for trial `trial` (0-based) of `trials`.
    void ask(int trial, int trials, std::uint64_t layoutSeed);
    /// Tells a JSON operator how a trial ended (a person reads the progress line).
    void tell(int trial, const std::string& outcome, int decisions);

signals:
    void answered(samuel::app::cli::OperatorAnswer answer);
    /// Stdin ended: no answer will come.
    void gone();

private:
    void onLine(const QString& line);

    void answer(const QString& line);

    Mode mode_;
    core::Task task_;
    LineReader* input_;
    bool waiting_ = false;
    bool ended_ = false;  // stdin is closed
    QStringList early_;   // a program's answers that came before their question
};

}  // namespace samuel::app::cli
