// The rule-set text editor: highlighting, completion, live validation and a problems list.
#include "editor/rule_text_editor.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QContextMenuEvent>
#include <QFontDatabase>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QSplitter>
#include <QStringListModel>
#include <QTextBlock>
#include <QTimer>
#include <QToolTip>
#include <QUndoStack>
#include <QVBoxLayout>

#include "editor/rule_highlighter.h"
#include "editor/rule_set_document.h"

namespace samuel::editor {

namespace {

QStringList vocabulary() {
    QStringList words{"IF", "AND", "THEN", "WITH", "in", "ruleset", "origin", "true"};
    for (core::Fixed f : core::kProtections)
        words << QString::fromLatin1(core::fixedWord(f)).toUpper();
    const core::AttributeTable& t = core::defaultAttributes();
    for (const auto& a : t.attrs) words << QString::fromUtf8(a.name.data(), int(a.name.size()));
    for (const auto& a : t.acts) words << QString::fromUtf8(a.name.data(), int(a.name.size()));
    words.sort(Qt::CaseInsensitive);
    // "speed" is a sensor and an action: one entry (the word is the same either way).
    words.removeDuplicates();
    return words;
}

QString describe(const core::Diagnostic& d) {
    return QString("%1:%2  %3%4")
        .arg(d.line)
        .arg(d.column)
        .arg(d.warning ? "warning: " : "")
        .arg(QString::fromStdString(d.message));
}

}  // namespace

RuleTextEditor::RuleTextEditor(RuleSetDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc ? doc : new RuleSetDocument(this)) {
    edit_ = new QPlainTextEdit;
    edit_->setDocument(doc_->textDocument());
    edit_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    edit_->setLineWrapMode(QPlainTextEdit::NoWrap);
    edit_->setTabChangesFocus(false);
    edit_->viewport()->installEventFilter(this);
    edit_->installEventFilter(this);
    highlighter_ = new RuleHighlighter(edit_->document());

    problems_ = new QListWidget;
    problems_->setObjectName("problems");
    problems_->setToolTip("Errors and warnings of the rule set; click one to go there");
    summary_ = new QLabel;
    connect(problems_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        jumpTo(item->data(Qt::UserRole).toInt(), item->data(Qt::UserRole + 1).toInt());
    });
    connect(problems_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        jumpTo(item->data(Qt::UserRole).toInt(), item->data(Qt::UserRole + 1).toInt());
    });

    completer_ = new QCompleter(vocabulary(), this);
    completer_->setCaseSensitivity(Qt::CaseInsensitive);
    completer_->setWidget(edit_);
    completer_->setCompletionMode(QCompleter::PopupCompletion);
    connect(completer_, qOverload<const QString&>(&QCompleter::activated), this,
            &RuleTextEditor::insertCompletion);
    // While the popup is up it takes the keys and hands them to the text widget directly, past
    // this editor's key filter: follow the cursor instead, so the popup closes (or narrows)
    // whatever moved it - a space, a word that matches nothing, an arrow key, a click.
    connect(edit_, &QPlainTextEdit::cursorPositionChanged, this, &RuleTextEditor::followCompletion);

    // Validation waits for a pause in typing, so the list does not flicker per keystroke.
    pause_ = new QTimer(this);
    pause_->setSingleShot(true);
    pause_->setInterval(250);
    connect(pause_, &QTimer::timeout, this, &RuleTextEditor::validateNow);
    connect(doc_, &RuleSetDocument::reparsed, this, [this] {
        pause_->start();
        emit textChanged();
    });
    connect(doc_, &RuleSetDocument::cursorHint, this, [this](int pos) {
        QTextCursor c(edit_->document());
        c.setPosition(std::clamp(pos, 0, edit_->document()->characterCount() - 1));
        edit_->setTextCursor(c);
    });

    auto* box = new QWidget;
    auto* boxLayout = new QVBoxLayout(box);
    boxLayout->setContentsMargins(0, 0, 0, 0);
    boxLayout->addWidget(summary_);
    boxLayout->addWidget(problems_);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(edit_);
    split->addWidget(box);
    split->setStretchFactor(0, 4);
    split->setStretchFactor(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split);
}

RuleTextEditor::~RuleTextEditor() {
    // An open popup hands the focus back to the text widget as it dies, and the text widget
    // then reads its document: let that happen now, while a document of our own is whole.
    delete completer_;
}

void RuleTextEditor::setText(const QString& text) {
    doc_->load(text);
    validateNow();
}

QString RuleTextEditor::text() const {
    return doc_->text();
}

int RuleTextEditor::errorCount() const {
    return doc_->errorCount();
}

const core::RuleSet& RuleTextEditor::ruleSet() const {
    return doc_->ruleSet();
}

void RuleTextEditor::validateNow() {
    pause_->stop();
    diagnostics_ = doc_->parsed().diagnostics;
    highlighter_->setDiagnostics(diagnostics_);
    problems_->clear();
    int errors = 0, warnings = 0;
    for (const core::Diagnostic& d : diagnostics_) {
        auto* item = new QListWidgetItem(describe(d));
        item->setData(Qt::UserRole, d.line);
        item->setData(Qt::UserRole + 1, d.column);
        item->setForeground(d.warning ? QColor(0x9a, 0x6a, 0x00) : QColor(0xb0, 0x10, 0x10));
        problems_->addItem(item);
        (d.warning ? warnings : errors) += 1;
    }
    summary_->setText(errors + warnings == 0
                          ? QString("No problems — %1 rules").arg(doc_->ruleCount())
                          : QString("<b>%1 error(s), %2 warning(s)</b>").arg(errors).arg(warnings));
    emit validated(errors, warnings);
}

void RuleTextEditor::jumpTo(int line, int column) {
    const QTextBlock block = edit_->document()->findBlockByNumber(std::max(0, line - 1));
    if (!block.isValid()) return;
    QTextCursor c(block);
    c.movePosition(QTextCursor::Right, QTextCursor::MoveAnchor,
                   std::clamp(column - 1, 0, std::max(0, block.length() - 1)));
    edit_->setTextCursor(c);
    edit_->centerCursor();
    edit_->setFocus();
}

void RuleTextEditor::highlightRange(int begin, int end) {
    highlightRanges(begin >= 0 && end > begin ? QList<QPair<int, int>>{{begin, end}}
                                              : QList<QPair<int, int>>{});
}

void RuleTextEditor::highlightRanges(const QList<QPair<int, int>>& ranges) {
    highlightBegin_ = ranges.isEmpty() ? -1 : ranges.front().first;
    QList<QTextEdit::ExtraSelection> marks;
    for (const auto& [begin, end] : ranges) {
        if (begin < 0 || end <= begin) continue;
        QTextEdit::ExtraSelection mark;
        mark.cursor = QTextCursor(edit_->document());
        mark.cursor.setPosition(begin);
        mark.cursor.setPosition(std::min(end, edit_->document()->characterCount() - 1),
                                QTextCursor::KeepAnchor);
        mark.format.setBackground(QColor(0xcf, 0xe2, 0xff));
        marks << mark;
    }
    if (!marks.isEmpty()) {
        // Show the first without moving the user's cursor.
        QTextCursor show(edit_->document());
        show.setPosition(ranges.front().first);
        const QRect r = edit_->cursorRect(show);
        if (!edit_->viewport()->rect().contains(r)) {
            // A plain-text edit scrolls by lines: put the rule in the middle.
            const int line = edit_->document()->findBlock(ranges.front().first).blockNumber();
            const int visible =
                edit_->viewport()->height() / std::max(1, edit_->fontMetrics().height());
            edit_->verticalScrollBar()->setValue(std::max(0, line - visible / 2));
        }
    }
    edit_->setExtraSelections(marks);
}

QString RuleTextEditor::messageAt(int line, int column) const {
    QStringList out;
    const QTextBlock block = edit_->document()->findBlockByNumber(line - 1);
    const QString text = block.text();
    for (const core::Diagnostic& d : diagnostics_) {
        if (d.line != line) continue;
        // The diagnostic covers its token: from its column to the next space.
        int end = d.column - 1;
        while (end < text.size() && !text[end].isSpace()) ++end;
        if (column >= d.column && column <= std::max(d.column, end))
            out << QString::fromStdString((d.warning ? "warning: " : "") + d.message);
    }
    return out.join("\n");
}

bool RuleTextEditor::routeUndo(QEvent* event) {
    QUndoStack* stack = doc_->undoStack();
    if (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        const bool undo = key->matches(QKeySequence::Undo);
        const bool redo = key->matches(QKeySequence::Redo);
        if (!undo && !redo) return false;
        if (event->type() == QEvent::KeyPress) (undo ? stack->undo() : stack->redo());
        event->accept();
        return true;
    }
    if (event->type() == QEvent::ContextMenu) {
        // The standard menu, with Undo and Redo of the shared stack.
        auto* ev = static_cast<QContextMenuEvent*>(event);
        QMenu* menu = edit_->createStandardContextMenu(ev->pos());
        for (QAction* a : menu->actions()) {
            if (a->objectName() == "edit-undo")
                menu->insertAction(a, stack->createUndoAction(menu, tr("&Undo")));
            else if (a->objectName() == "edit-redo")
                menu->insertAction(a, stack->createRedoAction(menu, tr("&Redo")));
            else
                continue;
            menu->removeAction(a);
        }
        menu->setAttribute(Qt::WA_DeleteOnClose);
        menu->popup(ev->globalPos());
        return true;
    }
    return false;
}

bool RuleTextEditor::eventFilter(QObject* watched, QEvent* event) {
    if ((watched == edit_ || watched == edit_->viewport()) && routeUndo(event)) return true;
    if (watched == edit_->viewport() && event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const QTextCursor c = edit_->cursorForPosition(help->pos());
        const QString m = messageAt(c.blockNumber() + 1, c.positionInBlock() + 1);
        if (m.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), m, edit_);
        return true;
    }
    if (watched == edit_ && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (completer_->popup()->isVisible()) {
            switch (key->key()) {
                case Qt::Key_Enter:
                case Qt::Key_Return:
                case Qt::Key_Tab:
                case Qt::Key_Escape:
                    key->ignore();
                    return true;  // the completer handles them
                default:
                    break;
            }
        }
        const bool ctrlSpace =
            key->key() == Qt::Key_Space && (key->modifiers() & Qt::ControlModifier);
        if (ctrlSpace) {
            complete();
            return true;
        }
        const QString typed = key->text();
        if (typed.isEmpty() || !(typed[0].isLetter() || typed[0] == '_')) {
            completer_->popup()->hide();
            return QWidget::eventFilter(watched, event);
        }
        QTimer::singleShot(0, this, [this] {
            QTextCursor c = edit_->textCursor();
            c.select(QTextCursor::WordUnderCursor);
            if (c.selectedText().size() >= 3)
                complete();
            else
                completer_->popup()->hide();
        });
    }
    return QWidget::eventFilter(watched, event);
}

void RuleTextEditor::complete() {
    QTextCursor c = edit_->textCursor();
    c.select(QTextCursor::WordUnderCursor);
    const QString prefix = c.selectedText();
    completer_->setCompletionPrefix(prefix);
    if (completer_->completionCount() == 0 ||
        (completer_->completionCount() == 1 &&
         completer_->currentCompletion().compare(prefix, Qt::CaseInsensitive) == 0)) {
        completer_->popup()->hide();
        return;
    }
    wordBeforeCursor(&completionStart_);
    QRect r = edit_->cursorRect();
    r.setWidth(completer_->popup()->sizeHintForColumn(0) +
               completer_->popup()->verticalScrollBar()->sizeHint().width());
    completer_->complete(r);
}

QString RuleTextEditor::wordBeforeCursor(int* start) const {
    const QTextCursor c = edit_->textCursor();
    const QString line = c.block().text();
    int b = c.positionInBlock();
    while (b > 0 && (line[b - 1].isLetterOrNumber() || line[b - 1] == '_')) --b;
    if (start) *start = c.block().position() + b;
    return line.mid(b, c.positionInBlock() - b);
}

void RuleTextEditor::followCompletion() {
    QAbstractItemView* popup = completer_->popup();
    if (!popup->isVisible()) return;
    int start = -1;
    const QString prefix = wordBeforeCursor(&start);
    // Still in the word the popup was opened for, with names that match it.
    if (!prefix.isEmpty() && start == completionStart_) {
        completer_->setCompletionPrefix(prefix);
        if (completer_->completionCount() > 0) {
            popup->setCurrentIndex(completer_->completionModel()->index(0, 0));
            return;
        }
    }
    popup->hide();
}

void RuleTextEditor::insertCompletion(const QString& word) {
    QTextCursor c = edit_->textCursor();
    c.select(QTextCursor::WordUnderCursor);
    c.insertText(word);
    edit_->setTextCursor(c);
}

}  // namespace samuel::editor
