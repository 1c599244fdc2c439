// The editor's File -> New from a policy...: the dialog, and its rule set as a new text.
#include <QMenu>
#include <QStatusBar>

#include "app/studio/edit/distill_dialog.h"
#include "app/studio/edit/rule_editor_window.h"

namespace samuel::app {

void RuleEditorWindow::addDistillAction(QMenu* file) {
    file->addAction("New from a &policy…", this, [this] { newFromPolicy(); })
        ->setToolTip("Distil a trained policy into an editable rule set, in the background");
}

DistillDialog* RuleEditorWindow::newFromPolicy() {
    auto* d = new DistillDialog([this] { return currentExperiment(); }, this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    connect(d, &DistillDialog::distilled, this,
            [this](const QString& text, const QString& name, const QString& summary) {
                if (!maybeDiscard()) return;
                path_.clear();
                setUnsavedText(text, name);
                showView(0);
                statusBar()->showMessage("Distilled: " + summary, 20000);
            });
    d->show();
    return d;
}

}  // namespace samuel::app
