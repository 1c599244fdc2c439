#pragma once
// The parts of the main window that speak of the run, read as a person reads them, and the
// run's own files to check them against (tests of issue 34's one run state).
#include <QAction>
#include <QLabel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "app/studio/player/episode_player.h"
#include "app/studio/run/past_run.h"
#include "app/studio/shell/main_window.h"
#include "core/resources.h"
#include "tests/support/small_experiment.h"

namespace samuel::test {

inline QString statusWords(samuel::app::MainWindow& w) {
    return w.findChild<QLabel*>("generationLabel")->text();
}

// The time beside the words (the label after the progress bar).
inline QString timeWords(samuel::app::MainWindow& w) {
    QString t;
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
        if (l->text().contains("elapsed") || l->text().startsWith("ran ")) t = l->text();
    return t;
}

inline QAction* action(samuel::app::MainWindow& w, const QString& text) {
    for (QAction* a : w.findChildren<QAction*>())
        if (a->text().remove('&') == text) return a;
    return nullptr;
}

// What the room view says it plays ("Champion from generation 12 …", "Seed: …", …).
inline QString roomCaption(samuel::app::MainWindow& w) {
    for (QLabel* l : w.player()->findChildren<QLabel*>())
        for (const char* head : {"Champion from", "Seed:", "Best of"})
            if (l->text().startsWith(head)) return l->text();
    return {};
}

// The run's files: the last generation they hold, whether it finished, its champion's.
struct OnDisk {
    int generation = -1;
    bool finished = false;
    int champion = -1;
};
inline OnDisk onDisk(const QString& dir) {
    const samuel::app::PastRun p = samuel::app::readPastRun(dir);
    return {p.run.generation - 1, p.run.finished, p.last ? p.last->champion.generation : -1};
}

inline QString of(int g, int n) {
    return QString("%1 / %2").arg(g).arg(n);
}

inline QString writeExperiment(const QTemporaryDir& tmp, const char* name, int generations) {
    const QString exp = tmp.filePath(name);
    samuel::core::writeFileAtomic(
        exp.toStdString(),
        samuel::core::experimentToJson(smallExperiment(6, 3, generations)).dump());
    return exp;
}

// Blocks the GUI thread while the worker goes on: its reports queue up, as they do on a
// busy machine, and arrive after whatever the person does next.
inline void busy(int ms) {
    QThread::msleep(ms);
}

}  // namespace samuel::test

namespace samuel::test {
/// SAMUEL_SCREENSHOT_DIR=DIR keeps a picture of the window as it stands, at 1024×668 (a
/// 1024×700 screen less its title bar), as DIR/name.png.
inline void keepPicture(samuel::app::MainWindow& w, const QString& name) {
    const QByteArray dir = qgetenv("SAMUEL_SCREENSHOT_DIR");
    if (dir.isEmpty()) return;
    w.resize(1024, 668);
    w.show();
    QTest::qWait(400);
    w.snapshot().save(QString("%1/%2.png").arg(QString::fromLocal8Bit(dir), name));
}
}  // namespace samuel::test
