// The instruments: operator ledger, lineage and the strength check.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/learn/ga/learner.h"
#include "core/learn/ga/ledger.h"
#include "core/resources.h"
#include "tests/support/small_experiment.h"

using namespace samuel::core;

namespace {

Rule ruleWith(int id, const char* op, int born, double strength) {
    Rule r;
    r.sets[0] = true;
    r.id = id;
    r.op = op;
    r.born = born;
    r.stats[0].strength = strength;
    return r;
}

Member member(const std::string& name, std::vector<Rule> rules, std::vector<int> activeTrials,
              std::vector<double> activePayoff) {
    Member m;
    m.rules.name = name;
    m.rules.rules = std::move(rules);
    m.log.activeTrials = std::move(activeTrials);
    m.log.activePayoff = std::move(activePayoff);
    m.trials = 10;
    return m;
}

const LedgerRow* find(const std::vector<LedgerRow>& rows, int g, const std::string& op) {
    for (const auto& r : rows)
        if (r.generation == g && r.op == op) return &r;
    return nullptr;
}

Experiment small() {
    Experiment e = samuel::test::smallExperiment(10, 5, 4, 2, 2, 5, 10);
    e.ga.pairedParents = true;
    return e;
}

}  // namespace

class TestLedger : public QObject {
    Q_OBJECT
private slots:
    void talliesFiredSurvivedAndPairedGains() {
        Ledger l;
        l.observe(0, {member("g0-0", {ruleWith(1, "seed", 0, 0.5)}, {1}, {0.5})});
        // Generation 1: a mutate child whose new rule fires, paired against its parent.
        Member c = member("g1-0", {ruleWith(1, "seed", 0, 0.5), ruleWith(2, "mutate", 1, 0.5)},
                          {1, 1}, {0.6, 0.6});
        c.breeding.parent = "g0-0";
        c.breeding.ops = {"mutate"};
        c.fitness = 0.6;
        c.successes = 7;
        c.paired = {true, 0.4, 5};
        // A creep child whose new rule never fires and is gone a generation later.
        Member d = member("g1-1", {ruleWith(1, "seed", 0, 0.5), ruleWith(3, "creep", 1, 0.5)},
                          {1, 0}, {0.2, 0});
        d.breeding.parent = "g0-0";
        d.breeding.ops = {"creep"};
        d.breeding.mate = "g0-0x";
        l.observe(1, {c, d});
        auto rows = l.rows();
        const LedgerRow* mu = find(rows, 1, "mutate");
        QVERIFY(mu);
        QCOMPARE(mu->children, 1);
        QCOMPARE(mu->rules, 1);
        QCOMPARE(mu->fired, 1);
        QCOMPARE(mu->survived, -1);  // not known before generation 6
        QCOMPARE(mu->paired, 1);
        QVERIFY(std::fabs(mu->payoffGain - 0.2) < 1e-12);
        QVERIFY(std::fabs(mu->successGain - 0.2) < 1e-12);
        const LedgerRow* cr = find(rows, 1, "creep");
        QVERIFY(cr);
        QCOMPARE(cr->fired, 0);
        QCOMPARE(cr->paired, 0);
        QVERIFY(find(rows, 1, "crossover"));
        // Rule 2 lives on to generation 6, rule 3 does not.
        for (int g = 2; g <= 6; ++g) {
            Member k = member("g" + std::to_string(g) + "-0",
                              {ruleWith(1, "seed", 0, 0.5), ruleWith(2, "mutate", 1, 0.5)}, {1, 1},
                              {0.5, 0.5});
            k.breeding.parent = "g" + std::to_string(g - 1) + "-0";
            l.observe(g, {k});
        }
        rows = l.rows();
        QCOMPARE(find(rows, 1, "mutate")->survived, 1);
        QCOMPARE(find(rows, 1, "creep")->survived, 0);
        // Lineage: oldest first, linked by parents.
        const auto line = l.lineage("g6-0");
        QCOMPARE(line.size(), std::size_t(7));
        QCOMPARE(line.front().name, std::string("g0-0"));
        QCOMPARE(line[1].ops, std::string("mutate"));
        QVERIFY(line[1].paired);
        // Saved and read back, the ledger says the same.
        const Ledger back = Ledger::fromJson(nlohmann::json::parse(l.toJson().dump()));
        QCOMPARE(QString::fromStdString(Ledger::rowsCsv(back.rows())),
                 QString::fromStdString(Ledger::rowsCsv(l.rows())));
        QCOMPARE(back.toJson(), l.toJson());
    }

    void strengthCorrelationFollowsPayoffs() {
        Ledger l;
        l.observe(0, {member("a",
                             {ruleWith(1, "seed", 0, 0.1), ruleWith(2, "seed", 0, 0.2),
                              ruleWith(3, "seed", 0, 0.3)},
                             {2, 2, 2}, {0.2, 0.4, 0.6})});
        QCOMPARE(l.strengths().size(), std::size_t(1));
        QCOMPARE(l.strengths()[0].members, 1);
        QVERIFY(std::fabs(l.strengths()[0].correlation - 1.0) < 1e-9);
        l.observe(1, {member("b",
                             {ruleWith(1, "seed", 0, 0.3), ruleWith(2, "seed", 0, 0.2),
                              ruleWith(3, "seed", 0, 0.1)},
                             {2, 2, 2}, {0.2, 0.4, 0.6})});
        QVERIFY(std::fabs(l.strengths()[1].correlation + 1.0) < 1e-9);
    }

    void unchangedChildrenGainNothing() {
        // No crossover, no operators, no deletion: every child is its parent, so its paired
        // gain on the same trials is exactly zero.
        Experiment e = small();
        e.ga.crossoverRate = 0;
        e.ga.newRulesPerGeneration = 0;
        Learner l(e, {});
        while (!l.finished()) l.step();
        const auto rows = l.ledger().rows();
        int paired = 0;
        for (const auto& r : rows) {
            QCOMPARE(r.op, std::string("unchanged"));
            paired += r.paired;
            QCOMPARE(r.payoffGain, 0.0);
        }
        QCOMPARE(paired, e.ga.generations * e.ga.populationSize);
    }

    void pairedTrialsChangeNothingTheLearnerDoes() {
        Experiment off = small();
        off.ga.pairedParents = false;
        Learner a(small(), {}), b(off, {});
        while (!a.finished()) a.step();
        while (!b.finished()) b.step();
        // The same run; only the episodes spent differ (the parents' runs are counted).
        auto ca = a.curve(), cb = b.curve();
        QVERIFY(ca.back().episodes > cb.back().episodes);
        for (auto* c : {&ca, &cb})
            for (auto& r : *c) r.episodes = 0;
        QVERIFY(ca == cb);
        QVERIFY(a.champion() == b.champion());
    }

    void eliteMemoryAveragesEveryEvaluation() {
        Member m;
        m.rules.rules.push_back(ruleWith(1, "seed", 0, 0.5));
        m.pastTrials = 20;
        m.pastPayoff = 10;  // a mean of 0.5 over its earlier 20 trials
        std::vector<TrialRecord> trials(20);
        for (auto& t : trials) {
            t.result.payoff = 1.0;
            t.result.outcome = Outcome::Success;
            t.active.assign(1, 1);
            t.matched.assign(1, 1);
        }
        Rng rng(1);
        absorbTrials(m, trials, small().ga, true, rng);
        QCOMPARE(m.fitness, 0.75);
        m.pastTrials = 0;
        absorbTrials(m, trials, small().ga, true, rng);
        QCOMPARE(m.fitness, 1.0);
    }

    void operatorChanceZeroMakesNoRules() {
        Experiment e = small();
        e.ga.operatorChance = 0;
        e.ga.crossoverRate = 0;
        Learner l(e, {});
        while (!l.finished()) l.step();
        for (const auto& r : l.ledger().rows()) QCOMPARE(r.op, std::string("unchanged"));
        e.ga.operatorChance = 1;
        Learner k(e, {});
        while (!k.finished()) k.step();
        bool made = false;
        for (const auto& r : k.ledger().rows()) made = made || r.op != "unchanged";
        QVERIFY(made);
    }

    void screeningSendsWorseChildrenBack() {
        Experiment e = small();
        e.ga.screenTrials = 5;
        Learner one(e, {}, 1), two(e, {}, 2);
        while (!one.finished()) one.step();
        while (!two.finished()) two.step();
        QVERIFY(one.curve() == two.curve());
        int screened = 0, kept = 0;
        for (const auto& r : one.ledger().rows()) {
            if (r.op == "screened") screened += r.children;
            if (r.op == "crossover") kept += r.children;
        }
        QVERIFY(screened > 0);
        QVERIFY(kept > 0);
        // A screened child is its parent again: on the fitness trials it gains exactly 0.
        for (const auto& r : one.ledger().rows())
            if (r.op == "screened") QCOMPARE(r.payoffGain, 0.0);
    }

    void operatorsLeaveTracesAndResumeKeepsThem() {
        Learner whole(small(), {});
        while (!whole.finished()) whole.step();
        const auto rows = whole.ledger().rows();
        QVERIFY(find(rows, 1, "crossover") && find(rows, 1, "crossover")->paired > 0);
        int made = 0;
        for (const auto& r : rows)
            if (r.op != "crossover" && r.op != "delete" && r.op != "unchanged") made += r.rules;
        QVERIFY(made > 0);
        Learner first(small(), {});
        first.step();
        first.step();
        Learner resumed =
            Learner::fromCheckpoint(nlohmann::json::parse(first.checkpointJson().dump()), 1);
        while (!resumed.finished()) resumed.step();
        QCOMPARE(resumed.ledger().toJson(), whole.ledger().toJson());
    }
};

QTEST_APPLESS_MAIN(TestLedger)
#include "test_ledger.moc"
