#pragma once
/// The operator's row of the connection panel, for a robot whose trials the host judges (a real
/// robot: no trial services). Before each trial it asks for the room to be set up as the trial's
/// layout (drawn in the panel's room view; Export room… writes it at scale), with Start, Skip
/// and Stop series; after a trial it offers to correct the judged outcome (a box touched that
/// the lidar did not report), recorded as corrected in the deploy file.

#include <QWidget>
#include <cstdint>

class QComboBox;
class QLabel;
class QPushButton;

namespace samuel::app {

/// Two rows: the set-up question and the last trial's correction.
class RobotOperatorBar : public QWidget {
    Q_OBJECT
public:
    explicit RobotOperatorBar(QWidget* parent = nullptr);

    /// Asks for trial `trial` (0-based) of `trials` on `layoutSeed`.
    void askSetup(int trial, int trials, std::uint64_t layoutSeed);
    /// The trial asked for runs: the question is answered.
    void running(int trial, int trials);
    /// Trial `trial` ended as the host judged it; offers a correction.
    void judged(int trial, const QString& outcome);
    /// The series is over: nothing to ask; the last trial may still be corrected.
    void done(const QString& summary);
    /// No series: nothing to ask or correct.
    void clear();
    /// The question shown now ("" when none), for tests and the screen alike.
    QString question() const;

signals:
    void start();
    void skip();
    void stopSeries();
    void exportRoom();
    /// The operator says the last judged trial ended as `outcome` instead.
    void correct(const QString& outcome);

private:
    QLabel* question_;
    QPushButton* start_;
    QPushButton* skip_;
    QPushButton* stop_;
    QPushButton* export_;
    QWidget* correction_;
    QLabel* judged_;
    QComboBox* outcome_;
    QPushButton* record_;
    QString judgedOutcome_;
};

}  // namespace samuel::app
