#pragma once
// The robot panel read as a person reads it: its log, its buttons, a picture at a dock's width.
#include <QByteArray>
#include <QListWidget>
#include <QPushButton>
#include <QtTest>

#include "app/studio/robot/robot_panel.h"
#include "core/learn/measure/trials.h"

namespace samuel::test {

// ENV=FILE keeps a picture of the panel at a narrow dock's width (330 px).
inline void narrowShot(samuel::app::RobotPanel& panel, const char* env) {
    const QByteArray shot = qgetenv(env);
    if (shot.isEmpty()) return;
    panel.resize(330, 700);
    panel.show();
    QTest::qWait(50);
    panel.grab().save(QString::fromLocal8Bit(shot));
}
inline QListWidget* log(const samuel::app::RobotPanel& p) {
    return p.findChild<QListWidget*>();
}
inline int logLines(const samuel::app::RobotPanel& p) {
    return log(p)->count();
}
inline QString logText(const samuel::app::RobotPanel& p, int from = 0) {
    QStringList l;
    for (int i = from; i < log(p)->count(); ++i) l << log(p)->item(i)->text();
    return l.join("\n");
}
inline QPushButton* button(const samuel::app::RobotPanel& p, const QString& startsWith) {
    for (QPushButton* b : p.findChildren<QPushButton*>())
        if (b->text().startsWith(startsWith)) return b;
    return nullptr;
}
inline std::uint64_t layoutOfTrial(int t) {
    return samuel::core::trialSeeds(1, samuel::core::Stream::User, {std::uint64_t(t)}).layout;
}

}  // namespace samuel::test
