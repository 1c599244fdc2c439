// The robot panel's layout: the topic fields and where every widget goes.
#include "app/studio/robot/robot_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QSpinBox>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>
#include <cmath>

#include "app/robot/robot_client.h"
#include "app/studio/robot/robot_operator_bar.h"
#include "core/learn/measure/trials.h"
#include "core/robot/messages.h"
#include "core/robot/robot_spec.h"
#include "core/rules/rule_text.h"
#include "core/sim/layout.h"
#include "core/sim/profile.h"
#include "simview/room_view.h"

namespace samuel::app {

std::pair<QWidget*, QToolButton*> RobotPanel::makeTopicFields() {
    // Topic names, for a robot whose topics live under a namespace; remembered.
    auto* topicsBox = new QWidget;
    auto* topicsForm = new QFormLayout(topicsBox);
    topicsForm->setContentsMargins(0, 0, 0, 0);
    const core::robot::Topics defaults;
    for (std::string_view key : core::robot::topicKeys()) {
        const QString k = QString::fromUtf8(key.data(), qsizetype(key.size()));
        const QString fallback = QString::fromStdString(*core::robot::topicOf(defaults, key));
        auto* edit = new QLineEdit(QSettings().value("robot/topic/" + k, fallback).toString());
        edit->setObjectName("topic_" + k);
        edit->setPlaceholderText(fallback);
        topicsForm->addRow(k, edit);
        topicFields_.emplace_back(std::string(key), edit);
    }
    topicsBox->setVisible(false);
    auto* topicsToggle = new QToolButton;
    topicsToggle->setText("Topics");
    topicsToggle->setCheckable(true);
    topicsToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    topicsToggle->setArrowType(Qt::RightArrow);
    topicsToggle->setToolTip("The link's topic names (docs/robot-protocol.md)");
    connect(topicsToggle, &QToolButton::toggled, this, [topicsBox, topicsToggle](bool on) {
        topicsBox->setVisible(on);
        topicsToggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });
    return {topicsBox, topicsToggle};
}

void RobotPanel::layOut(QWidget* topicsBox, QToolButton* topicsToggle) {
    auto* form = new QFormLayout;
    auto* urlRow = new QHBoxLayout;
    urlRow->addWidget(url_, 1);
    urlRow->addWidget(connect_);
    form->addRow("Robot", urlRow);
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(robotFile_, 1);
    fileRow->addWidget(probe_);
    form->addRow("Robot file", fileRow);
    form->addRow("Secret", secret_);
    form->addRow(topicsToggle, topicsBox);
    topicsRow_ = topicsToggle;
    form->addRow("State", state_);
    form->addRow("Latency", latency_);
    form->addRow("Sensors", sensors_);
    auto* deployRow = new QHBoxLayout;
    deployRow->addWidget(new QLabel("Trials"));
    deployRow->addWidget(trials_);
    deployRow->addWidget(deploy_, 1);
    deployRow->addWidget(resume_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(sends_);
    layout->addLayout(deployRow);
    layout->addWidget(eachChampion_);
    layout->addWidget(stop_);
    layout->addWidget(operator_);
    layout->addWidget(tally_);
    layout->addWidget(room_, 2);
    roomNote_ = new QLabel;
    roomNote_->setObjectName("robotRoomNote");
    roomNote_->setWordWrap(true);
    layout->addWidget(roomNote_);
    layout->addWidget(log_, 1);
}

}  // namespace samuel::app
