// The operator's row: set the room up, start, skip, stop; correct a judged outcome.
#include "app/studio/robot/robot_operator_bar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace samuel::app {

RobotOperatorBar::RobotOperatorBar(QWidget* parent) : QWidget(parent) {
    question_ = new QLabel;
    question_->setObjectName("operatorQuestion");
    question_->setWordWrap(true);
    start_ = new QPushButton("Start trial");
    start_->setObjectName("operatorStart");
    start_->setToolTip("The room is set up and the robot stands at the start facing the goal");
    skip_ = new QPushButton("Skip");
    skip_->setToolTip("Leave this layout out (recorded as skipped) and ask for the next");
    stop_ = new QPushButton("Stop series");
    export_ = new QPushButton("Export room…");
    export_->setToolTip(
        "The layout at scale as SVG, every box measured from the start in "
        "metres and feet, to lay it out with a tape measure");
    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    for (QPushButton* b : {start_, skip_, stop_, export_}) buttons->addWidget(b);
    buttons->addStretch(1);

    correction_ = new QWidget;
    judged_ = new QLabel;
    judged_->setObjectName("operatorJudged");
    judged_->setWordWrap(true);
    outcome_ = new QComboBox;
    outcome_->addItems({"success", "collision", "timeout"});
    record_ = new QPushButton("Correct");
    record_->setObjectName("operatorCorrect");
    record_->setToolTip(
        "Record the outcome you saw instead of the judged one (kept beside it "
        "in the deploy file)");
    auto* fix = new QHBoxLayout(correction_);
    fix->setContentsMargins(0, 0, 0, 0);
    fix->addWidget(judged_, 1);
    fix->addWidget(outcome_);
    fix->addWidget(record_);

    auto* rows = new QVBoxLayout(this);
    rows->setContentsMargins(0, 0, 0, 0);
    rows->addWidget(question_);
    rows->addLayout(buttons);
    rows->addWidget(correction_);
    connect(start_, &QPushButton::clicked, this, &RobotOperatorBar::start);
    connect(skip_, &QPushButton::clicked, this, &RobotOperatorBar::skip);
    connect(stop_, &QPushButton::clicked, this, &RobotOperatorBar::stopSeries);
    connect(export_, &QPushButton::clicked, this, &RobotOperatorBar::exportRoom);
    connect(record_, &QPushButton::clicked, this, [this] {
        if (outcome_->currentText() == judgedOutcome_) return;
        emit correct(outcome_->currentText());
        judged_->setText(judged_->text() +
                         QString(" → corrected to <b>%1</b>").arg(outcome_->currentText()));
        judgedOutcome_ = outcome_->currentText();
        record_->setEnabled(false);
    });
    clear();
}

void RobotOperatorBar::askSetup(int trial, int trials, std::uint64_t layoutSeed) {
    setVisible(true);
    question_->setText(QString("<b>Set the room up for trial %1 of %2</b>: layout %3 as drawn "
                               "below; the robot at the start, facing the goal. Then Start.")
                           .arg(trial + 1)
                           .arg(trials)
                           .arg(layoutSeed));
    for (QPushButton* b : {start_, skip_, stop_, export_}) b->setVisible(true);
}

void RobotOperatorBar::running(int trial, int trials) {
    question_->setText(QString("Trial %1 of %2 running: the host judges it; STOP ends it.")
                           .arg(trial + 1)
                           .arg(trials));
    for (QPushButton* b : {start_, skip_}) b->setVisible(false);
}

void RobotOperatorBar::judged(int trial, const QString& outcome) {
    judgedOutcome_ = outcome;
    judged_->setText(QString("Trial %1 judged <b>%2</b>").arg(trial + 1).arg(outcome));
    outcome_->setCurrentText(outcome);
    record_->setEnabled(true);
    correction_->setVisible(true);
}

void RobotOperatorBar::done(const QString& summary) {
    question_->setText(summary);
    for (QPushButton* b : {start_, skip_, stop_, export_}) b->setVisible(false);
}

void RobotOperatorBar::clear() {
    question_->clear();
    correction_->setVisible(false);
    setVisible(false);
}

QString RobotOperatorBar::question() const {
    return question_->text();
}

}  // namespace samuel::app
