// samuel-robotd: the robot stand-in, a rosbridge v2 server over a simulated Nomad 200.
//   samuel-robotd [--port P] [--secret S] [--time-scale K] [--profile NAME|FILE]
//                 [--topic KEY=NAME]... [--odom-rate HZ] [--layout SEED] [--generic [--beams N]]
#include <QCommandLineParser>
#include <QCoreApplication>
#include <csignal>
#include <cstdio>
#include <memory>

#include "app/robot/line_reader.h"
#include "app/robot/robot_server.h"
#include "core/allocator.h"
#include "core/sim/profile.h"

namespace {

// The command line's options, declared once.
struct Cli {
    QCommandLineParser parser;
    QCommandLineOption port{"port", "TCP port on 127.0.0.1.", "port", "9090"};
    QCommandLineOption scale{"time-scale", "Simulated seconds per real second.", "k", "1"};
    QCommandLineOption profile{"profile", "Simulation profile (name or file).", "profile",
                               "reality"};
    QCommandLineOption secret{"secret",
                              "Require rosbridge auth (the rosauth MAC) with this secret.", "s"};
    QCommandLineOption topic{"topic",
                             "Serve a topic under another name, e.g. cmd_vel=/robot1/cmd_vel "
                             "(keys: cmd_vel, sonar, ir, bumper, odom, estop); repeatable.",
                             "key=name"};
    QCommandLineOption odomRate{"odom-rate",
                                "Odometry messages per simulated second (the rings and bumper "
                                "come once per decision).",
                                "hz", "10"};
    QCommandLineOption layout{"layout",
                              "The layout /cmd_vel drives on outside trials (as samuel layout "
                              "--seed).",
                              "seed", "1"};
    QCommandLineOption generic{
        "generic",
        "Behave as a robot off the shelf: a 2-D lidar on /scan, /odom from where the base "
        "started, /cmd_vel, none of the /samuel services, no rings, bumper or e-stop. The "
        "operator puts the robot at a layout's start by writing 'layout SEED' on stdin."};
    QCommandLineOption beams{"beams", "Generic mode: the lidar's beams (from -pi, full circle).",
                             "n", "360"};
    Cli() {
        parser.setApplicationDescription(
            "The robot stand-in: a simulated Nomad 200 served over the rosbridge v2 protocol "
            "(docs/robot-protocol.md).");
        parser.addHelpOption();
        parser.addOptions({port, scale, profile, secret, topic, odomRate, layout, generic, beams});
    }
};

// What the command line asks for, checked.
struct Settings {
    int port = 0;
    double scale = 1, hz = 10;
    qulonglong freeLayout = 1;
    int beams = 360;
    bool generic = false;
    QString secret;
    samuel::core::Profile profile;
    samuel::core::robot::Topics topics;
};

int refuse(const char* what) {
    std::fprintf(stderr, "samuel-robotd: %s\n", what);
    return 2;
}

// 0 when the options make sense; else 2, said on stderr.
int readSettings(const Cli& cli, Settings& s) {
    bool okPort = false, okScale = false, okOdom = false, okLayout = false, okBeams = false;
    s.port = cli.parser.value(cli.port).toInt(&okPort);
    s.scale = cli.parser.value(cli.scale).toDouble(&okScale);
    s.hz = cli.parser.value(cli.odomRate).toDouble(&okOdom);
    s.freeLayout = cli.parser.value(cli.layout).toULongLong(&okLayout);
    s.beams = cli.parser.value(cli.beams).toInt(&okBeams);
    s.generic = cli.parser.isSet(cli.generic);
    s.secret = cli.parser.value(cli.secret);
    if (!okOdom || !(s.hz > 0 && s.hz <= 1000))
        return refuse("--odom-rate: expected a number in (0, 1000]");
    if (!okBeams || s.beams < 8 || s.beams > 20000)
        return refuse("--beams: expected a whole number in [8, 20000]");
    if (s.generic && cli.parser.isSet(cli.topic))
        return refuse(
            "--generic serves /scan, /odom and /cmd_vel; --topic is for the stand-in's own "
            "protocol");
    if (!okLayout) return refuse("--layout: expected a whole number >= 0");
    if (!okPort || s.port < 0 || s.port > 65535) return refuse("--port: expected 0..65535");
    if (!okScale || !(s.scale > 0 && s.scale <= 1000))
        return refuse("--time-scale: expected a number in (0, 1000]");
    try {
        s.profile = samuel::core::loadProfile(cli.parser.value(cli.profile).toStdString());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "samuel-robotd: --profile: %s\n", e.what());
        return 2;
    }
    for (const QString& t : cli.parser.values(cli.topic))
        if (const std::string why = samuel::core::robot::setTopic(s.topics, t.toStdString());
            !why.empty()) {
            std::fprintf(stderr, "samuel-robotd: --topic %s: %s\n", qPrintable(t), why.c_str());
            return 2;
        }
    return 0;
}

// Generic mode: the operator's placements arrive on stdin, one "layout SEED" a line.
std::unique_ptr<samuel::app::LineReader> readPlacements(samuel::app::RobotServer& server) {
    auto placements = std::make_unique<samuel::app::LineReader>(0);
    QObject::connect(
        placements.get(), &samuel::app::LineReader::lineRead, [&server](const QString& l) {
            const QStringList w = l.split(' ', Qt::SkipEmptyParts);
            bool ok = false;
            const qulonglong seed = w.size() == 2 ? w[1].toULongLong(&ok) : 0;
            if (w.size() == 2 && w[0] == "layout" && ok)
                server.place(seed);
            else if (!w.isEmpty())
                std::fprintf(stderr, "samuel-robotd: stdin: expected 'layout SEED', got '%s'\n",
                             qPrintable(l));
        });
    return placements;
}

void sayListening(const samuel::app::RobotServer& server, const Settings& s) {
    if (server.generic())
        std::fprintf(stderr,
                     "samuel-robotd: listening on ws://127.0.0.1:%d (generic: /scan of %d beams "
                     "and /odom at %g Hz, /cmd_vel, no trial services; profile %s, time x%g; the "
                     "robot at the start of layout %llu; 'layout SEED' on stdin places it)\n",
                     int(server.port()), s.beams, s.hz, s.profile.name.c_str(), s.scale,
                     s.freeLayout);
    else
        std::fprintf(stderr,
                     "samuel-robotd: listening on ws://127.0.0.1:%d (profile %s, time x%g, "
                     "odometry %g Hz; outside trials /cmd_vel drives on layout %llu)\n",
                     int(server.port()), s.profile.name.c_str(), s.scale, s.hz, s.freeLayout);
}

}  // namespace

int main(int argc, char** argv) {
    samuel::core::keepFreedMemory();  // before any thread: episodes reuse freed pages
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("samuel-robotd");
    Cli cli;
    cli.parser.process(app);
    Settings s;
    if (const int rc = readSettings(cli, s); rc != 0) return rc;
    samuel::app::RobotServer server(samuel::core::Task{}, s.profile, s.scale);
    server.setTopics(s.topics);
    server.setOdometryRate(s.hz);
    server.setFreeDriveLayout(s.freeLayout);
    std::unique_ptr<samuel::app::LineReader> placements;
    if (s.generic) {
        server.setGeneric(s.beams);
        placements = readPlacements(server);
    }
    QObject::connect(&server, &samuel::app::RobotServer::logLine, [](const QString& l) {
        std::fprintf(stderr, "samuel-robotd: %s\n", qPrintable(l));
    });
    server.setSecret(s.secret);
    QString error;
    if (!server.listen(QHostAddress::LocalHost, quint16(s.port), &error)) {
        std::fprintf(stderr, "samuel-robotd: cannot listen on 127.0.0.1:%d: %s\n", s.port,
                     qPrintable(error));
        return 1;
    }
    sayListening(server, s);
    // SIGINT and SIGTERM end the event loop cleanly.
    for (int sig : {SIGINT, SIGTERM}) std::signal(sig, [](int) { QCoreApplication::quit(); });
    return app.exec();
}
