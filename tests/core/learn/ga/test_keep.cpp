// The best kept (issue #36): the race's evidence, the champion replaced only on it, the point
// and polish on the champion, the pool put back into the population, determinism and resume.
#include <QtTest>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/config_reader.h"
#include "core/learn/ga/keep.h"
#include "core/learn/ga/learner.h"
#include "core/learn/run/experiment.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "tests/support/small_experiment.h"

using namespace samuel::core;

namespace {
Experiment keeping() {
    Experiment e = samuel::test::smallExperiment(10, 4, 6, 2, 2, 10, 20);
    e.ga.commonLayouts = true;
    e.keep.pool = 3;
    e.keep.challengers = 2;
    e.keep.trials = 6;
    e.keep.firstTrials = 12;
    return e;
}
KeptEntry entry(const std::string& name, long long from, const std::string& outcomes) {
    KeptEntry k;
    k.rules.name = name;
    k.from = from;
    k.outcomes = outcomes;
    return k;
}
std::vector<GenerationRecord> runAll(Learner& l) {
    while (!l.finished()) l.step();
    return l.curve();
}
}  // namespace

class TestKeep : public QObject {
    Q_OBJECT
private slots:
    void pairsOnlyTheLayoutsBothPlayed() {
        // a played layouts 0..5, b 2..7: they share 2..5.
        const KeptEntry a = entry("a", 0, "001100"), b = entry("b", 2, "011011");
        const PairedTable t = pairKept(a, b);
        QCOMPARE(t.n(), 4);
        QCOMPARE(t.both, 1);        // layout 3
        QCOMPARE(t.firstOnly, 1);   // layout 2
        QCOMPARE(t.secondOnly, 1);  // layout 4
        QCOMPARE(t.neither, 1);     // layout 5
        QCOMPARE(pairKept(b, a).firstOnly, 1);
        QCOMPARE(pairKept(a, entry("c", 6, "11")).n(), 0);
    }

    void beatingNeedsTheEvidence() {
        // 12 wins against 2 losses on shared layouts: one-sided p = 0.0065.
        const KeptEntry champ = entry("c", 0, std::string(12, '0') + std::string(2, '1') + "11");
        const KeptEntry strong = entry("s", 0, std::string(12, '1') + std::string(2, '0') + "11");
        QVERIFY(beats(strong, champ, 0.95));
        QVERIFY(beats(strong, champ, 0.99));
        QVERIFY(!beats(champ, strong, 0.95));
        // 6 against 3: ahead, not shown (p = 0.25).
        const KeptEntry lucky = entry("l", 0, "111111000");
        const KeptEntry held = entry("h", 0, "000000111");
        QVERIFY(!beats(lucky, held, 0.95));
        QVERIFY(!beats(held, held, 0.5));  // no discordant pairs, no win
    }

    void controllersAreAlikeByRulesAndStrengths() {
        const RuleSet a =
            parseRuleSet("ruleset \"a\"\nIF forward_ir >= 0 THEN speed = 5\n").ruleSet;
        RuleSet b = a;
        b.name = "b";
        b.rules[0].matches = 40;  // counters are not behaviour
        QVERIFY(sameController(a, b));
        b.rules[0].stats[0].strength += 0.1;
        b.rules[0].stats[1].strength += 0.1;
        QVERIFY(!sameController(a, b));
    }

    void theRaceCountsAndThePointIsTheChampion() {
        Experiment plain = keeping();
        plain.keep.pool = 0;
        Learner with(keeping(), {}, 2), without(plain, {}, 2);
        with.step();
        without.step();
        // Generation 0: the first race of `first_trials` layouts, and nothing else: the five
        // seeds and up to three of the fittest besides.
        const long long race = with.curve()[0].episodes - without.curve()[0].episodes;
        QCOMPARE(race % 12, 0LL);
        QVERIFY(race >= 5 * 12 && race <= 8 * 12);
        QCOMPARE(int(with.state().kept.size()), 3);
        QCOMPARE(with.state().raced, 12LL);
        const auto ok = with.state().keptLine.starts_with("kept: champion ");
        QVERIFY2(ok, with.state().keptLine.c_str());
        while (!with.finished()) {
            const auto rec = with.step();
            const auto& kept = with.state().kept;
            QVERIFY(int(kept.size()) <= 3);
            for (const KeptEntry& k : kept)
                QCOMPARE(k.from + (long long)k.outcomes.size(), with.state().raced);
            // The point is the kept champion's, and the run's champion follows it.
            if (rec->checkpoint) {
                QCOMPARE(rec->testedRuleSet, kept.front().rules.name);
                QVERIFY(sameController(with.champion().rules, kept.front().rules));
                QCOMPARE(with.champion().successRate, rec->test200SuccessRate);
            }
            // Every kept rule set is in the next population (the last generation breeds none).
            if (with.finished()) break;
            for (const KeptEntry& k : kept) {
                bool there = false;
                for (const Member& m : with.population())
                    there = there || sameController(m.rules, k.rules);
                QVERIFY2(there, k.rules.name.c_str());
            }
        }
    }

    void aChampionLeavesOnlyForOneThatBeatsIt() {
        // A champion that never moves, and the paper's seeds as challengers: it keeps its place
        // until one has beaten it on the same layouts, and then loses it at once.
        Experiment e = keeping();
        e.keep.pool = 20;  // no cut: the old champion stays to be compared
        Learner l(e, {}, 2);
        LearnerState s = l.state();
        for (std::size_t m = 0; m < s.population.size(); ++m)
            s.population[m].fitness = 1.0 / double(m + 1);
        KeptEntry still;
        still.rules =
            parseRuleSet("ruleset \"still\"\nIF forward_ir >= 0 THEN speed = 0\n").ruleSet;
        still.outcomes = std::string(12, '0');
        s.kept = {still};
        s.raced = 12;
        int races = 0;
        while (sameController(s.kept.front().rules, still.rules)) {
            QVERIFY2(++races < 20, "no challenger ever beat a rule set that never moves");
            const LearnerState before = s;
            const auto step = raceKept(e, s, 2, nullptr);
            QVERIFY(step);
            QCOMPARE(s.episodes - before.episodes,
                     (long long)(before.kept.size() + std::size_t(step->entered)) * e.keep.trials);
            const KeptEntry& champion = s.kept.front();
            if (!sameController(champion.rules, still.rules)) {
                QVERIFY(step->newChampion);
                const auto old = std::find_if(s.kept.begin(), s.kept.end(), [&](const auto& k) {
                    return sameController(k.rules, still.rules);
                });
                QVERIFY(old != s.kept.end());
                QVERIFY(beats(champion, *old, e.keep.confidence));
            } else {
                QVERIFY(!step->newChampion);
                for (std::size_t i = 1; i < s.kept.size(); ++i)
                    QVERIFY(!beats(s.kept[i], champion, e.keep.confidence));
            }
        }
        qInfo("the still champion held for %d races", races);
        // Now the other way round: the still rule set as a challenger never takes over.
        const KeptEntry champion = s.kept.front();
        for (Member& m : s.population) m.rules = champion.rules;  // no other challenger
        KeptEntry challenger = still;
        challenger.from = s.raced;
        challenger.outcomes.clear();
        s.kept = {champion, challenger};
        for (int r = 0; r < 8; ++r) {
            QVERIFY(raceKept(e, s, 2, nullptr));
            QVERIFY(sameController(s.kept.front().rules, champion.rules));
        }
    }

    void keptRunIsTheSameForAnyThreadsAndAfterResume() {
        Experiment e = keeping();
        e.polish.every = 3;
        e.polish.episodes = 300;
        e.polish.population = 6;
        e.polish.trials = 5;
        e.polish.checkpoints = 0;
        e.polish.finalTrials = 30;
        Learner one(e, {}, 1), two(e, {}, 2);
        const auto expected = runAll(one);
        QVERIFY(runAll(two) == expected);
        QVERIFY(two.state().kept == one.state().kept);
        QVERIFY(two.champion() == one.champion());
        for (int stopAfter : {1, 4}) {
            Learner first(e, {}, 2);
            for (int g = 0; g < stopAfter; ++g) first.step();
            const auto cp = nlohmann::json::parse(first.checkpointJson().dump());
            QCOMPARE(cp["experiment"]["keep"]["pool"].get<int>(), 3);
            Learner resumed = Learner::fromCheckpoint(cp, 1);
            QVERIFY(resumed.state().kept == first.state().kept);
            QVERIFY(runAll(resumed) == expected);
            QVERIFY(resumed.state().kept == one.state().kept);
        }
    }

    void thePaperCheckpointHasNoKeep() {
        Learner l(samuel::test::smallExperiment(6, 2, 1), {}, 1);
        l.step();
        const nlohmann::json cp = l.checkpointJson();
        QVERIFY(!cp.contains("kept"));
        QVERIFY(!cp["experiment"].contains("keep"));
        QVERIFY(l.state().kept.empty());
    }

    void aBadRaceRecordIsSaidNotRead() {
        Learner l(keeping(), {}, 1);
        l.step();
        nlohmann::json cp = l.checkpointJson();
        cp["kept"]["pool"][0]["outcomes"] = "01x";
        try {
            Learner::fromCheckpoint(cp, 1);
            QFAIL("read a bad race record");
        } catch (const std::runtime_error& err) {
            QVERIFY2(std::string(err.what()).find("kept") != std::string::npos, err.what());
        }
    }

    void theKeepSectionIsReadAndChecked() {
        ConfigErrors errors;
        const auto read = [&](const std::string& keep) {
            errors = {};
            nlohmann::json j =
                nlohmann::json::parse(R"({"name": "k", "seeds": ["../seeds/wanderer.rules"]})");
            j["keep"] = nlohmann::json::parse(keep);
            return experimentFromJson(j, resourcePath("experiments"), errors);
        };
        const Experiment e = read(R"({"pool": 4, "trials": 30, "confidence": 0.99})");
        QVERIFY2(errors.empty(), errors.join("experiment").c_str());
        QCOMPARE(e.keep.pool, 4);
        QCOMPARE(e.keep.trials, 30);
        QCOMPARE(e.keep.challengers, 2);
        QCOMPARE(experimentToJson(e)["keep"]["confidence"].get<double>(), 0.99);
        read(R"({"pool": -1, "trails": 3})");
        const std::string all = errors.join("experiment");
        QVERIFY2(all.find("keep.pool") != std::string::npos, all.c_str());
        QVERIFY2(all.find("trails") != std::string::npos, all.c_str());
    }

    void theCurveSaysWhenItFellBelowItsStart() {
        std::vector<GenerationRecord> curve(3);
        for (int g = 0; g < 3; ++g) curve[std::size_t(g)].generation = g * 5;
        curve[0].checkpoint = curve[2].checkpoint = true;
        curve[0].test200SuccessRate = 0.885;
        curve[2].test200SuccessRate = 0.81;
        const std::string line = RunDirectory::belowStartLine(curve, 200);
        QVERIFY2(line.starts_with("generation 10's point, 81.0 %, is 7.5 points below "
                                  "generation 0's 88.5 %"),
                 line.c_str());
        QVERIFY2(line.find("interval of the difference -14.") != std::string::npos, line.c_str());
        curve[2].test200SuccessRate = 0.885;
        QVERIFY(RunDirectory::belowStartLine(curve, 200).empty());
        curve[2].test200SuccessRate = 0.5;
        curve[2].checkpoint = false;
        QVERIFY(RunDirectory::belowStartLine(curve, 200).empty());
    }
};

QTEST_APPLESS_MAIN(TestKeep)
#include "test_keep.moc"
