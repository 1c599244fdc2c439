// The main window's way to the transfer view: Run -> Measure transfer... and --transfer.
#include <QFileInfo>

#include "app/studio/measure/transfer_window.h"
#include "app/studio/robot/robot_panel.h"
#include "app/studio/shell/main_window.h"
#include "core/rules/rule_text.h"

namespace samuel::app {

TransferWindow* MainWindow::openTransfer(const QStringList& profiles, QString* error) {
    if (!transfer_) {
        transfer_ = new TransferWindow(this);
        transfer_->setAttribute(Qt::WA_DeleteOnClose, false);
    }
    if (!profiles.isEmpty() && !transfer_->setProfiles(profiles, error)) return nullptr;
    transfer_->setExperiment(experiment_);
    // The champion on show, as the robot panel would deploy it; else what was chosen before.
    if (const auto d = deployableChampion()) {
        const QString label =
            d->name + (runDir_.isEmpty() ? QString() : " of " + QFileInfo(runDir_).fileName());
        if (transfer_->subjectLabel() != label ||
            transfer_->subjectRules() != core::printRuleSet(d->rules))
            transfer_->setRules(d->rules, experiment_, label);
    }
    transfer_->show();
    transfer_->raise();
    return transfer_;
}

}  // namespace samuel::app
