// The main window's robot panel: where it goes on the screen, what it deploys.
#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QPainter>
#include <QScreen>
#include <QStatusBar>

#include "app/robot/robot_client.h"
#include "app/studio/robot/robot_panel.h"
#include "app/studio/shell/main_window.h"
#include "core/rules/rule_text.h"

namespace samuel::app {

void MainWindow::showRobotPanel() {
    // setChecked() alone does not show a dock: its toggle action acts on trigger (and
    // places the panel).
    if (!robotDockAct_->isChecked()) robotDockAct_->trigger();
}

void MainWindow::placeRobotPanel() {
    // The room view, the sensors, the chart and the population need about 1200 px; beside
    // a narrower remainder the panel would squeeze them (a clipped legend, cut tables). Then
    // the window grows when the screen has the room, else the panel gets a window of its own.
    constexpr int kCentralNeeds = 1200, kPanel = 400;
    const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1 << 14, 1 << 14);
    if (robotDock_->isFloating()) return;  // where the user left it
    if (width() - kPanel >= kCentralNeeds) return;
    if (!isMaximized() && !isFullScreen() && kCentralNeeds + kPanel <= avail.width()) {
        const int w = std::min(avail.width(), std::max(width() + kPanel, kCentralNeeds + kPanel));
        resize(w, height());
        if (frameGeometry().right() > avail.right())
            move(avail.right() - frameGeometry().width(), y());
        resizeDocks({robotDock_}, {kPanel}, Qt::Horizontal);
        return;
    }
    robotDock_->setFloating(true);
    robotDock_->resize(kPanel, std::min(avail.height() - 40, 720));
    // At the screen's right edge, over the window's right side, where the dock would be.
    robotDock_->move(avail.right() - kPanel - 8, avail.top() + 40);
}

QImage MainWindow::snapshot() {
    QImage main = grab().toImage();
    if (!robotDock_ || !robotDock_->isVisible() || !robotDock_->isFloating()) return main;
    // The panel's window beside the main one, as they stand on the screen.
    const QRect a(mapToGlobal(QPoint(0, 0)), size());
    const QRect b(robotDock_->mapToGlobal(QPoint(0, 0)), robotDock_->size());
    const QRect all = a.united(b);
    QImage out(all.size() * main.devicePixelRatio(), QImage::Format_ARGB32_Premultiplied);
    out.setDevicePixelRatio(main.devicePixelRatio());
    out.fill(QColor(60, 60, 60));
    QPainter p(&out);
    p.drawImage(a.topLeft() - all.topLeft(), main);
    p.drawImage(b.topLeft() - all.topLeft(), robotDock_->grab().toImage());
    p.setPen(QPen(QColor(40, 40, 40), 2));
    p.drawRect(QRect(b.topLeft() - all.topLeft(), b.size()));
    return out;
}

void MainWindow::deployFromEditor(const core::RuleSet& rs, const QString& name) {
    showRobotPanel();
    if (!robot_->client()->isConnected()) {
        statusBar()->showMessage("Connect to a robot first (View → Robot connection)", 6000);
        return;
    }
    // The champion unchanged is recorded as the champion of its generation; an edited one
    // is no champion.
    const bool champion = haveUpdate_ && last_.champion.generation >= 0 &&
                          core::printRuleSet(rs) == core::printRuleSet(last_.champion.rules);
    robot_->deployRuleSet(rs, name, 1, champion ? last_.champion.generation : -1);
}

std::optional<Deployable> MainWindow::deployableChampion() const {
    if (!haveUpdate_ || last_.champion.generation < 0) return std::nullopt;
    Deployable d;
    d.rules = last_.champion.rules;
    d.generation = last_.champion.generation;
    d.simulatedSuccess = last_.champion.successRate;
    d.simulatedTrials = experiment_.protocol.finalTrials;
    d.name = QString("champion of generation %1").arg(d.generation);
    // The file only once nothing runs: a live run writes champion.rules at intervals, so
    // the file may still hold an earlier champion.
    const QString file = runDir_ + "/champion.rules";
    if (showingPastRun() && !runDir_.isEmpty() && QFileInfo::exists(file)) d.file = file;
    return d;
}

void MainWindow::updateDeployable() {
    robot_->setDeployable(deployableChampion());
}

}  // namespace samuel::app
