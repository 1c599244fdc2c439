#pragma once
/// Help → User guide inside the application: docs/user-guide.md rendered by Qt's Markdown
/// reader, links between the docs and their images working, web links handed to the desktop,
/// back and forward, and a Find field (Ctrl+F, next and previous, every match highlighted, a
/// miss said). No browser is needed on the machine.

#include <QKeySequence>
#include <QSet>
#include <QUrl>
#include <QWidget>
#include <functional>

class QHBoxLayout;
class QLabel;
class QLineEdit;
class QTextBrowser;
class QTimer;
class QToolButton;

namespace samuel::app {

/// The user guide's window. GUI thread only.
class UserGuideWindow : public QWidget {
    Q_OBJECT
public:
    explicit UserGuideWindow(QWidget* parent = nullptr);

    /// Opens (or raises) the one guide window of `parent` and returns it: what Help → User
    /// guide calls.
    static UserGuideWindow* showFor(QWidget* parent);
    /// The guide window's keys, each with what it does.
    static QList<QPair<QString, QKeySequence>> shortcutList();
    /// Where the guide is: the installed share/doc/samuel-studio/user-guide.md beside the
    /// resource directory, else the source tree's docs/user-guide.md; empty when neither exists.
    static QString guidePath();

    /// Shows the Markdown file `path` (the guide by default); false, with a page saying where
    /// the guide was looked for, when it cannot be read.
    bool openGuide(const QString& path = guidePath());
    /// Follows a link as a click does: another doc or an anchor here, or a web address for the
    /// desktop to open.
    void openLink(const QUrl& url);
    /// Finds `text` after the current match (before it when `backward`), wrapping around, and
    /// highlights every match; false, and the window says so, when the text does not occur.
    bool find(const QString& text, bool backward = false);
    /// Matches of the last search (all highlighted).
    int matchCount() const { return matches_; }
    /// What the window last said under the text (a search miss, a link it could not open).
    QString message() const;

    /// Replaces the desktop's opener of web links (tests); it returns false when nothing opened.
    void setExternalOpener(std::function<bool(const QUrl&)> open) { openExternal_ = open; }

    QTextBrowser* browser() const { return browser_; }
    QLineEdit* findField() const { return findField_; }

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    // The constructor's parts.
    void makeBrowser();
    QHBoxLayout* makeBar();
    void addShortcuts();
    void say(const QString& text, bool problem);
    void afterLoad();
    /// Scales screenshots wider than the page down to its width (they stay sharp when enlarged
    /// by widening the window, as the original is kept).
    void fitImages();
    void highlightAll(const QString& text);

    QTextBrowser* browser_;
    QLineEdit* findField_;
    QToolButton* back_;
    QToolButton* forward_;
    QLabel* message_;
    QTimer* refit_;
    QUrl home_;
    int matches_ = 0;
    QSet<QString> framed_;  // images of this page already given their frame
    std::function<bool(const QUrl&)> openExternal_;
};

}  // namespace samuel::app
