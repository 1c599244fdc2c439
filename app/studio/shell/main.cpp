// samuel-studio: the desktop application. The command line is parsed into one value
// (studio_command.h); each mode is one function (studio_modes.h).
#include <QApplication>
#include <QIcon>
#include <memory>
#include <string>

#include "app/studio/common/notice.h"
#include "app/studio/shell/main_window.h"
#include "app/studio/shell/studio_command.h"
#include "app/studio/shell/studio_modes.h"
#include "core/allocator.h"

namespace {
// --help and --version need no display: answered before the GUI application exists.
bool asksForUsage(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h" || a == "-?" || a == "--help-all" || a == "--version" ||
            a == "-v")
            return true;
    }
    return false;
}
}  // namespace

int main(int argc, char** argv) {
    samuel::core::keepFreedMemory();  // before any thread: episodes reuse freed pages
    std::unique_ptr<QCoreApplication> app;
    if (asksForUsage(argc, argv))
        app = std::make_unique<QCoreApplication>(argc, argv);
    else
        app = std::make_unique<QApplication>(argc, argv);
    QApplication::setApplicationName("samuel-studio");
    QApplication::setOrganizationName("SamuelStudio");
    QApplication::setApplicationDisplayName("Samuel Studio");
    QCoreApplication::setApplicationVersion(SAMUEL_VERSION);
    // The desktop entry's name, so a desktop matches the window to its entry and icon.
    QGuiApplication::setDesktopFileName("org.samuelstudio.Studio");
    if (qobject_cast<QApplication*>(app.get()))
        QApplication::setWindowIcon(QIcon::fromTheme("org.samuelstudio.Studio"));

    using namespace samuel::app;
    StudioCommand c;
    if (const auto code = parseStudioCommand(*app, c)) return *code;
    setScripted(c.scripted());  // nobody is there to close a dialog: problems go to stderr
    MainWindow w;
    if (const auto code = prepareWindow(w, c)) return *code;
    w.show();
    if (c.robot) w.showRobotPanel();
    for (auto mode : {openGuide, openEditor, arrangeWindow, runOrOpen})
        if (const auto code = mode(w, c)) return *code;
    return QApplication::exec();
}
