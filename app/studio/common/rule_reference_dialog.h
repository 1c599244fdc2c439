#pragma once
/// Help → Rule language: the syntax, every sensor with its unit, range and grid, every action,
/// the comparisons, and an example, generated from the attribute table the parser uses, so the
/// reference cannot drift from what the program reads.

#include <QDialog>

class QTextBrowser;

namespace samuel::app {

/// A non-modal reference window. GUI thread only.
class RuleReferenceDialog : public QDialog {
    Q_OBJECT
public:
    explicit RuleReferenceDialog(QWidget* parent = nullptr);
    /// The reference as HTML (what the window shows).
    static QString html();
    QTextBrowser* browser() const { return browser_; }

private:
    QTextBrowser* browser_;
};

}  // namespace samuel::app
