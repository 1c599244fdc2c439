// SAMUEL's Lamarckian polish and the transfer measured in every run (issues #26, #27).
#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/config_reader.h"
#include "core/learn/ga/learner.h"
#include "core/learn/polish/lamarck.h"
#include "core/learn/run/experiment.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "tests/support/small_experiment.h"

using namespace samuel::core;

namespace {
Experiment polishing() {
    Experiment e = samuel::test::smallExperiment(10, 5, 4, 2, 2, 10, 20);
    e.polish.every = 2;
    e.polish.top = 1;
    e.polish.episodes = 600;
    e.polish.population = 6;
    e.polish.trials = 5;
    e.polish.checkpoints = 0;
    e.polish.finalTrials = 40;
    return e;
}
std::vector<GenerationRecord> runAll(Learner& l) {
    while (!l.finished()) l.step();
    return l.curve();
}
Experiment fromText(const std::string& text, ConfigErrors& errors) {
    return experimentFromJson(nlohmann::json::parse(text), resourcePath("experiments"), errors);
}
}  // namespace

class TestLamarck : public QObject {
    Q_OBJECT
private slots:
    void polishActsWhereDueAndItsEpisodesCount() {
        Experiment plain = polishing();
        plain.polish.every = 0;
        Learner with(polishing(), {}, 2), without(plain, {}, 2);
        const auto a = runAll(with), b = runAll(without);
        for (const GenerationRecord& r : a)
            QCOMPARE(r.polished, r.generation > 0 && r.generation % 2 == 0 ? 1 : 0);
        // Generation 0 is the same; from generation 2 on, the polish's search and its
        // comparison (at least its training budget and the input's fresh trials) count.
        QCOMPARE(a[0].episodes, b[0].episodes);
        QVERIFY(a[2].episodes - b[2].episodes >= 600 + 40);
        QVERIFY(polishDue(polishing(), 2) && !polishDue(polishing(), 0) &&
                !polishDue(polishing(), 3) && !polishDue(plain, 2));
        Experiment early = polishing();
        early.polish.from = 0;
        early.polish.every = 3;
        QVERIFY(polishDue(early, 0) && polishDue(early, 3) && !polishDue(early, 2));
    }

    void polishedRunIsTheSameForAnyThreadsAndAfterResume_data() {
        QTest::addColumn<int>("pick");
        QTest::newRow("the fittest") << 1;
        QTest::newRow("a pick of three") << 3;
    }
    void polishedRunIsTheSameForAnyThreadsAndAfterResume() {
        QFETCH(int, pick);
        Experiment e = polishing();
        e.polish.pick = pick;
        e.polish.pickTrials = 10;
        Learner one(e, {}, 1), two(e, {}, 2);
        const auto expected = runAll(one);
        QVERIFY(runAll(two) == expected);
        QVERIFY(two.champion() == one.champion());
        for (int stopAfter : {2, 3}) {
            Learner first(e, {}, 2);
            for (int g = 0; g < stopAfter; ++g) first.step();
            const auto cp = nlohmann::json::parse(first.checkpointJson().dump());
            QCOMPARE(cp["experiment"]["polish"]["every"].get<int>(), 2);
            QCOMPARE(cp["experiment"]["polish"]["pick"].get<int>(), pick);
            Learner resumed = Learner::fromCheckpoint(cp, 1);
            QVERIFY(runAll(resumed) == expected);
            QVERIFY(resumed.champion() == one.champion());
        }
    }

    void pickScreensTheFittestBeforePolishing() {
        Experiment e = polishing();
        Learner l(e, {});
        LearnerState s = l.state();
        // The fittest by far, but it never moves: a pick of four must pass it over.
        s.population[0].rules =
            parseRuleSet("ruleset \"still\"\nIF forward_ir >= 0 THEN speed = 0\n").ruleSet;
        for (std::size_t m = 0; m < s.population.size(); ++m)
            s.population[m].fitness = m == 0 ? 10 : 1.0 / double(m + 1);
        LearnerState plain = s;
        QCOMPARE(membersToPolish(e, plain, 2, nullptr), std::vector<int>{0});
        QCOMPARE(plain.episodes, s.episodes);  // no screening
        e.polish.pick = 4;
        e.polish.pickTrials = 30;
        LearnerState one = s, two = s;
        const std::vector<int> a = membersToPolish(e, one, 1, nullptr);
        QCOMPARE(int(a.size()), 1);
        QVERIFY(a[0] >= 1 && a[0] <= 3);  // among the four fittest, not the still one
        QCOMPARE(one.episodes, s.episodes + 4 * 30);
        QCOMPARE(membersToPolish(e, two, 2, nullptr), a);
        e.polish.top = 2;
        LearnerState both = s;
        const std::vector<int> b = membersToPolish(e, both, 2, nullptr);
        QCOMPARE(int(b.size()), 2);
        QCOMPARE(b[0], a[0]);
        QVERIFY(b[1] != 0);
    }

    void aPolishedMemberKeepsEverythingButNumbers() {
        Experiment e = polishing();
        e.polish.episodes = 3000;
        e.polish.finalTrials = 200;
        Learner l(e, {});
        LearnerState s = l.state();
        s.population[3].fitness = 10;  // the fittest
        const Member before = s.population[3];
        const long long episodes = s.episodes;
        const auto step = polishFittest(e, s, 2, nullptr);
        QVERIFY(step && step->polished == 1);
        QVERIFY(s.episodes >= episodes + 3000 + 200);
        const Member& after = s.population[3];
        QCOMPARE(after.rules.name, before.rules.name);
        QCOMPARE(after.rules.rules.size(), before.rules.rules.size());
        bool moved = false;
        for (std::size_t i = 0; i < after.rules.rules.size(); ++i) {
            const Rule &x = after.rules.rules[i], &y = before.rules.rules[i];
            QCOMPARE(x.id, y.id);
            QVERIFY(x.stats == y.stats);
            QCOMPARE(x.conditions.size(), y.conditions.size());
            moved = moved || !x.sameBehaviour(y);
        }
        // Deterministic: this member's numbers win polish's comparison, and say so.
        QCOMPARE(step->improved, 1);
        QVERIFY(moved);
        QVERIFY(after.rules.origin.find("polished in generation 0") != std::string::npos);
        QVERIFY(after.fitness != before.fitness);
    }

    void theExperimentFileCarriesPolishAndTransfer() {
        ConfigErrors errors;
        const Experiment e = fromText(R"({"seeds": ["../seeds/wanderer.rules"],
            "polish": {"every": 10, "episodes": 5000, "link": "mirror"}})",
                                      errors);
        QVERIFY2(errors.empty(), errors.join("").c_str());
        QCOMPARE(e.polish.every, 10);
        QCOMPARE(e.polish.episodes, 5000);
        QVERIFY(e.polish.linking == GeneLinking::Mirror);
        QCOMPARE(QString::fromStdString(e.transferProfileName), QString("reality"));
        ConfigErrors back;
        const Experiment again =
            experimentFromJson(experimentToJson(e), resourcePath("experiments"), back);
        QVERIFY(back.empty());
        QCOMPARE(again.polish.episodes, 5000);
        QVERIFY(again.polish.linking == GeneLinking::Mirror);
        QCOMPARE(again.transferProfile.name, e.transferProfile.name);
        ConfigErrors none;
        const Experiment off = fromText(R"({"seeds": [], "transfer_profile": ""})", none);
        QVERIFY(off.transferProfileName.empty());
        QVERIFY(!experimentToJson(off).contains("polish"));
        ConfigErrors bad;
        fromText(
            R"({"seeds": [], "polish": {"every": -1, "top": 0, "speed": 2, "link": "sideways"}})",
            bad);
        const std::string all = bad.join("x");
        for (const char* key : {"polish.every", "polish.top", "polish.speed", "polish.link"})
            QVERIFY2(all.find(key) != std::string::npos, all.c_str());
    }

    void theCurveAndTheSummaryHoldTheTransfer() {
        QTemporaryDir tmp;
        const std::filesystem::path dir = tmp.filePath("run").toStdString();
        Learner l(polishing(), {}, 2);
        RunDirectory rd(dir, false);
        startRun(rd, l);
        while (!l.finished()) rd.record(l, *l.step(), 0.0);
        rd.finish(l, 60);
        for (const GenerationRecord& r : l.curve())
            QCOMPARE(r.reality200SuccessRate >= 0, r.checkpoint);
        const std::string csv = readTextFile(dir / "curve.csv");
        QVERIFY(csv.find(",reality200_success_rate,polished\n") != std::string::npos);
        std::vector<GenerationRecord> read = RunDirectory::curveFromCsv(csv);
        for (std::size_t i = 0; i < read.size(); ++i) {
            QCOMPARE(read[i].reality200SuccessRate, l.curve()[i].reality200SuccessRate);
            QCOMPARE(read[i].polished, l.curve()[i].polished);
        }
        const auto summary = nlohmann::json::parse(readTextFile(dir / "summary.json"));
        const auto& c = summary.at("champion");
        QCOMPARE(c.at("transfer").at("profile").get<std::string>(), std::string("reality"));
        QCOMPARE(c.at("transfer").at("trials").get<int>(), 60);
        const double d = c.at("fresh_success_rate").get<double>() -
                         c.at("transfer").at("success_rate").get<double>();
        QVERIFY(std::abs(c.at("transfer").at("difference").get<double>() - d) < 1e-12);
        QVERIFY(c.at("best_seed").at("beats_champion").is_boolean());
        QVERIFY(c.at("fresh_wilson95").size() == 2);
        // The line people read says the transfer, and names a seed that beats the champion.
        QVERIFY(RunDirectory::retestLine(c).rfind("; under reality ", 0) == 0);
        nlohmann::json beaten = c;
        beaten["best_seed"] = {
            {"name", "dodge"}, {"fresh_success_rate", 0.9}, {"beats_champion", true}};
        QVERIFY(RunDirectory::retestLine(beaten).find(
                    "; the seed dodge does better on those fresh trials (90.0 %); under reality") ==
                0);
        beaten["best_seed"]["beats_champion"] = false;
        QVERIFY(RunDirectory::retestLine(beaten).find("the seed") == std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestLamarck)
#include "test_lamarck.moc"
