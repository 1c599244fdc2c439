// The user guide window: the Markdown docs in a text browser, with links, images and Find.
#include "app/studio/shell/user_guide_window.h"

#include <QDesktopServices>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPixmap>
#include <QRegularExpression>
#include <QScrollBar>
#include <QShortcut>
#include <QStyle>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <filesystem>

#include "app/studio/common/window_size.h"
#include "core/resources.h"

namespace samuel::app {

namespace {

QToolButton* button(const QString& text, QStyle::StandardPixmap icon, const QString& tip,
                    QWidget* parent) {
    auto* b = new QToolButton;
    b->setText(text);
    b->setIcon(parent->style()->standardIcon(icon));
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setToolTip(tip);
    b->setAutoRaise(true);
    return b;
}

bool isWebLink(const QUrl& url) {
    const QString s = url.scheme().toLower();
    return s == "http" || s == "https" || s == "mailto" || s == "ftp";
}

}  // namespace

UserGuideWindow::UserGuideWindow(QWidget* parent)
    : QWidget(parent), openExternal_([](const QUrl& u) { return QDesktopServices::openUrl(u); }) {
    setWindowFlag(Qt::Window);
    setWindowTitle("User guide");  // Qt adds " — Samuel Studio"
    setObjectName("userGuide");
    makeBrowser();
    QHBoxLayout* bar = makeBar();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 4);
    layout->addLayout(bar);
    layout->addWidget(browser_, 1);
    layout->addWidget(message_);
    message_->setContentsMargins(8, 0, 8, 0);

    refit_ = new QTimer(this);
    refit_->setSingleShot(true);
    refit_->setInterval(80);
    connect(refit_, &QTimer::timeout, this, &UserGuideWindow::fitImages);

    connect(browser_, &QTextBrowser::anchorClicked, this, &UserGuideWindow::openLink);
    connect(browser_, &QTextBrowser::backwardAvailable, back_, &QWidget::setEnabled);
    connect(browser_, &QTextBrowser::forwardAvailable, forward_, &QWidget::setEnabled);
    connect(browser_, &QTextBrowser::sourceChanged, this, &UserGuideWindow::afterLoad);
    connect(back_, &QToolButton::clicked, browser_, &QTextBrowser::backward);
    connect(forward_, &QToolButton::clicked, browser_, &QTextBrowser::forward);
    addShortcuts();
    say({}, false);
    browser_->setFocus();  // the page scrolls with the keys from the start
    fitToScreen(this, QSize(920, 680));
}

void UserGuideWindow::makeBrowser() {
    browser_ = new QTextBrowser;
    browser_->setObjectName("guideText");
    // Links are followed here: the docs in this window, web addresses on the desktop.
    browser_->setOpenLinks(false);
    browser_->document()->setDocumentMargin(14);
    // The current match keeps its colour while the Find field has the focus.
    QPalette pal = browser_->palette();
    pal.setColor(QPalette::Inactive, QPalette::Highlight,
                 pal.color(QPalette::Active, QPalette::Highlight));
    pal.setColor(QPalette::Inactive, QPalette::HighlightedText,
                 pal.color(QPalette::Active, QPalette::HighlightedText));
    browser_->setPalette(pal);
}

// Back, Forward, Guide and the Find field with its buttons; the message line under the page.
QHBoxLayout* UserGuideWindow::makeBar() {
    back_ = button("Back", QStyle::SP_ArrowBack, "Back (Alt+Left)", this);
    forward_ = button("Forward", QStyle::SP_ArrowForward, "Forward (Alt+Right)", this);
    auto* home = button("Guide", QStyle::SP_DirHomeIcon, "The user guide's first page", this);
    back_->setEnabled(false);
    forward_->setEnabled(false);
    findField_ = new QLineEdit;
    findField_->setObjectName("guideFind");
    findField_->setPlaceholderText("Find in this page (Ctrl+F)");
    findField_->setClearButtonEnabled(true);
    findField_->setMinimumWidth(160);
    auto* prev = button("Previous", QStyle::SP_ArrowUp, "Previous match (Shift+F3)", this);
    auto* next = button("Next", QStyle::SP_ArrowDown, "Next match (F3, Enter)", this);
    message_ = new QLabel;
    message_->setObjectName("guideMessage");
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);  // a web address can be copied
    message_->setWordWrap(true);
    // Always a line high: a message must not shrink the page.
    message_->setMinimumHeight(message_->fontMetrics().height() + 4);

    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 4, 4, 0);
    bar->addWidget(back_);
    bar->addWidget(forward_);
    bar->addWidget(home);
    bar->addStretch(1);
    bar->addWidget(new QLabel("Find:"));
    bar->addWidget(findField_, 2);
    bar->addWidget(prev);
    bar->addWidget(next);
    connect(home, &QToolButton::clicked, this, [this] {
        if (home_.isValid()) browser_->setSource(home_, QTextDocument::MarkdownResource);
    });
    // Typing searches from the page's top; Enter and F3 go to the next match.
    connect(findField_, &QLineEdit::textEdited, this, [this](const QString& t) {
        browser_->moveCursor(QTextCursor::Start);
        find(t);
    });
    connect(findField_, &QLineEdit::returnPressed, this, [this] { find(findField_->text()); });
    connect(next, &QToolButton::clicked, this, [this] { find(findField_->text()); });
    connect(prev, &QToolButton::clicked, this, [this] { find(findField_->text(), true); });
    return bar;
}

// Each key says what it does (Help → Keyboard shortcuts lists them from here).
void UserGuideWindow::addShortcuts() {
    auto shortcut = [this](const QKeySequence& key, const QString& what, auto slot) {
        if (key.isEmpty()) return;
        auto* s = new QShortcut(key, this);
        s->setWhatsThis(what);
        s->setContext(Qt::WindowShortcut);
        connect(s, &QShortcut::activated, this, slot);
    };
    shortcut(QKeySequence::Find, "Find in the page", [this] {
        findField_->setFocus(Qt::ShortcutFocusReason);
        findField_->selectAll();
    });
    shortcut(QKeySequence(Qt::Key_F3), "Next match", [this] { find(findField_->text()); });
    shortcut(QKeySequence(Qt::SHIFT | Qt::Key_F3), "Previous match",
             [this] { find(findField_->text(), true); });
    shortcut(QKeySequence(Qt::ALT | Qt::Key_Left), "Back", [this] { browser_->backward(); });
    shortcut(QKeySequence(Qt::ALT | Qt::Key_Right), "Forward", [this] { browser_->forward(); });
    shortcut(QKeySequence::Close, "Close the guide", [this] { close(); });
}

UserGuideWindow* UserGuideWindow::showFor(QWidget* parent) {
    auto* w = parent ? parent->findChild<UserGuideWindow*>(QString(), Qt::FindDirectChildrenOnly)
                     : nullptr;
    if (!w) {
        w = new UserGuideWindow(parent);
        w->openGuide();
    }
    w->show();
    w->raise();
    w->activateWindow();
    return w;
}

QString UserGuideWindow::guidePath() {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path res = fs::absolute(core::resourceDir(), ec).lexically_normal();
    if (!res.has_filename()) res = res.parent_path();  // "…/resources/" names the same folder
    // Installed: share/samuel-studio beside share/doc/samuel-studio; a source tree: docs/.
    for (const fs::path& p : {res.parent_path() / "doc" / "samuel-studio" / "user-guide.md",
                              res.parent_path() / "docs" / "user-guide.md"})
        if (fs::is_regular_file(p, ec)) return QString::fromStdString(p.string());
    return {};
}

bool UserGuideWindow::openGuide(const QString& path) {
    if (path.isEmpty() || !QFileInfo(path).isReadable()) {
        const QString where = path.isEmpty() ? QString(
                                                   "share/doc/samuel-studio/user-guide.md, or "
                                                   "docs/user-guide.md in the source tree")
                                             : path;
        browser_->setMarkdown(
            "# The user guide is not on this machine\n\nIt was looked for "
            "in " +
            where + ".");
        say("The user guide was not found", true);
        return false;
    }
    home_ = QUrl::fromLocalFile(QFileInfo(path).absoluteFilePath());
    browser_->setSource(home_, QTextDocument::MarkdownResource);
    return true;
}

void UserGuideWindow::openLink(const QUrl& url) {
    if (isWebLink(url)) {
        if (!openExternal_(url))
            say(QString("No program here opens web links; the address is %1")
                    .arg(url.toString().toHtmlEscaped()),
                true);
        return;
    }
    const QUrl target = browser_->source().resolved(url);
    if (target.isLocalFile() && target.adjusted(QUrl::RemoveFragment) ==
                                    browser_->source().adjusted(QUrl::RemoveFragment)) {
        if (url.hasFragment()) browser_->scrollToAnchor(url.fragment());
        return;
    }
    const QFileInfo file(target.toLocalFile());
    if (!target.isLocalFile() || !file.isReadable()) {
        say(QString("Not found: %1").arg(url.toString().toHtmlEscaped()), true);
        return;
    }
    const QString suffix = file.suffix().toLower();
    if (suffix == "md" || suffix == "markdown") {
        browser_->setSource(target, QTextDocument::MarkdownResource);
    } else if (!openExternal_(target)) {
        say(QString("No program here opens %1").arg(file.fileName().toHtmlEscaped()), true);
    }
}

void UserGuideWindow::afterLoad() {
    say({}, false);
    framed_.clear();  // a new page has a new document and its own resources
    QString title = QFileInfo(browser_->source().toLocalFile()).fileName();
    for (QTextBlock b = browser_->document()->begin(); b.isValid(); b = b.next())
        if (b.blockFormat().headingLevel() > 0) {
            title = b.text();
            break;
        }
    setWindowTitle(QString("%1 — user guide").arg(title));  // Qt adds " — Samuel Studio"
    browser_->document()->setUndoRedoEnabled(false);        // the image fitting below is no edit
    fitImages();
    if (!findField_->text().isEmpty()) highlightAll(findField_->text());
}

void UserGuideWindow::fitImages() {
    QTextDocument* doc = browser_->document();
    const int avail = browser_->viewport()->width() - int(2 * doc->documentMargin()) - 8;
    if (avail < 50) return;
    struct Change {
        int pos, len;
        QTextImageFormat format;
    };
    std::vector<Change> changes;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextFragment f = it.fragment();
            if (!f.charFormat().isImageFormat()) continue;
            QTextImageFormat fmt = f.charFormat().toImageFormat();
            const QVariant v = doc->resource(QTextDocument::ImageResource, QUrl(fmt.name()));
            QImage img;
            if (v.userType() == QMetaType::QImage)
                img = v.value<QImage>();
            else if (v.userType() == QMetaType::QPixmap)
                img = v.value<QPixmap>().toImage();
            else if (v.userType() == QMetaType::QByteArray)
                img.loadFromData(v.toByteArray());
            if (img.isNull()) continue;
            if (!framed_.contains(fmt.name())) {
                // A thin frame, so a screenshot reads as a picture, not as the window itself.
                QImage framed(img.size() + QSize(2, 2), QImage::Format_RGB32);
                framed.fill(QColor(0x9a, 0x9a, 0x9a));
                QPainter(&framed).drawImage(1, 1, img);
                // resource() looks names up resolved against the page, addResource() does not.
                doc->addResource(QTextDocument::ImageResource,
                                 doc->baseUrl().resolved(QUrl(fmt.name())), framed);
                framed_.insert(fmt.name());
                img = framed;
            }
            const double want = std::min(img.width(), avail);
            if (fmt.width() == want) continue;
            fmt.setWidth(want);
            fmt.setHeight(want * img.height() / img.width());
            changes.push_back({f.position(), f.length(), fmt});
        }
    for (const Change& c : changes) {
        QTextCursor cur(doc);
        cur.setPosition(c.pos);
        cur.setPosition(c.pos + c.len, QTextCursor::KeepAnchor);
        cur.setCharFormat(c.format);
    }
}

void UserGuideWindow::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    refit_->start();
}

void UserGuideWindow::highlightAll(const QString& text) {
    QList<QTextEdit::ExtraSelection> marks;
    if (!text.isEmpty()) {
        QTextCursor c(browser_->document());
        while (!(c = browser_->document()->find(text, c)).isNull()) {
            QTextEdit::ExtraSelection m;
            m.cursor = c;
            m.format.setBackground(QColor(0xff, 0xe8, 0x70));
            marks << m;
        }
    }
    matches_ = int(marks.size());
    browser_->setExtraSelections(marks);
}

QList<QPair<QString, QKeySequence>> UserGuideWindow::shortcutList() {
    const UserGuideWindow w;
    QList<QPair<QString, QKeySequence>> out;
    for (const QShortcut* s : w.findChildren<QShortcut*>())
        out.append({"User guide: " + s->whatsThis(), s->key()});
    return out;
}

bool UserGuideWindow::find(const QString& text, bool backward) {
    // A miss leaves the page where the reader is.
    const int at = browser_->verticalScrollBar()->value();
    if (findField_->text() != text) findField_->setText(text);
    highlightAll(text);
    findField_->setStyleSheet({});
    if (text.isEmpty()) {
        say({}, false);
        return false;
    }
    if (matches_ == 0) {
        findField_->setStyleSheet("QLineEdit { background: #f8d7da; }");
        say(QString("“%1” is not in this page").arg(text.toHtmlEscaped()), true);
        browser_->verticalScrollBar()->setValue(at);
        return false;
    }
    const QTextDocument::FindFlags flags =
        backward ? QTextDocument::FindBackward : QTextDocument::FindFlags();
    if (!browser_->find(text, flags)) {
        // Past the last match: round again from the other end.
        browser_->moveCursor(backward ? QTextCursor::End : QTextCursor::Start);
        browser_->find(text, flags);
    }
    // The match a third of the way down, with its context around it, not at the page's edge.
    QScrollBar* sb = browser_->verticalScrollBar();
    sb->setValue(sb->value() + browser_->cursorRect().center().y() -
                 browser_->viewport()->height() / 3);
    say(matches_ == 1 ? QString("1 match") : QString("%1 matches").arg(matches_), false);
    return true;
}

void UserGuideWindow::say(const QString& text, bool problem) {
    message_->setText(problem ? QString("<span style='color:#b01010'>%1</span>").arg(text) : text);
}

QString UserGuideWindow::message() const {
    QString t = message_->text();
    return t.remove(QRegularExpression("<[^>]*>"));
}

}  // namespace samuel::app
