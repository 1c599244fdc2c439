// The editor window's menus: File, Edit, Rules, Run (with the test-drive pane), View, Help.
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
#include "app/studio/edit/test_drive_panel.h"
#include "core/resources.h"
#include "editor/rule_set_document.h"
#include "editor/rule_table_view.h"
#include "editor/rule_text_editor.h"

#include "app/studio/edit/rule_editor_window.h"

namespace samuel::app {

void RuleEditorWindow::buildFileMenu() {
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
}

void RuleEditorWindow::buildEditMenu() {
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
}

void RuleEditorWindow::buildRunMenu() {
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
}

void RuleEditorWindow::buildViewAndHelpMenus() {
    QMenu* view = menuBar()->addMenu("&View");
    QMenu* help = menuBar()->addMenu("&Help");
    help->addAction("&Rule language", QKeySequence::HelpContents, this, [this] {
        auto* d = new RuleReferenceDialog(this);
        d->setAttribute(Qt::WA_DeleteOnClose);
        d->show();
    });
    view->addAction("&Text", QKeySequence(Qt::CTRL | Qt::Key_1), this, [this] { showView(0); });
    view->addAction("Ta&ble", QKeySequence(Qt::CTRL | Qt::Key_2), this, [this] { showView(1); });
}

}  // namespace samuel::app
