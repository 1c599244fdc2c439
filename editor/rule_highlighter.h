#pragma once
/// Syntax highlighting of the rule language (spec §5) and the parser's diagnostics drawn as
/// wavy underlines where they are.

#include <QSyntaxHighlighter>
#include <QTextCharFormat>
#include <vector>

#include "core/rules/rule_text.h"

namespace samuel::editor {

/// Colours keywords, sensor and action names, numbers, strings and comments; underlines the
/// diagnostics it is given (red for errors, amber for warnings). GUI thread only.
class RuleHighlighter : public QSyntaxHighlighter {
    Q_OBJECT
public:
    explicit RuleHighlighter(QTextDocument* doc);

    /// Replaces the diagnostics to underline and re-highlights.
    void setDiagnostics(std::vector<core::Diagnostic> diagnostics);

protected:
    void highlightBlock(const QString& text) override;

private:
    QTextCharFormat keyword_, sensor_, action_, number_, string_, comment_;
    std::vector<core::Diagnostic> diagnostics_;
};

}  // namespace samuel::editor
