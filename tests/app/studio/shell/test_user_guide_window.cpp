// The user guide window: finds and renders the guide, its images, links between the docs, web
// links handed to the desktop (and a failure said), back and forward, Find with a miss said.
#include <QLineEdit>
#include <QPixmap>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QtTest>

#include "app/studio/shell/user_guide_window.h"

using namespace samuel;

class TestUserGuideWindow : public QObject {
    Q_OBJECT
private slots:
    void findsTheGuide() {
        const QString path = app::UserGuideWindow::guidePath();
        QVERIFY2(path.endsWith("user-guide.md") && QFileInfo::exists(path), qPrintable(path));
    }

    void rendersTheGuideWithItsImages() {
        app::UserGuideWindow w;
        QVERIFY(w.openGuide());
        const QString text = w.browser()->toPlainText();
        QVERIFY(text.contains("The rule-set editor"));
        QVERIFY(!text.contains("## The rule-set editor"));  // Markdown read, not shown raw
        QVERIFY(w.windowTitle().contains("Samuel Studio"));
        // An image of docs/images, named relative to the guide, resolves.
        const QVariant image = w.browser()->document()->resource(QTextDocument::ImageResource,
                                                                 QUrl("images/rule-editor.png"));
        QVERIFY(image.isValid());
        QImage img;
        if (image.userType() == QMetaType::QImage)
            img = image.value<QImage>();
        else if (image.userType() == QMetaType::QPixmap)
            img = image.value<QPixmap>().toImage();
        else
            img.loadFromData(image.toByteArray());
        QVERIFY2(!img.isNull(), image.typeName());
        QCOMPARE(img.width(), 900 + 2);  // the screenshot, framed
        // A window narrower than the screenshots shows them scaled to the page, not cut.
        w.resize(1024, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(200);
        bool scaled = false;
        for (QTextBlock b = w.browser()->document()->begin(); b.isValid(); b = b.next())
            for (auto it = b.begin(); !it.atEnd(); ++it)
                if (it.fragment().charFormat().isImageFormat()) {
                    const double width = it.fragment().charFormat().toImageFormat().width();
                    QVERIFY(width > 0 && width <= w.browser()->viewport()->width());
                    scaled = true;
                }
        QVERIFY(scaled);
        if (const QByteArray shot = qgetenv("SAMUEL_SCREENSHOT"); !shot.isEmpty()) {
            // The top of the guide, and a search for "Test drive" (OUT-find.png).
            const QString out = QString::fromLocal8Bit(shot);
            w.grab().save(out);
            QTest::qWait(500);  // the layout of a long page finishes in the background
            w.find("Test drive");
            QTest::qWait(100);
            QVERIFY(w.browser()->viewport()->rect().contains(w.browser()->cursorRect()));
            w.grab().save(QString(out).replace(".png", "-find.png"));
        }
    }

    void linksBetweenTheDocsNavigateAndGoBack() {
        app::UserGuideWindow w;
        QVERIFY(w.openGuide());
        const QUrl guide = w.browser()->source();
        // As a click on [instruments.md](instruments.md) does.
        emit w.browser()->anchorClicked(QUrl("instruments.md"));
        QVERIFY(w.browser()->source().toLocalFile().endsWith("docs/instruments.md"));
        QVERIFY(w.browser()->toPlainText().contains("operators.csv"));
        QVERIFY(w.browser()->isBackwardAvailable());
        w.browser()->backward();
        QCOMPARE(w.browser()->source(), guide);
        // Back on the guide, its screenshots have one frame (1 px each side), not two.
        QTRY_COMPARE(w.browser()
                         ->document()
                         ->resource(QTextDocument::ImageResource, QUrl("images/rule-editor.png"))
                         .value<QImage>()
                         .width(),
                     902);
        w.browser()->forward();
        QVERIFY(w.browser()->source().toLocalFile().endsWith("instruments.md"));
        // A link to nothing says so and stays.
        w.openLink(QUrl("no-such-page.md"));
        QVERIFY(w.browser()->source().toLocalFile().endsWith("instruments.md"));
        QVERIFY(w.message().contains("Not found"));
    }

    void webLinksGoToTheDesktopAndAFailureIsSaid() {
        app::UserGuideWindow w;
        QVERIFY(w.openGuide());
        const QUrl here = w.browser()->source();
        QList<QUrl> asked;
        w.setExternalOpener([&](const QUrl& u) {
            asked << u;
            return false;  // no browser on this machine
        });
        emit w.browser()->anchorClicked(QUrl("https://example.org/samuel"));
        QCOMPARE(asked.size(), 1);
        QCOMPARE(asked.first(), QUrl("https://example.org/samuel"));
        QCOMPARE(w.browser()->source(), here);
        QVERIFY2(w.message().contains("No program here opens web links"), qPrintable(w.message()));
        QVERIFY(w.message().contains("https://example.org/samuel"));
    }

    void findHighlightsEveryMatchAndSaysAMiss() {
        app::UserGuideWindow w;
        QVERIFY(w.openGuide());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.find("Test drive"));
        QVERIFY(w.matchCount() >= 2);
        QCOMPARE(w.browser()->extraSelections().size(), w.matchCount());
        QCOMPARE(w.browser()->textCursor().selectedText().toLower(), QString("test drive"));
        QVERIFY(w.browser()->viewport()->rect().contains(w.browser()->cursorRect()));  // on show
        const int first = w.browser()->textCursor().position();
        QVERIFY(w.find("Test drive"));
        QVERIFY(w.browser()->textCursor().position() > first);
        QVERIFY(w.find("Test drive", true));
        QCOMPARE(w.browser()->textCursor().position(), first);
        QVERIFY(w.message().contains("matches"));
        QVERIFY(!w.find("zqxwvnotaword"));
        QCOMPARE(w.matchCount(), 0);
        QVERIFY2(w.message().contains("is not in this page"), qPrintable(w.message()));
        // Ctrl+F takes the user to the field; typing there searches as it goes.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(&w, Qt::Key_F, Qt::ControlModifier);
        QTRY_VERIFY(w.findField()->hasFocus());
        QTest::keyClicks(w.findField(), "profile");
        QVERIFY(w.matchCount() > 0);
        QCOMPARE(w.browser()->textCursor().selectedText().toLower(), QString("profile"));
    }

    void aMissingGuideIsSaid() {
        app::UserGuideWindow w;
        QVERIFY(!w.openGuide("/nonexistent/user-guide.md"));
        QVERIFY(w.browser()->toPlainText().contains("not on this machine"));
        QVERIFY(w.message().contains("not found"));
    }
};

QTEST_MAIN(TestUserGuideWindow)
#include "test_user_guide_window.moc"
