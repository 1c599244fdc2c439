// Interventions: an edited rule set put into a run gives the same run whether it was made
// between generations, planned from the start (a replay), or carried through a resume; the
// file form is checked entry by entry.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/learn/ga/learner.h"
#include "core/learn/run/intervention.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "tests/support/small_experiment.h"

using namespace samuel::core;

namespace {
Experiment small() {
    return samuel::test::smallExperiment(10, 5, 5, 2, 2, 6, 12);
}

std::vector<Intervention> edits() {
    Intervention replace;
    replace.generation = 2;
    replace.member = 3;
    replace.source = "g1-4";
    replace.text = printRuleSet(loadRuleSet(resourcePath("reference/cem-side-aware.rules")));
    Intervention add;
    add.generation = 2;
    add.mode = "add";
    add.source = "by hand";
    add.text = "ruleset \"straight\"\nIF true THEN speed = 5 AND turn = 0\n";
    return {replace, add};
}

std::vector<GenerationRecord> runAll(Learner& l) {
    while (!l.finished()) l.step();
    return l.curve();
}

bool same(const std::vector<GenerationRecord>& a, const std::vector<GenerationRecord>& b) {
    return a == b;
}
}  // namespace

class TestInterventions : public QObject {
    Q_OBJECT
private slots:
    void betweenGenerationsEqualsReplayEqualsResume() {
        // Made between generations, as the GUI does.
        Learner live(small(), {}, 2);
        live.step();
        live.step();
        QCOMPARE(live.generation(), 2);
        for (Intervention iv : edits()) live.planIntervention(iv);
        const auto liveCurve = runAll(live);
        QCOMPARE(live.population().size(), std::size_t(10));  // the next generation: usual size
        // Replayed from the record, planned before the run starts, on another thread count.
        const auto record = interventionsFromJson(interventionsToJson(live.interventions()), "t");
        QCOMPARE(record, live.interventions());
        Learner replay(small(), {}, 1);
        for (const Intervention& iv : record) replay.planIntervention(iv);
        QVERIFY(same(runAll(replay), liveCurve));
        // Through a checkpoint taken before the intervention's generation.
        Learner first(small(), {}, 2);
        for (const Intervention& iv : record) first.planIntervention(iv);
        first.step();
        Learner resumed = Learner::fromCheckpoint(first.checkpointJson(), 2);
        QCOMPARE(resumed.interventions(), record);
        QVERIFY(same(runAll(resumed), liveCurve));
        // And it changed the run: without it the curve differs.
        Learner plain(small(), {}, 2);
        QVERIFY(!same(runAll(plain), liveCurve));
    }

    void theEditedMembersAreThere() {
        Learner l(small(), {}, 2);
        l.step();
        l.step();
        for (Intervention iv : edits()) l.planIntervention(iv);
        l.step();  // generation 2 evaluated with them
        int edited = 0;
        for (const MemberSummary& m : l.lastSummaries())
            edited += m.origin.rfind("edited ", 0) == 0;
        QCOMPARE(edited, 2);
        QCOMPARE(l.lastSummaries().size(), std::size_t(11));  // one added for that generation
        // A generation that has begun takes no more.
        Intervention late = edits()[0];
        late.generation = 2;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, l.planIntervention(late));
    }

    void badRecordsSayWhereAndWhat() {
        auto why = [](const char* text) {
            try {
                interventionsFromJson(nlohmann::json::parse(text), "interventions.json");
            } catch (const std::runtime_error& e) {
                return std::string(e.what());
            }
            return std::string();
        };
        QCOMPARE(why("{}"), std::string("interventions.json: expected a list of interventions"));
        QVERIFY(why(R"([{"generation": -1, "member": 0, "rules": ""}])")
                    .find("entry 1: 'generation' must be a whole number >= 0") !=
                std::string::npos);
        QVERIFY(why(R"([{"generation": 1, "mode": "swap", "rules": ""}])").find("'mode' must be") !=
                std::string::npos);
        QVERIFY(why(R"([{"generation": 1, "member": 0}])").find("'rules' is missing") !=
                std::string::npos);
        const std::string bad = why(
            R"([{"generation": 1, "member": 0, "rules": "IF forward_sonr < 3 THEN turn = 5"}])");
        QVERIFY2(bad.find("entry 1: rules:1:4:") != std::string::npos, bad.c_str());
        QVERIFY(why(R"([{"generation": 3, "mode": "add", "rules": "IF true THEN speed = 1"}])")
                    .empty());
        // A replaced member that does not exist stops the step with a reason.
        Learner l(small(), {}, 1);
        Intervention iv = edits()[0];
        iv.generation = 0;
        iv.member = 99;
        l.planIntervention(iv);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, l.step());
    }
};

QTEST_APPLESS_MAIN(TestInterventions)
#include "test_interventions.moc"
