// Rule-language highlighting and diagnostic underlines.
#include "editor/rule_highlighter.h"

#include <QRegularExpression>
#include <QSet>

namespace samuel::editor {

namespace {

const QSet<QString>& keywords() {
    static const QSet<QString> k = [] {
        QSet<QString> s{"if", "and", "then", "with", "ruleset", "origin", "in", "true"};
        for (core::Fixed f : core::kProtections) s.insert(QString::fromLatin1(core::fixedWord(f)));
        return s;
    }();
    return k;
}

QSet<QString> names(bool actions) {
    QSet<QString> s;
    const core::AttributeTable& t = core::defaultAttributes();
    if (actions) {
        for (const auto& a : t.acts) s.insert(QString::fromUtf8(a.name.data(), int(a.name.size())));
    } else {
        for (const auto& a : t.attrs) {
            const QString n = QString::fromUtf8(a.name.data(), int(a.name.size()));
            s.insert(n);
            if (n.startsWith("forward_")) s.insert("front_" + n.mid(8));  // spec §3's alias
        }
    }
    return s;
}

}  // namespace

RuleHighlighter::RuleHighlighter(QTextDocument* doc) : QSyntaxHighlighter(doc) {
    keyword_.setForeground(QColor(0x1f, 0x4e, 0xa8));
    keyword_.setFontWeight(QFont::Bold);
    sensor_.setForeground(QColor(0x00, 0x70, 0x60));
    action_.setForeground(QColor(0x9a, 0x3a, 0x00));
    action_.setFontWeight(QFont::Bold);
    number_.setForeground(QColor(0x6a, 0x1b, 0x9a));
    string_.setForeground(QColor(0x8a, 0x6d, 0x00));
    comment_.setForeground(QColor(0x70, 0x70, 0x70));
    comment_.setFontItalic(true);
}

void RuleHighlighter::setDiagnostics(std::vector<core::Diagnostic> diagnostics) {
    diagnostics_ = std::move(diagnostics);
    rehighlight();
}

void RuleHighlighter::highlightBlock(const QString& text) {
    static const QSet<QString> sensors = names(false), actions = names(true);
    static const QRegularExpression word("[A-Za-z_][A-Za-z_0-9]*"), num("-?[0-9]+(\\.[0-9]+)?");
    const int hash = text.indexOf('#');
    const QString code = hash >= 0 ? text.left(hash) : text;
    for (auto it = word.globalMatch(code); it.hasNext();) {
        const auto m = it.next();
        const QString w = m.captured().toLower();
        if (keywords().contains(w))
            setFormat(int(m.capturedStart()), int(m.capturedLength()), keyword_);
        else if (sensors.contains(w))
            setFormat(int(m.capturedStart()), int(m.capturedLength()), sensor_);
        else if (actions.contains(w))
            setFormat(int(m.capturedStart()), int(m.capturedLength()), action_);
    }
    for (auto it = num.globalMatch(code); it.hasNext();) {
        const auto m = it.next();
        const int at = int(m.capturedStart());
        if (at > 0 && (code[at - 1].isLetter() || code[at - 1] == '_')) continue;
        setFormat(at, int(m.capturedLength()), number_);
    }
    for (int q = int(code.indexOf('"')); q >= 0;) {
        const int end = int(code.indexOf('"', q + 1));
        setFormat(q, (end < 0 ? int(code.size()) : end + 1) - q, string_);
        q = end < 0 ? -1 : int(code.indexOf('"', end + 1));
    }
    if (hash >= 0) setFormat(hash, int(text.size()) - hash, comment_);
    // Diagnostics of this line: underline from the column to the end of the token there.
    const int line = currentBlock().blockNumber() + 1;
    for (const core::Diagnostic& d : diagnostics_) {
        if (d.line != line) continue;
        const int start = std::clamp(d.column - 1, 0, std::max(0, int(text.size()) - 1));
        int end = start;
        while (end < text.size() && !text[end].isSpace()) ++end;
        const int length = std::max(1, end - start);
        for (int k = start; k < start + length && k < text.size(); ++k) {
            QTextCharFormat f = format(k);
            f.setUnderlineStyle(QTextCharFormat::WaveUnderline);
            f.setUnderlineColor(d.warning ? QColor(0xd0, 0x90, 0x00) : QColor(0xd0, 0x20, 0x20));
            setFormat(k, 1, f);
        }
    }
}

}  // namespace samuel::editor
