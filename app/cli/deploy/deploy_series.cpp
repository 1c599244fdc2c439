// samuel deploy's series: each trial started, judged, told and followed by the next.
#include "app/cli/deploy/deploy_series.h"

#include <QCoreApplication>
#include <iostream>

#include "core/learn/measure/trials.h"

namespace samuel::app::cli {

DeploySeries::DeploySeries(const DeployOpts& o, const core::robot::RobotSpec& robot,
                           const std::string& mode, const core::RuleSet& rules,
                           const core::Task& task)
    : o_(o), rules_(rules), client_(task) {
    client_.setSecret(QString::fromStdString(o.secret));
    client_.setRobot(robot);
    if (mode != "none")
        person_ = std::make_unique<DeployOperator>(
            mode == "json" ? DeployOperator::Mode::Json : DeployOperator::Mode::Ask, task);
    guard_.setSingleShot(true);
    r_.started = QDateTime::currentDateTime();
    if (person_) connectOperator();
    connectClient();
}

// Connects, runs the series to its end, and says how it went.
SeriesResult DeploySeries::run(const QUrl& url) {
    client_.connectTo(url);
    r_.rc = QCoreApplication::exec();
    return r_;
}

// Trial t's layout: the same as `samuel test --seed S` on trial t.
std::uint64_t DeploySeries::layoutOf(std::size_t t) const {
    return core::trialSeeds(o_.seed, core::Stream::User, {t}).layout;
}

void DeploySeries::startTrial() {
    guard_.start(int(o_.timeout * 1000));
    // A trial stopped by the time limit latched the e-stop: the series is a deliberate
    // command, so each trial starts with it cleared (where the robot has a way).
    client_.clearEstop();
    client_.runTrial(rules_, layoutOf(r_.done.size()));
}

void DeploySeries::next() {
    if (broken_) return;
    if (int(r_.done.size()) == o_.trials) return QCoreApplication::exit(0);
    if (person_)
        person_->ask(int(r_.done.size()), o_.trials, layoutOf(r_.done.size()));
    else
        startTrial();
}

void DeploySeries::onAnswer(OperatorAnswer a) {
    if (a == OperatorAnswer::Start) return startTrial();
    if (a == OperatorAnswer::Skip) {
        RobotTrial skipped;
        skipped.layoutSeed = layoutOf(r_.done.size());
        skipped.outcome = "skipped";
        r_.done.push_back(skipped);
        return next();
    }
    QCoreApplication::exit(0);  // stop: the series ends with what ran
}

void DeploySeries::connectOperator() {
    QObject::connect(person_.get(), &DeployOperator::answered, qApp,
                     [this](OperatorAnswer a) { onAnswer(a); });
    QObject::connect(person_.get(), &DeployOperator::gone, qApp, [this] {
        r_.failure =
            "the operator's input ended before trial " + std::to_string(r_.done.size() + 1);
        QCoreApplication::exit(4);  // a series cut short: the partial tally, exit 1
    });
}

void DeploySeries::onTrialFinished(const RobotTrial& t) {
    guard_.stop();
    if (broken_) return;
    r_.done.push_back(t);
    if (!o_.json) {
        std::cerr << "trial " << r_.done.size() << "/" << o_.trials << ": layout " << t.layoutSeed
                  << " " << t.outcome << " after " << t.decisions << " decisions";
        if (t.missed > 0) std::cerr << " (" << t.missed << " reading(s) lost)";
        if (!t.reason.empty()) std::cerr << ": " << t.reason;
        std::cerr << "\n";
    }
    if (person_) person_->tell(int(r_.done.size()) - 1, t.outcome, t.decisions);
    QTimer::singleShot(0, qApp, [this] { next(); });
}

void DeploySeries::onDisconnected() {
    if (int(r_.done.size()) >= o_.trials) return;
    broken_ = true;
    guard_.stop();
    // Say the cause: a secret helps only when authentication was refused.
    r_.failure = client_.authenticationRefused()
                     ? "the robot refused authentication" +
                           std::string(o_.secret.empty() ? " (does it want --secret?)"
                                                         : " (is the secret right?)")
                     : "connection lost after trial " + std::to_string(r_.done.size());
    // Let a trialInterrupted emitted right after this reach us before leaving.
    QTimer::singleShot(0, qApp, [] { QCoreApplication::exit(3); });
}

void DeploySeries::connectClient() {
    QObject::connect(&client_, &RobotClient::connected, qApp, [this] {
        reached_ = true;
        next();
    });
    QObject::connect(&client_, &RobotClient::trialFinished, qApp,
                     [this](const RobotTrial& t) { onTrialFinished(t); });
    QObject::connect(&client_, &RobotClient::problem, qApp, [this](const QString& m) {
        if (!reached_) {
            r_.failure = "cannot reach " + o_.url + ": " + m.toStdString();
            QCoreApplication::exit(1);
        } else if (!o_.json) {
            std::cerr << "samuel deploy: " << m.toStdString() << "\n";
        }
    });
    QObject::connect(&client_, &RobotClient::trialInterrupted, qApp,
                     [this](const RobotTrial& t) { r_.interrupted = t; });
    QObject::connect(&client_, &RobotClient::disconnected, qApp, [this] { onDisconnected(); });
    QObject::connect(&guard_, &QTimer::timeout, qApp, [this] {
        client_.stop();  // trialFinished("stopped") continues with the next trial
    });
}

}  // namespace samuel::app::cli
