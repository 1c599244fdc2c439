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

    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("&New rule set", QKeySequence::New, this, [this] {
        if (!maybeDiscard()) return;
        path_.clear();
        setUnsavedText(newRuleSetText(), "new");
    });
    addDistillAction(file);
    file->addAction("&Open…", QKeySequence::Open, this, [this] {
        if (!maybeDiscard()) return;
        const QString p = QFileDialog::getOpenFileName(
            this, "Open rule set", QFileInfo(path_).path(), "Rule sets (*.rules)");
        if (!p.isEmpty()) openFile(p);
    });
    file->addAction("&Save", QKeySequence::Save, this, [this] { save(); });
    QAction* saveAsAction = file->addAction("Save &as…", this, [this] {
        QString p =
            QFileDialog::getSaveFileName(this, "Save rule set", path_, "Rule sets (*.rules)");
        if (p.isEmpty()) return;
        if (!p.endsWith(".rules")) p += ".rules";
        saveAs(p);
    });
    // Some desktops bind no QKeySequence::SaveAs: Ctrl+Shift+S always, and theirs.
    QList<QKeySequence> saveAsKeys{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)};
    for (const QKeySequence& k : QKeySequence::keyBindings(QKeySequence::SaveAs))
        if (!saveAsKeys.contains(k)) saveAsKeys << k;
    saveAsAction->setShortcuts(saveAsKeys);
    file->addAction("&Revert to saved", this, &RuleEditorWindow::revert);
    file->addSeparator();
    file->addAction("Add to the experiment's &seeds", this, [this] {
        // A seed is a file: save first, and only a rule set without errors.
        if (editor_->errorCount() > 0) {
            statusBar()->showMessage("Fix the errors first: a seed must parse", 5000);
            return;
        }
        if ((isWindowModified() || path_.isEmpty()) && !save()) return;
        emit useAsSeed(path_);
    });
    file->addAction("&Deploy to the robot (one trial)", this, [this] {
        if (editor_->errorCount() > 0) {
            statusBar()->showMessage("Fix the errors first", 5000);
            return;
        }
        emit deployRequested(editor_->ruleSet(), name_.isEmpty() ? "the edited rule set" : name_);
    });
    file->addSeparator();
    file->addAction("&Close", QKeySequence::Close, this, &QWidget::close);
    QMenu* edit = menuBar()->addMenu("&Edit");
    QPlainTextEdit* text = editor_->textEdit();
    // One history for both views: the document's undo stack.
    QAction* undo = doc_->undoStack()->createUndoAction(this, "&Undo");
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = doc_->undoStack()->createRedoAction(this, "&Redo");
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction("Cu&t", QKeySequence::Cut, text, &QPlainTextEdit::cut);
    edit->addAction("&Copy", QKeySequence::Copy, text, &QPlainTextEdit::copy);
    edit->addAction("&Paste", QKeySequence::Paste, text, &QPlainTextEdit::paste);
    edit->addAction("Select &all", QKeySequence::SelectAll, text, &QPlainTextEdit::selectAll);
    QMenu* rules = menuBar()->addMenu("&Rules");
    for (QAction* a : table_->rowActions()) rules->addAction(a);
    connect(rules, &QMenu::aboutToShow, this, [this] { showView(1); });
    QMenu* runMenu = menuBar()->addMenu("R&un");
    auto putInto = [this](const QString& mode) {
        if (editor_->errorCount() > 0) {
            statusBar()->showMessage("Fix the errors first: only a valid rule set can join the run",
                                     5000);
            return;
        }
        emit putIntoRun(editor_->text(), name_, mode);
        statusBar()->showMessage(
            "Put into the run: it applies when the next generation is evaluated", 5000);
    };
    replaceInRun_ = runMenu->addAction("&Replace the member in the run", this,
                                       [putInto] { putInto("replace"); });
    replaceInRun_->setToolTip(
        "The edited rule set takes the place of this member's offspring in the next "
        "generation (pause the run first to edit at leisure)");
    addToRun_ =
        runMenu->addAction("&Add to the run as a new member", this, [putInto] { putInto("add"); });
    addToRun_->setToolTip("The edited rule set joins the next generation as one more member");
    setRunActive(false);
    runMenu->addSeparator();
    addPolishAction(runMenu);
    drive_ = new TestDrivePanel([this] { return currentExperiment(); });
    auto* dock = new QDockWidget("Test drive", this);
    dock->setObjectName("testDriveDock");
    dock->setWidget(drive_);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    dock->hide();
    connect(drive_, &TestDrivePanel::runRequested, this,
            [this] { testDrive(drive_->trialsWanted()); });
    connect(drive_, &TestDrivePanel::ruleFired, this, &RuleEditorWindow::highlightRule);
    // An edit or a polish after a drive: its tally is of other rules.
    connect(doc_, &editor::RuleSetDocument::reparsed, drive_,
            [this] { drive_->setCurrentRules(doc_->ruleSet()); });
    runMenu
        ->addAction("Run a &test drive", QKeySequence(Qt::Key_F5), this,
                    [this] { testDrive(drive_->trialsWanted()); })
        ->setToolTip("Run the rule set on test trials of the current experiment in the background");
    // The dock's own toggle would be a second "Test drive": it says what it does.
    QAction* showPane = dock->toggleViewAction();
    showPane->setText("Show the test-drive &pane");
    showPane->setToolTip("Show or hide the test-drive pane and its trials");
    runMenu->addAction(showPane);
    QMenu* view = menuBar()->addMenu("&View");
    QMenu* help = menuBar()->addMenu("&Help");
    help->addAction("&Rule language", QKeySequence::HelpContents, this, [this] {
        auto* d = new RuleReferenceDialog(this);
        d->setAttribute(Qt::WA_DeleteOnClose);
        d->show();
    });
    view->addAction("&Text", QKeySequence(Qt::CTRL | Qt::Key_1), this, [this] { showView(0); });
    view->addAction("Ta&ble", QKeySequence(Qt::CTRL | Qt::Key_2), this, [this] { showView(1); });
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
