// The main window's Help menu: the rule language, the user guide, the keys, About.
#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <filesystem>

#include "app/studio/common/rule_reference_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/shell/main_window.h"
#include "app/studio/shell/user_guide_window.h"
#include "core/resources.h"

namespace samuel::app {

namespace {
// Where the licence is on this machine: the package's copyright file beside the installed
// resources, or the source tree's LICENSE when run from a build (" (see FILE)"), else "".
QString licenceFile() {
    for (const char* rel : {"../doc/samuel-studio/copyright", "../LICENSE"}) {
        const std::filesystem::path p = core::resourcePath(rel);
        if (std::filesystem::exists(p))
            return " (see " +
                   QString::fromStdString(std::filesystem::weakly_canonical(p).string()) + ")";
    }
    return {};
}
}  // namespace

void MainWindow::buildHelpMenu() {
    QMenu* help = menuBar()->addMenu("&Help");
    help->addAction("&Rule language", QKeySequence::HelpContents, this, [this] {
        auto* d = new RuleReferenceDialog(this);
        d->setAttribute(Qt::WA_DeleteOnClose);
        d->show();
    });
    // Inside the application: no browser or viewer needed (docs/user-guide.md, rendered).
    help->addAction("&User guide", this, [this] { UserGuideWindow::showFor(this); });
    help->addAction("&Keyboard shortcuts", this, [this] {
        // Listed from the menus themselves, so the list is never out of date.
        QString rows;
        auto row = [&rows](const QString& what, const QList<QKeySequence>& keys) {
            QStringList names;  // every key of it (Redo is Ctrl+Shift+Z and Ctrl+Y)
            for (const QKeySequence& k : keys) names << k.toString(QKeySequence::NativeText);
            rows += QString("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>")
                        .arg(what.toHtmlEscaped(), names.join(", "));
        };
        for (QAction* menuAction : menuBar()->actions()) {
            const QMenu* m = menuAction->menu();
            if (!m) continue;
            for (QAction* a : m->actions())
                if (!a->shortcut().isEmpty())
                    row(menuAction->text().remove('&') + " → " + a->text().remove('&'),
                        a->shortcuts());
        }
        row("Robot panel: STOP the robot (anywhere in the window)", {QKeySequence(Qt::Key_Escape)});
        for (const auto& [what, key] : RuleEditorWindow::shortcutList()) row(what, {key});
        for (const auto& [what, key] : UserGuideWindow::shortcutList()) row(what, {key});
        QMessageBox box(this);
        box.setWindowTitle("Keyboard shortcuts");
        box.setTextFormat(Qt::RichText);
        box.setText("<table>" + rows + "</table>");
        box.exec();
    });
    help->addAction("&About Samuel Studio", this, [this] {
        QMessageBox::about(
            this, "About Samuel Studio",
            QString("<b>Samuel Studio %1</b><br>Learning robot behaviours with SAMUEL's genetic "
                    "algorithm: a population of stimulus-response rule sets evolves in a "
                    "simulation of a Nomad 200 crossing a room of random boxes, and the best is "
                    "deployed to a robot.<p>It re-implements the system of A. C. Schultz and "
                    "J. J. Grefenstette, <i>Learning Robot Behaviors Using Genetic Algorithms</i> "
                    "(Naval Research Laboratory), with the operators of Grefenstette's SAMUEL-97."
                    "<p>Built with Qt %2, Box2D, Eigen, oneTBB, pagmo2, nlohmann-json and CLI11."
                    "<p>Free software under the MIT licence%3.")
                .arg(SAMUEL_VERSION, qVersion(), licenceFile()));
    });
}

}  // namespace samuel::app
