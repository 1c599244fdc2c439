// The rule-set editor window: one file, its text view and the File actions.
#include "app/studio/edit/rule_editor_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSaveFile>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextDocument>
#include <QUndoStack>

#include "app/studio/common/notice.h"
#include "app/studio/common/rule_reference_dialog.h"
#include "app/studio/common/window_size.h"
#include "app/studio/edit/test_drive_panel.h"
#include "core/resources.h"
#include "editor/rule_set_document.h"
#include "editor/rule_table_view.h"
#include "editor/rule_text_editor.h"

namespace samuel::app {

RuleEditorWindow::RuleEditorWindow(QWidget* parent) : QMainWindow(parent) {
    setAttribute(Qt::WA_DeleteOnClose, false);
    doc_ = new editor::RuleSetDocument(this);
    editor_ = new editor::RuleTextEditor(doc_);
    table_ = new editor::RuleTableView(doc_);
    views_ = new QTabWidget;
    views_->setDocumentMode(true);
    views_->addTab(editor_, "&Text");
    views_->addTab(table_, "Ta&ble");
    views_->setTabToolTip(0, "The rule set as text: highlighting, completion, live validation");
    views_->setTabToolTip(1, "One row per rule: intervals on the sensors' grids, the actions");
    setCentralWidget(views_);
    connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, &RuleEditorWindow::updateModified);
    connect(editor_, &editor::RuleTextEditor::validated, this, [this](int errors, int warnings) {
        statusBar()->showMessage(
            errors + warnings == 0
                ? QString("Valid rule set")
                : QString("%1 error(s), %2 warning(s)").arg(errors).arg(warnings));
    });

    buildFileMenu();
    buildEditMenu();
    buildRunMenu();
    buildViewAndHelpMenus();
    fitToScreen(this, QSize(900, 700));
    updateTitle();
}

RuleEditorWindow::~RuleEditorWindow() {
    // The document outlives this object's part of the destruction: cut its signals first.
    disconnect(doc_, nullptr, this, nullptr);
    disconnect(doc_->undoStack(), nullptr, this, nullptr);
    // The views go before the document they show (it is the first child, so it would die
    // first): a focused text widget or an open completion popup reads it on the way out.
    delete views_;
}

QList<QPair<QString, QKeySequence>> RuleEditorWindow::shortcutList() {
    const RuleEditorWindow w;
    return w.shortcuts();
}

QList<QPair<QString, QKeySequence>> RuleEditorWindow::shortcuts() const {
    QList<QPair<QString, QKeySequence>> out;
    for (QAction* menuAction : menuBar()->actions()) {
        const QMenu* m = menuAction->menu();
        if (!m) continue;
        for (QAction* a : m->actions())
            for (const QKeySequence& k : a->shortcuts())  // every key (Redo: Ctrl+Y too)
                out.append({QString("Editor: %1 → %2")
                                .arg(menuAction->text().remove('&'), a->text().remove('&')),
                            k});
    }
    // Keys that belong to a view, not to a menu.
    out.append({"Editor: Text → Complete a name", QKeySequence(Qt::CTRL | Qt::Key_Space)});
    out.append({"Editor: Table → Edit the cell", QKeySequence(Qt::Key_F2)});
    return out;
}

QString RuleEditorWindow::newRuleSetText() {
    return "ruleset \"new\"\n\n# IF <sensor> <comparison> <value> AND ... THEN "
           "speed = <in/s> AND turn = <deg/s>\nIF forward_sonar >= 24 THEN speed = 5 AND turn = "
           "0\n";
}

bool RuleEditorWindow::openFile(const QString& path, bool quiet) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        if (!quiet)
            warn(this, "Open rule set", QString("%1: cannot read: %2").arg(path, f.errorString()));
        return false;
    }
    path_ = path;
    name_ = QFileInfo(path).fileName();
    editor_->setText(QString::fromUtf8(f.readAll()));
    unsavedOrigin_ = false;
    updateModified();
    updateTitle();
    return true;
}

void RuleEditorWindow::setUnsavedText(const QString& text, const QString& name, bool kept) {
    path_.clear();
    name_ = name;
    // Printed with exact statistics (17 digits); a reader wants the table's.
    editor_->setText(editor::roundStatistics(text));
    // Text in no file counts as unsaved, unless a run keeps it.
    unsavedOrigin_ = !kept;
    updateModified();
    updateTitle();
}

void RuleEditorWindow::setExperimentSource(std::function<core::Experiment()> source) {
    experiment_ = std::move(source);
}

bool RuleEditorWindow::testDrive(int trials) {
    if (doc_->errorCount() > 0) {
        statusBar()->showMessage("Fix the errors first: only a valid rule set can be driven", 5000);
        return false;
    }
    auto* dock = findChild<QDockWidget*>("testDriveDock");
    if (!dock->isVisible()) {
        dock->show();
        // Room for the text above: the pane takes a little under half the height.
        resizeDocks({dock}, {height() * 9 / 20}, Qt::Vertical);
    }
    drive_->start(doc_->ruleSet(), trials);
    return true;
}

void RuleEditorWindow::highlightRule(int row) {
    editor_->highlightRange(row < 0 || row >= doc_->ruleCount() ? -1 : doc_->rangeOf(row).begin,
                            row < 0 || row >= doc_->ruleCount() ? -1 : doc_->rangeOf(row).end);
    if (row >= 0) table_->selectRow(row);
}

void RuleEditorWindow::setRunActive(bool active) {
    replaceInRun_->setEnabled(active);
    addToRun_->setEnabled(active);
}

void RuleEditorWindow::showView(int view) {
    views_->setCurrentIndex(view);
}

void RuleEditorWindow::updateModified() {
    setWindowModified(unsavedOrigin_ || !doc_->undoStack()->isClean());
}

bool RuleEditorWindow::save() {
    if (path_.isEmpty()) {
        QString p = QFileDialog::getSaveFileName(this, "Save rule set", name_ + ".rules",
                                                 "Rule sets (*.rules)");
        if (p.isEmpty()) return false;
        if (!p.endsWith(".rules")) p += ".rules";
        return saveAs(p);  // a first save names the rule set after its file, as Save as does
    }
    return saveTo(path_);
}

bool RuleEditorWindow::saveTo(const QString& path) {
    // Written whole and then renamed: a failed save never leaves half a file behind.
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text) || f.write(editor_->text().toUtf8()) < 0 ||
        !f.commit()) {
        warn(this, "Save rule set", QString("%1: cannot write: %2").arg(path, f.errorString()));
        return false;
    }
    path_ = path;
    name_ = QFileInfo(path).fileName();
    doc_->undoStack()->setClean();
    unsavedOrigin_ = false;
    updateModified();
    updateTitle();
    const int errors = editor_->errorCount();
    statusBar()->showMessage(
        errors ? QString("Saved %1 — it still has %2 error(s)").arg(path).arg(errors)
               : QString("Saved %1").arg(path));
    emit saved(path);
    return true;
}

bool RuleEditorWindow::saveAs(const QString& path) {
    // The copy is named after its file, so it and its original never show as the same name
    // (in generation 0's seeds, say). One undoable step, taken back if the save fails.
    static const QRegularExpression decl(
        R"re(^([ \t]*ruleset[ \t]+)"((?:[^"\\\n]|\\.)*)")re",
        QRegularExpression::MultilineOption | QRegularExpression::CaseInsensitiveOption);
    const QString name = QFileInfo(path).completeBaseName();
    QString quoted = name;
    quoted.replace('\\', "\\\\").replace('"', "\\\"");
    quoted = '"' + quoted + '"';
    const QRegularExpressionMatch m = decl.match(doc_->text());
    bool renamed = false;
    if (!m.hasMatch()) {
        doc_->replaceText(0, 0, "ruleset " + quoted + "\n", tr("Name the rule set after its file"));
        renamed = true;
    } else if (m.captured(2) != quoted.mid(1, quoted.size() - 2)) {
        doc_->replaceText(int(m.capturedStart(2)) - 1, int(m.capturedLength(2)) + 2, quoted,
                          tr("Name the rule set after its file"));
        renamed = true;
    }
    if (saveTo(path)) return true;
    if (renamed) doc_->undoStack()->undo();
    return false;
}

void RuleEditorWindow::revert() {
    if (path_.isEmpty()) return;
    openFile(path_);
}

bool RuleEditorWindow::maybeDiscard() {
    if (!isWindowModified() || !ask_) return true;
    const auto answer = QMessageBox::question(
        this, "Unsaved rule set", QString("Save the changes to %1?").arg(name_),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void RuleEditorWindow::closeEvent(QCloseEvent* event) {
    if (maybeDiscard())
        event->accept();
    else
        event->ignore();
}

void RuleEditorWindow::updateTitle() {
    setWindowTitle(QString("%1[*] — rule set editor").arg(name_.isEmpty() ? "untitled" : name_));
}

}  // namespace samuel::app
