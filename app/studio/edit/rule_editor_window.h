#pragma once
/// A window editing one rule-set file: the text view with live validation and the table view
/// of the same document (one undo stack for both), File actions (New, Open, Save, Save As,
/// Revert), a modified marker and a prompt before unsaved edits are lost.

#include <QKeySequence>
#include <QList>
#include <QMainWindow>
#include <QPair>
#include <functional>

#include "core/learn/run/experiment.h"
#include "core/rules/rule_set.h"

class QMenu;
class QTabWidget;

namespace samuel::editor {
class RuleSetDocument;
class RuleTableView;
class RuleTextEditor;
}  // namespace samuel::editor

namespace samuel::app {

class DistillDialog;
class PolishDialog;
class TestDrivePanel;

/// One rule set in its own window. GUI thread only.
class RuleEditorWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit RuleEditorWindow(QWidget* parent = nullptr);
    ~RuleEditorWindow() override;

    /// The text a new rule set starts from: a reminder of the syntax and one rule.
    static QString newRuleSetText();
    /// Opens a file; false (with a message box unless quiet) when it cannot be read.
    bool openFile(const QString& path, bool quiet = false);
    /// Shows text that has no file yet (e.g. a member of the population), named `name`; its
    /// statistics are rounded as the table shows them (editor::roundStatistics). `kept`: the
    /// text is kept elsewhere (a run's member or champion), so closing it untouched loses
    /// nothing and asks nothing; else it counts as unsaved from the start.
    void setUnsavedText(const QString& text, const QString& name, bool kept = false);
    /// Saves to the current file (asks for one if there is none); false when not saved.
    bool save();
    /// Saves to `path` and makes it the current file.
    bool saveTo(const QString& path);
    /// Saves a copy under `path` (Save as): the rule set is renamed after the file first, so
    /// the copy and the original never share a name; false when not saved.
    bool saveAs(const QString& path);
    /// Reloads the file, dropping edits.
    void revert();

    QString filePath() const { return path_; }
    editor::RuleTextEditor* editor() const { return editor_; }
    editor::RuleTableView* table() const { return table_; }
    editor::RuleSetDocument* document() const { return doc_; }
    /// Shows the text (0) or the table (1).
    void showView(int view);
    /// Whether a run is going on that an edited rule set can be put into (Run menu).
    void setRunActive(bool active);
    /// The name the rule set was opened under (a member's, a file's).
    QString sourceName() const { return name_; }
    /// Where test drives take their task, profile and trials (the main window's experiment;
    /// without one, the paper's).
    void setExperimentSource(std::function<core::Experiment()> source);
    /// Test-drives the rule set on `trials` test trials (the pane opens); false with errors.
    bool testDrive(int trials);
    TestDrivePanel* testDrivePanel() const { return drive_; }
    /// Opens Run -> Polish the numbers... on the current text (nullptr, said in the status bar,
    /// when the text has errors); a win arrives through applyPolish().
    PolishDialog* polishNumbers();
    /// Opens File -> New from a policy...; its rule set arrives as a new unsaved text (asking
    /// first when the current text has unsaved edits).
    DistillDialog* newFromPolicy();
    /// Replaces `before` by the polished `after` as one undoable step and marks the changed
    /// numbers; refused (false, said) when the text is no longer `before`.
    bool applyPolish(const QString& before, const QString& after, const QString& summary);
    /// Highlights rule `row` in the text and the table (-1: none).
    void highlightRule(int row);
    /// The editor's keyboard shortcuts for Help → Keyboard shortcuts, e.g. ("Editor: File →
    /// Save as…", Ctrl+Shift+S): read from the menus of a window made for the purpose, so the
    /// list is never out of date, plus the keys no menu holds (Ctrl+Space, F2). GUI thread only.
    static QList<QPair<QString, QKeySequence>> shortcutList();
    /// The same list, read from this window's menus.
    QList<QPair<QString, QKeySequence>> shortcuts() const;
    /// When true, closing with unsaved edits asks first (off in tests).
    void setAskBeforeDiscarding(bool ask) { ask_ = ask; }

signals:
    /// A file was saved (its path).
    void saved(const QString& path);
    /// The user asked to add this (saved) rule set to the experiment's seeds.
    void useAsSeed(const QString& path);
    /// The user asked to run this rule set on the connected robot.
    void deployRequested(const samuel::core::RuleSet& rs, const QString& name);
    /// The user asked to put this rule set into the running evolution ("replace": in place of
    /// `source`'s offspring; "add": as one more member).
    void putIntoRun(const QString& rulesText, const QString& source, const QString& mode);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    bool maybeDiscard();
    // The menus, in menu-bar order (rule_editor_menus.cpp).
    void buildFileMenu();
    void buildEditMenu();  // and Rules
    void buildRunMenu();
    void buildViewAndHelpMenus();
    void addPolishAction(QMenu* run);
    void addDistillAction(QMenu* file);
    core::Experiment currentExperiment() const;
    void updateTitle();
    void updateModified();

    editor::RuleSetDocument* doc_;
    editor::RuleTextEditor* editor_;
    editor::RuleTableView* table_;
    QTabWidget* views_;
    bool unsavedOrigin_ = false;  // text that came from no file counts as unsaved
    QAction* replaceInRun_ = nullptr;
    TestDrivePanel* drive_ = nullptr;
    std::function<core::Experiment()> experiment_;
    QAction* addToRun_ = nullptr;
    QString path_;
    QString name_;
    bool ask_ = true;
};

}  // namespace samuel::app
