#pragma once
/// One rule set being edited: its text (a QTextDocument, the single source of truth), the
/// parse of that text, and the one undo stack every edit goes through, whichever view made it.
/// The text view types into the document; the table view edits rules, which become text
/// replacements here. Both views redraw from the same parse, so they never disagree.

#include <QObject>
#include <QString>
#include <vector>

#include "core/rules/rule_text.h"

class QTextDocument;
class QUndoStack;

namespace samuel::editor {

/// A rule's place in the document, in QString positions (UTF-16), [begin, end).
struct RuleRange {
    int begin = 0;
    int end = 0;
};

/// `text` with the statistics after WITH (mu, var, strength, activity) rounded to three
/// significant digits, as the table shows them; everything else is left as written. For reading
/// rule sets the program printed exactly (a member of the population) in the editor.
QString roundStatistics(const QString& text);

/// The document of a rule-set editor. GUI thread only.
class RuleSetDocument : public QObject {
    Q_OBJECT
public:
    explicit RuleSetDocument(QObject* parent = nullptr);
    ~RuleSetDocument() override;

    QTextDocument* textDocument() const { return doc_; }
    QUndoStack* undoStack() const { return stack_; }

    /// Replaces the whole text and forgets the undo history (opening a file); clean after.
    void load(const QString& text);
    QString text() const;

    /// The parse of the current text; its rules and spans are those the table shows.
    const core::ParseResult& parsed() const { return parsed_; }
    const core::RuleSet& ruleSet() const { return parsed_.ruleSet; }
    int errorCount() const { return parsed_.errorCount(); }
    int ruleCount() const { return int(parsed_.ruleSet.rules.size()); }
    /// Where rule `row` stands in the text.
    RuleRange rangeOf(int row) const { return ranges_.at(std::size_t(row)); }

    /// Table edits: each is one undoable step named `label`, applied as a text replacement so
    /// comments and the other rules stay exactly as written. False when the row is invalid or
    /// the text has errors (the rules' places are then not all known).
    bool replaceRule(int row, const core::Rule& rule, const QString& label);
    /// Inserts `rule` before row `row` (row == ruleCount() appends).
    bool insertRule(int row, const core::Rule& rule, const QString& label);
    bool removeRule(int row, const QString& label);
    /// Moves rule `from` so that it ends up at index `to` of the new order.
    bool moveRule(int from, int to, const QString& label);

    /// Replaces [pos, pos + length) by `text` as one undoable step (also used by the table).
    void replaceText(int pos, int length, const QString& text, const QString& label);

signals:
    /// After every change of the text, with the new parse.
    void reparsed();
    /// Where the cursor belongs after an undo or redo (a QString position).
    void cursorHint(int position);

private:
    friend class TextStep;
    void onContentsChanged();
    void reparse();
    /// Applies a replacement without recording it (undo and redo do this).
    void apply(int pos, int length, const QString& text);
    bool editable(int row) const;

    QTextDocument* doc_;
    QUndoStack* stack_;
    QString shadow_;  // the text as of the last recorded step
    bool applying_ = false;
    core::ParseResult parsed_;
    std::vector<RuleRange> ranges_;
};

}  // namespace samuel::editor
