// The editor's Run -> Polish the numbers...: the dialog, and its result as one undoable step.
#include <QAction>
#include <QMenu>
#include <QStatusBar>

#include "app/studio/edit/polish_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"
#include "editor/rule_set_document.h"
#include "editor/rule_text_editor.h"

namespace samuel::app {

core::Experiment RuleEditorWindow::currentExperiment() const {
    return experiment_
               ? experiment_()
               : core::loadExperiment(core::resourcePath("experiments/paper.experiment.json"));
}

void RuleEditorWindow::addPolishAction(QMenu* run) {
    run->addAction("&Polish the numbers…", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P), this,
                   [this] { polishNumbers(); })
        ->setToolTip(
            "Move the rule set's numbers together with an evolution strategy, in the "
            "background; kept only if the result wins on the same fresh trials");
}

PolishDialog* RuleEditorWindow::polishNumbers() {
    if (editor_->errorCount() > 0) {
        statusBar()->showMessage("Fix the errors first: only a valid rule set can be polished",
                                 5000);
        return nullptr;
    }
    const QString before = doc_->text();
    auto* d = new PolishDialog(
        before, [this] { return currentExperiment(); }, this);
    d->setAttribute(Qt::WA_DeleteOnClose);
    connect(d, &PolishDialog::polished, this,
            [this, before](const QString& after, const QString& summary) {
                applyPolish(before, after, summary);
            });
    d->show();
    return d;
}

bool RuleEditorWindow::applyPolish(const QString& before, const QString& after,
                                   const QString& summary) {
    if (doc_->text() != before) {
        statusBar()->showMessage(
            "The text changed while polishing: the polished numbers were not applied", 8000);
        return false;
    }
    doc_->replaceText(0, int(before.size()), after, "Polish the numbers");
    // Polish speaks UTF-8 byte offsets; the editor QString positions.
    const std::string a = after.toStdString();
    QList<QPair<int, int>> marks;
    for (const auto& [b, e] : core::changedNumbers(before.toStdString(), a))
        marks.append({int(QString::fromUtf8(a.data(), qsizetype(b)).size()),
                      int(QString::fromUtf8(a.data(), qsizetype(e)).size())});
    editor_->highlightRanges(marks);
    showView(0);
    statusBar()->showMessage(summary, 20000);
    return true;
}

}  // namespace samuel::app
