// The rule-set document: text, parse and the one undo stack of both editor views.
#include "editor/rule_set_document.h"

#include <QPlainTextDocumentLayout>
#include <QRegularExpression>
#include <QTextCursor>
#include <QTextDocument>
#include <QUndoCommand>
#include <QUndoStack>
#include <algorithm>

namespace samuel::editor {

/// One recorded replacement of the text. Typing arrives already applied (`applied`), so its
/// first redo does nothing; table edits are applied by their first redo.
class TextStep : public QUndoCommand {
public:
    TextStep(RuleSetDocument* doc, int pos, QString removed, QString added, bool applied,
             bool typing, const QString& label)
        : QUndoCommand(label),
          d_(doc),
          pos_(pos),
          removed_(std::move(removed)),
          added_(std::move(added)),
          skip_(applied),
          typing_(typing) {}

    void redo() override {
        if (skip_) {
            skip_ = false;
            return;
        }
        d_->apply(pos_, int(removed_.size()), added_);
        emit d_->cursorHint(pos_ + int(added_.size()));
    }
    void undo() override {
        d_->apply(pos_, int(added_.size()), removed_);
        emit d_->cursorHint(pos_ + int(removed_.size()));
    }
    int id() const override { return typing_ ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override {
        // Typing merges into one step per word: contiguous insertions, or contiguous
        // deletions (Backspace), up to a line break.
        const auto* o = static_cast<const TextStep*>(other);
        const bool breaks = o->added_.contains('\n') || added_.endsWith(' ');
        if (removed_.isEmpty() && o->removed_.isEmpty() && !breaks &&
            o->pos_ == pos_ + int(added_.size())) {
            added_ += o->added_;
            return true;
        }
        if (added_.isEmpty() && o->added_.isEmpty() && !o->removed_.contains('\n') &&
            o->pos_ + int(o->removed_.size()) == pos_) {
            removed_.prepend(o->removed_);
            pos_ = o->pos_;
            return true;
        }
        return false;
    }

private:
    RuleSetDocument* d_;
    int pos_;
    QString removed_, added_;
    bool skip_;
    bool typing_;
};

RuleSetDocument::RuleSetDocument(QObject* parent)
    : QObject(parent), doc_(new QTextDocument(this)), stack_(new QUndoStack(this)) {
    // A plain-text layout, as QPlainTextEdit requires of a document it is given.
    doc_->setDocumentLayout(new QPlainTextDocumentLayout(doc_));
    // The document's own undo would be a second history; every step lives on stack_.
    doc_->setUndoRedoEnabled(false);
    connect(doc_, &QTextDocument::contentsChanged, this, &RuleSetDocument::onContentsChanged);
    reparse();
}

RuleSetDocument::~RuleSetDocument() {
    // The children die after this object's members: nothing they emit may reach us then.
    disconnect(doc_, nullptr, this, nullptr);
    disconnect(stack_, nullptr, nullptr, nullptr);
}

void RuleSetDocument::load(const QString& text) {
    applying_ = true;
    doc_->setPlainText(text);
    applying_ = false;
    shadow_ = doc_->toPlainText();
    stack_->clear();
    reparse();
}

QString RuleSetDocument::text() const {
    return shadow_;
}

void RuleSetDocument::onContentsChanged() {
    const QString now = doc_->toPlainText();
    if (applying_ || now == shadow_) {
        shadow_ = now;
        return;  // a step being applied (it reparses), or a change of formatting only
    }
    // The change is the middle part between the common prefix and suffix.
    const int n = int(std::min(now.size(), shadow_.size()));
    int prefix = 0;
    while (prefix < n && now[prefix] == shadow_[prefix]) ++prefix;
    int suffix = 0;
    while (suffix < n - prefix &&
           now[now.size() - 1 - suffix] == shadow_[shadow_.size() - 1 - suffix])
        ++suffix;
    QString removed = shadow_.mid(prefix, shadow_.size() - prefix - suffix);
    QString added = now.mid(prefix, now.size() - prefix - suffix);
    shadow_ = now;
    stack_->push(
        new TextStep(this, prefix, std::move(removed), std::move(added), true, true, tr("Typing")));
    reparse();
}

void RuleSetDocument::apply(int pos, int length, const QString& text) {
    applying_ = true;
    QTextCursor c(doc_);
    c.setPosition(pos);
    c.setPosition(pos + length, QTextCursor::KeepAnchor);
    c.insertText(text);
    applying_ = false;
    shadow_ = doc_->toPlainText();
    reparse();
}

void RuleSetDocument::replaceText(int pos, int length, const QString& text, const QString& label) {
    stack_->push(new TextStep(this, pos, shadow_.mid(pos, length), text, false, false, label));
}

void RuleSetDocument::reparse() {
    const QByteArray utf8 = shadow_.toUtf8();
    parsed_ = core::parseRuleSet(std::string_view(utf8.constData(), std::size_t(utf8.size())));
    // Byte offsets to QString positions, in one walk (spans come in text order).
    ranges_.clear();
    std::size_t byte = 0;
    int chars = 0;
    auto advanceTo = [&](std::size_t target) {
        while (byte < target && byte < std::size_t(utf8.size())) {
            const auto c = static_cast<unsigned char>(utf8[qsizetype(byte)]);
            const std::size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
            chars += len == 4 ? 2 : 1;  // four-byte sequences are surrogate pairs
            byte += len;
        }
        return chars;
    };
    for (const core::RuleSpan& s : parsed_.spans) {
        RuleRange r;
        r.begin = advanceTo(s.begin);
        r.end = advanceTo(s.end);
        ranges_.push_back(r);
    }
    emit reparsed();
}

bool RuleSetDocument::editable(int row) const {
    return errorCount() == 0 && row >= 0 && row < ruleCount();
}

namespace {

/// The stretch a rule occupies as whole lines: from its line's start (when only blanks come
/// before it) through the end of its last line and the newline (when only blanks or a comment
/// follow it), so deleting or moving it leaves no gap and no stray comment.
RuleRange wholeLines(const QString& t, RuleRange r) {
    int b = r.begin;
    while (b > 0 && (t[b - 1] == ' ' || t[b - 1] == '\t')) --b;
    if (b == 0 || t[b - 1] == '\n') r.begin = b;
    int e = r.end;
    while (e < t.size() && (t[e] == ' ' || t[e] == '\t')) ++e;
    if (e < t.size() && t[e] == '#')
        while (e < t.size() && t[e] != '\n') ++e;
    if (e == t.size() || t[e] == '\n') r.end = std::min(int(t.size()), e + 1);
    return r;
}

/// The attributes a rule's text tests, in the order written (up to THEN; comments skipped).
std::vector<core::Attr> writtenOrder(const QString& ruleText) {
    static const QRegularExpression word("#[^\n]*|[A-Za-z_][A-Za-z0-9_]*");
    std::vector<core::Attr> order;
    for (auto it = word.globalMatch(ruleText); it.hasNext();) {
        const QString w = it.next().captured();
        if (w.startsWith('#')) continue;
        if (w.compare("THEN", Qt::CaseInsensitive) == 0) break;
        if (auto a = core::defaultAttributes().findAttr(w.toStdString())) order.push_back(*a);
    }
    return order;
}

/// `rule` with its conditions in the order `written` gives (the rule as the text had it): the
/// kept ones where they were, a new one before the first written one that the attribute table
/// puts after it (so a rule written in table order stays in table order).
core::Rule inWrittenOrder(core::Rule rule, const std::vector<core::Attr>& written) {
    std::vector<core::Condition> out;
    for (core::Attr a : written)
        if (const core::Condition* c = rule.find(a)) out.push_back(*c);
    for (const core::Condition& c : rule.conditions) {
        if (std::find(written.begin(), written.end(), c.attr) != written.end()) continue;
        auto at = std::find_if(out.begin(), out.end(),
                               [&](const core::Condition& o) { return o.attr > c.attr; });
        out.insert(at, c);
    }
    rule.conditions = std::move(out);
    return rule;
}

}  // namespace

bool RuleSetDocument::replaceRule(int row, const core::Rule& rule, const QString& label) {
    if (!editable(row)) return false;
    const RuleRange r = rangeOf(row);
    // Printed in the author's order of conditions, not the attribute table's.
    const core::Rule ordered =
        inWrittenOrder(rule, writtenOrder(shadow_.mid(r.begin, r.end - r.begin)));
    replaceText(r.begin, r.end - r.begin, QString::fromStdString(core::printRule(ordered)), label);
    return true;
}

bool RuleSetDocument::insertRule(int row, const core::Rule& rule, const QString& label) {
    if (errorCount() != 0 || row < 0 || row > ruleCount()) return false;
    const QString line = QString::fromStdString(core::printRule(rule)) + "\n";
    if (row < ruleCount()) {
        replaceText(wholeLines(shadow_, rangeOf(row)).begin, 0, line, label);
    } else {
        const bool needsBreak = !shadow_.isEmpty() && !shadow_.endsWith('\n');
        replaceText(int(shadow_.size()), 0, (needsBreak ? "\n" : "") + line, label);
    }
    return true;
}

bool RuleSetDocument::removeRule(int row, const QString& label) {
    if (!editable(row)) return false;
    const RuleRange r = wholeLines(shadow_, rangeOf(row));
    replaceText(r.begin, r.end - r.begin, {}, label);
    return true;
}

bool RuleSetDocument::moveRule(int from, int to, const QString& label) {
    if (!editable(from) || to < 0 || to >= ruleCount()) return false;
    if (from == to) return true;
    // The rule's own text moves (its formatting and trailing comment with it), as one step.
    const RuleRange r = wholeLines(shadow_, rangeOf(from));
    QString block = shadow_.mid(r.begin, r.end - r.begin);
    if (!block.endsWith('\n')) block += '\n';
    stack_->beginMacro(label);
    replaceText(r.begin, r.end - r.begin, {}, label);
    // Without the moved rule, index `to` is the rule it goes before (or the end).
    if (to < ruleCount()) {
        replaceText(wholeLines(shadow_, rangeOf(to)).begin, 0, block, label);
    } else {
        const bool needsBreak = !shadow_.isEmpty() && !shadow_.endsWith('\n');
        replaceText(int(shadow_.size()), 0, (needsBreak ? "\n" : "") + block, label);
    }
    stack_->endMacro();
    return true;
}

QString roundStatistics(const QString& text) {
    // Only the numbers after a WITH on its line and before any comment: the statistics.
    static const QRegularExpression with("\\bWITH\\b[^#\\n]*");
    static const QRegularExpression stat("\\b(mu|var|strength|activity)(\\s*=\\s*)([-+0-9.eE]+)");
    QString out;
    qsizetype done = 0;
    for (auto w = with.globalMatch(text); w.hasNext();) {
        const QRegularExpressionMatch m = w.next();
        QString part = m.captured();
        QString rounded;
        qsizetype at = 0;
        for (auto it = stat.globalMatch(part); it.hasNext();) {
            const QRegularExpressionMatch n = it.next();
            bool ok = false;
            const double v = n.captured(3).toDouble(&ok);
            rounded += part.mid(at, n.capturedStart() - at) + n.captured(1) + n.captured(2) +
                       (ok ? QString::number(v, 'g', 3) : n.captured(3));
            at = n.capturedEnd();
        }
        rounded += part.mid(at);
        out += text.mid(done, m.capturedStart() - done) + rounded;
        done = m.capturedEnd();
    }
    return out + text.mid(done);
}

}  // namespace samuel::editor
