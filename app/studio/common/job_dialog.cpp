#include "app/studio/common/job_dialog.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace samuel::app {

JobDialogParts layOutJobDialog(QDialog* dialog, const QString& intro, QFormLayout* form,
                               const QString& startText, const QString& statusName,
                               const std::function<void()>& start,
                               const std::function<void()>& cancel) {
    JobDialogParts p;
    auto* introLabel = new QLabel(intro);
    introLabel->setWordWrap(true);
    p.bar = new QProgressBar;
    p.bar->setRange(0, 100);
    p.bar->setValue(0);
    p.status = new QLabel("Not started");
    p.status->setObjectName(statusName);
    p.status->setWordWrap(true);
    p.start = new QPushButton(startText);
    p.cancel = new QPushButton("Cancel");
    p.cancel->setEnabled(false);
    auto* close = new QPushButton("Close");
    auto* buttons = new QDialogButtonBox;
    buttons->addButton(p.start, QDialogButtonBox::ActionRole);
    buttons->addButton(p.cancel, QDialogButtonBox::ActionRole);
    buttons->addButton(close, QDialogButtonBox::RejectRole);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(introLabel);
    layout->addLayout(form);
    layout->addWidget(p.bar);
    layout->addWidget(p.status);
    layout->addWidget(buttons);
    QObject::connect(p.start, &QPushButton::clicked, dialog, [start] { start(); });
    QObject::connect(p.cancel, &QPushButton::clicked, dialog, [cancel] { cancel(); });
    QObject::connect(close, &QPushButton::clicked, dialog, [dialog, cancel] {
        cancel();
        dialog->reject();
    });
    return p;
}

}  // namespace samuel::app
