#pragma once
/// The text view of a rule set: the rule language with highlighting, completion of sensor and
/// action names, and live validation whose problems are underlined where they are, shown on
/// hover and listed below the text (a click jumps to the place).

#include <QList>
#include <QPair>
#include <QWidget>
#include <vector>

#include "core/rules/rule_text.h"

class QListWidget;
class QPlainTextEdit;
class QTimer;
class QCompleter;
class QLabel;

namespace samuel::editor {

class RuleHighlighter;
class RuleSetDocument;

/// A rule-set text editor with a problems list. GUI thread only.
class RuleTextEditor : public QWidget {
    Q_OBJECT
public:
    /// Edits `doc` (shared with other views, e.g. the table), or a document of its own.
    explicit RuleTextEditor(RuleSetDocument* doc = nullptr, QWidget* parent = nullptr);
    ~RuleTextEditor() override;

    RuleSetDocument* document() const { return doc_; }
    /// Replaces the text (and clears undo history) and validates it at once.
    void setText(const QString& text);
    QString text() const;
    /// The diagnostics of the last validation, in text order.
    const std::vector<core::Diagnostic>& diagnostics() const { return diagnostics_; }
    /// The rule set of the current text (complete only when it has no errors).
    const core::RuleSet& ruleSet() const;
    /// Errors in the current text.
    int errorCount() const;
    /// Validates now instead of after the typing pause.
    void validateNow();
    /// Puts the cursor at a 1-based line and column.
    void jumpTo(int line, int column);
    /// Marks the text in [begin, end) (QString positions) as the rule firing now, and shows
    /// it; begin < 0 clears the mark.
    void highlightRange(int begin, int end);
    /// Marks every [begin, end) of ranges (e.g. the numbers a polish changed) and shows the
    /// first; an empty list clears the marks.
    void highlightRanges(const QList<QPair<int, int>>& ranges);
    /// The marked range's start, or -1.
    int highlightedAt() const { return highlightBegin_; }
    /// The message at a 1-based line and column, or an empty string.
    QString messageAt(int line, int column) const;

    QPlainTextEdit* textEdit() const { return edit_; }
    QListWidget* problemsList() const { return problems_; }

signals:
    /// After each validation.
    void validated(int errors, int warnings);
    /// The text changed (an edit, undo or redo).
    void textChanged();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void complete();
    void insertCompletion(const QString& word);
    /// The popup follows the typing: narrowed to the word before the cursor, or closed.
    void followCompletion();
    /// The part of a word that stands before the cursor ("" after a space), and where that
    /// word starts (a document position).
    QString wordBeforeCursor(int* start = nullptr) const;
    /// Ctrl+Z and friends go to the document's undo stack, not the text widget's own.
    bool routeUndo(QEvent* event);

    RuleSetDocument* doc_;
    QPlainTextEdit* edit_;
    QListWidget* problems_;
    QLabel* summary_;
    RuleHighlighter* highlighter_;
    QTimer* pause_;
    QCompleter* completer_;
    std::vector<core::Diagnostic> diagnostics_;
    int highlightBegin_ = -1;
    int completionStart_ = -1;  // where the word being completed starts
};

}  // namespace samuel::editor
