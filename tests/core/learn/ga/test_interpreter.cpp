// The interpreter: matching, partial matching, conflict resolution, held actions, credit.
#include <QtTest>

#include <cmath>
#include <set>

#include "core/learn/ga/interpreter.h"
#include "core/rules/rule_text.h"

using namespace samuel::core;

namespace {
RuleSet rules(const char* text) {
    ParseResult r = parseRuleSet(text);
    if (!r.ok()) qFatal("bad test rules: %s", r.diagnostics[0].message.c_str());
    return r.ruleSet;
}
SensorState state(double front, double bearing, double range = 200) {
    SensorState s{};
    s.fill(0);
    s[size_t(Attr::ForwardSonar)] = front;
    s[size_t(Attr::Bearing)] = bearing;
    s[size_t(Attr::Range)] = range;
    s[size_t(Attr::ForwardIr)] = 24;
    return s;
}
}  // namespace

class TestInterpreter : public QObject {
    Q_OBJECT
private slots:
    void fullMatchFires() {
        const RuleSet rs = rules(
            "IF forward_sonar < 30 AND bearing > 10 THEN turn = 20\n"
            "IF forward_sonar >= 30 THEN speed = 5 AND turn = 0\n");
        Interpreter in(rs);
        in.beginEpisode(1);
        Decision d = in.decide(state(20, 30), {});
        QCOMPARE(d.match, MatchKind::Full);
        QCOMPARE(d.turnRule, 0);
        QCOMPARE(d.action.turn, 20.0);
        QCOMPARE(d.speedRule, -1);  // no matching rule sets speed: it is held
        QCOMPARE(d.action.speed, 0.0);
        d = in.decide(state(100, 30), d.action);
        QCOMPARE(d.turnRule, 1);
        QCOMPARE(d.action.speed, 5.0);
        QCOMPARE(in.active()[0], std::uint8_t(2));  // turn only
        QCOMPARE(in.active()[1], std::uint8_t(3));  // speed and turn
    }

    void unsetActionKeepsPreviousValue() {
        const RuleSet rs = rules("IF bearing > 10 THEN turn = 20\n");
        Interpreter in(rs);
        in.beginEpisode(1);
        const Decision d = in.decide(state(100, 30), {3, -5});
        QCOMPARE(d.action.speed, 3.0);
        QCOMPARE(d.action.turn, 20.0);
    }

    void partialMatchTakesMostSatisfiedConditions() {
        const RuleSet rs = rules(
            "IF forward_sonar < 30 AND bearing > 10 AND range < 100 THEN turn = 20\n"   // 1 of 3
            "IF forward_sonar < 30 AND bearing < -10 THEN turn = -20\n"                 // 1 of 2
            "IF forward_sonar > 60 AND bearing > 10 AND range > 100 THEN turn = 5\n");  // 2 of 3
        Interpreter in(rs);
        in.beginEpisode(1);
        const Decision d = in.decide(state(40, 30, 200), {});
        QCOMPARE(d.match, MatchKind::Partial);
        QCOMPARE(d.turnRule, 2);
        QCOMPARE(d.action.turn, 5.0);
        QCOMPARE(in.matched()[2], std::uint8_t(1));
        QCOMPARE(in.matched()[0], std::uint8_t(0));
    }

    void highestStrengthWinsPerAction() {
        const RuleSet rs = rules(
            "IF bearing > 0 THEN turn = 20 WITH turn(mu=0.5, var=0, strength=0.4)\n"
            "IF bearing > 0 THEN turn = -20 WITH turn(mu=0.5, var=0, strength=0.7)\n"
            "IF range > 0 THEN turn = 20 WITH turn(mu=0.5, var=0, strength=0.6)\n");
        Interpreter in(rs);
        in.beginEpisode(1);
        // turn=20 bids max(0.4, 0.6) = 0.6 < 0.7 for turn=-20.
        const Decision d = in.decide(state(100, 30), {});
        QCOMPARE(d.action.turn, -20.0);
        QCOMPARE(d.turnRule, 1);
        QCOMPARE(in.active()[0], std::uint8_t(0));
        QCOMPARE(in.active()[1], std::uint8_t(2));
    }

    void specificityOfConditions() {
        // bearing > 0 excludes half of bearing's range; forward_sonar < 60 excludes 3/4 of
        // sonar's 0..240: (0.5 + 0.75) / 12 attributes.
        const RuleSet rs = rules(
            "IF bearing > 0 AND forward_sonar < 60 THEN turn = 20\n"
            "IF bearing in [170, -170] THEN turn = 0\n"
            "IF range >= 0 THEN turn = 0\n");
        QCOMPARE(specificity(rs.rules[0]), (0.5 + 0.75) / double(kAttrCount));
        QCOMPARE(specificity(rs.rules[1]), (1 - 20.0 / 360) / double(kAttrCount));
        QCOMPARE(specificity(rs.rules[2]), 0.0);
    }

    void specificityBidLetsTheExceptionWin() {
        // Equal strengths: plain bidding ties; with specificity_bid the narrower rule wins.
        const RuleSet rs = rules(
            "IF bearing > 0 THEN turn = 20\n"
            "IF bearing > 0 AND forward_sonar < 60 THEN turn = -20\n");
        InterpreterOptions o;
        o.specificityBid = 4;
        int exception = 0, plain = 0;
        for (std::uint64_t seed = 0; seed < 50; ++seed) {
            Interpreter withBias(rs, o);
            withBias.beginEpisode(seed);
            exception += withBias.decide(state(30, 30), {}).action.turn == -20.0;
            Interpreter without(rs);
            without.beginEpisode(seed);
            plain += without.decide(state(30, 30), {}).action.turn == -20.0;
        }
        QCOMPARE(exception, 50);
        QVERIFY(plain > 5 && plain < 45);
        // Outside the exception's conditions the general rule still acts.
        Interpreter in(rs, o);
        in.beginEpisode(1);
        QCOMPARE(in.decide(state(100, 30), {}).action.turn, 20.0);
    }

    void everyRuleRecommendingTheWinnerIsActive() {
        const RuleSet rs = rules(
            "IF bearing > 0 THEN turn = 20 WITH turn(mu=0.5, var=0, strength=0.4)\n"
            "IF range > 0 THEN turn = 20 WITH turn(mu=0.5, var=0, strength=0.6)\n"
            "IF range > 0 THEN turn = 0 WITH turn(mu=0.5, var=0, strength=0.5)\n");
        Interpreter in(rs);
        in.beginEpisode(1);
        const Decision d = in.decide(state(100, 30), {});
        QCOMPARE(d.action.turn, 20.0);
        QCOMPARE(d.turnRule, 1);  // the strongest of the winners is reported as fired
        QCOMPARE(in.active()[0], std::uint8_t(2));
        QCOMPARE(in.active()[1], std::uint8_t(2));
        QCOMPARE(in.active()[2], std::uint8_t(0));
    }

    void tiesBreakRandomlyButReproducibly() {
        const RuleSet rs = rules(
            "IF bearing > 0 THEN turn = 20\n"
            "IF bearing > 0 THEN turn = -20\n");
        int left = 0;
        for (std::uint64_t seed = 0; seed < 400; ++seed) {
            Interpreter a(rs), b(rs);
            a.beginEpisode(seed);
            b.beginEpisode(seed);
            const double ta = a.decide(state(100, 30), {}).action.turn;
            QCOMPARE(b.decide(state(100, 30), {}).action.turn, ta);
            left += ta > 0;
        }
        QVERIFY2(left > 150 && left < 250, qPrintable(QString::number(left)));
    }

    void episodeTieBreakHoldsForAWholeEpisode() {
        // Two tied rules: per-step coins mix them within an episode; the episode order picks
        // one for every step of it, and different episodes still pick both.
        const RuleSet rs = rules(
            "IF bearing > 0 THEN turn = 20\n"
            "IF bearing > 0 THEN turn = -20\n");
        InterpreterOptions byEpisode;
        byEpisode.episodeTieBreak = true;
        int mixedSteps = 0, mixedEpisodes = 0, left = 0;
        for (std::uint64_t seed = 0; seed < 200; ++seed) {
            Interpreter step(rs), ep(rs, byEpisode);
            step.beginEpisode(seed);
            ep.beginEpisode(seed);
            std::set<double> seenStep, seenEp;
            for (int k = 0; k < 10; ++k) {
                seenStep.insert(step.decide(state(100, 30), {}).action.turn);
                seenEp.insert(ep.decide(state(100, 30), {}).action.turn);
            }
            mixedSteps += seenStep.size() > 1;
            mixedEpisodes += seenEp.size() > 1;
            left += *seenEp.begin() > 0;
            // Only the rule whose value was chosen is active.
            QCOMPARE(int(ep.active()[0] != 0) + int(ep.active()[1] != 0), 1);
        }
        QCOMPARE(mixedEpisodes, 0);
        QVERIFY(mixedSteps > 190);
        QVERIFY2(left > 70 && left < 130, qPrintable(QString::number(left)));
        // A stronger rule still wins whatever the order.
        RuleSet strong = rs;
        strong.rules[1].stats[1].strength = 0.6;
        for (std::uint64_t seed = 0; seed < 50; ++seed) {
            Interpreter ep(strong, byEpisode);
            ep.beginEpisode(seed);
            QCOMPARE(ep.decide(state(100, 30), {}).action.turn, -20.0);
        }
    }

    void sampledStrengthsTryTheUnprovenRuleByEpisode() {
        // A parent proven over 400 episodes and its new, tied variant: each episode draws
        // the strengths once, so one of them decides every step of it; the unproven variant
        // wins about half the episodes (its draw is wide, the parent's narrow).
        RuleSet rs = rules(
            "IF bearing > 0 THEN turn = 20 WITH turn(mu=0.5, var=0.04, strength=0.48)\n"
            "IF bearing > 0 THEN turn = -20 WITH turn(mu=0.5, var=0.04, strength=0.48)\n");
        rs.rules[0].fires = 400;
        InterpreterOptions o;
        o.sampleStrengths = 1;
        int variant = 0;
        for (std::uint64_t seed = 0; seed < 400; ++seed) {
            Interpreter in(rs, o), again(rs, o);
            in.beginEpisode(seed);
            again.beginEpisode(seed);
            std::set<double> seen;
            for (int k = 0; k < 10; ++k) seen.insert(in.decide(state(100, 30), {}).action.turn);
            QCOMPARE(int(seen.size()), 1);
            QCOMPARE(again.decide(state(100, 30), {}).action.turn, *seen.begin());
            variant += *seen.begin() < 0;
            QCOMPARE(int(in.active()[0] != 0) + int(in.active()[1] != 0), 1);
        }
        QVERIFY2(variant > 150 && variant < 250, qPrintable(QString::number(variant)));
        // Once the variant has a record of its own that is clearly worse, it is rarely tried.
        rs.rules[1].fires = 100;
        rs.rules[1].stats[1] = {0.3, 0.04, 0.28};
        variant = 0;
        for (std::uint64_t seed = 0; seed < 400; ++seed) {
            Interpreter in(rs, o);
            in.beginEpisode(seed);
            variant += in.decide(state(100, 30), {}).action.turn < 0;
        }
        QVERIFY2(variant < 5, qPrintable(QString::number(variant)));
        // Without sampling the strengths are used as they are.
        Interpreter greedy(rs);
        greedy.beginEpisode(1);
        QCOMPARE(greedy.decide(state(100, 30), {}).action.turn, 20.0);
    }

    void creditPriorAveragesANewRulesFirstPayoffs() {
        // prior p: after n active episodes the rate is max(alpha, 1/(p + n + 1)).
        RuleSet rs = rules("IF bearing > 0 THEN turn = 20\n");
        CreditOptions c;
        c.prior = 1;
        shareProfit(rs, {2}, 1.0, c);  // n = 0: rate 1/2
        QVERIFY(std::fabs(rs.rules[0].stats[1].mu - 0.75) < 1e-12);
        rs.rules[0].fires = 1;
        shareProfit(rs, {2}, 0.0, c);  // n = 1: rate 1/3
        QVERIFY(std::fabs(rs.rules[0].stats[1].mu - 0.5) < 1e-12);
        // Old rules learn at alpha again; without a prior, alpha from the start.
        rs.rules[0].fires = 1000;
        shareProfit(rs, {2}, 1.0, c);
        QVERIFY(std::fabs(rs.rules[0].stats[1].mu - (0.99 * 0.5 + 0.01)) < 1e-12);
        RuleSet fresh = rules("IF bearing > 0 THEN turn = 20\n");
        shareProfit(fresh, {2}, 1.0, {});
        QVERIFY(std::fabs(fresh.rules[0].stats[1].mu - 0.505) < 1e-12);
    }

    void rouletteFollowsBidPower() {
        const RuleSet rs = rules(
            "IF bearing > 0 THEN turn = 20 WITH turn(mu=0.5, var=0, strength=0.9)\n"
            "IF bearing > 0 THEN turn = -20 WITH turn(mu=0.5, var=0, strength=0.3)\n");
        InterpreterOptions o;
        o.rouletteBias = 1;
        int strong = 0;
        for (std::uint64_t seed = 0; seed < 1000; ++seed) {
            Interpreter in(rs, o);
            in.beginEpisode(seed);
            strong += in.decide(state(100, 30), {}).action.turn > 0;
        }
        QVERIFY2(strong > 700 && strong < 800,
                 qPrintable(QString::number(strong)));  // 0.75 expected
    }

    void profitSharingNumbers() {
        // The guide's figures: mu 0.573 and sigma 0.201 give strength 0.553 with beta 0.1.
        ActionStats s{0.573, 0.201 * 0.201, 0};
        updateStats(s, 0.573, 0.0, 0.1);
        QVERIFY(std::fabs(s.strength - 0.553) < 5e-4);
        // One update with alpha 0.01 and payoff 1 from a fresh rule.
        ActionStats f;
        updateStats(f, 1.0, 0.01, 0.1);
        QVERIFY(std::fabs(f.mu - 0.505) < 1e-12);
        QVERIFY(std::fabs(f.var - 0.01 * 0.25) < 1e-12);
        QVERIFY(std::fabs(f.strength - (0.505 - 0.1 * 0.05)) < 1e-12);
    }

    void shareProfitTouchesOnlyActiveActions() {
        RuleSet rs = rules(
            "IF bearing > 0 THEN speed = 5 AND turn = 20\n"
            "IF bearing > 0 THEN turn = -20\n");
        shareProfit(rs, {2, 0}, 1.0, {});
        QCOMPARE(rs.rules[0].stats[0].mu, 0.5);  // speed untouched
        QVERIFY(rs.rules[0].stats[1].mu > 0.5);  // turn learned
        QCOMPARE(rs.rules[1].stats[1].mu, 0.5);
        CreditOptions frozen;
        frozen.learn = false;
        const RuleSet before = rs;
        shareProfit(rs, {3, 3}, 0.0, frozen);
        QVERIFY(rs == before);
    }

    void defaultRulesDecideOnlyWhereNoOtherRuleMatches() {
        // SAMUEL-97's Fixed 3: the stronger default rule loses to any matching ordinary rule,
        // decides where none matches, and goes before partial matches.
        const RuleSet rs = rules(
            "DEFAULT IF true THEN speed = 5 AND turn = 0 WITH speed(mu=0.9, var=0, strength=0.9) "
            "turn(mu=0.9, var=0, strength=0.9)\n"
            "IF forward_sonar < 30 AND bearing > 10 THEN turn = 20 "
            "WITH turn(mu=0.1, var=0, strength=0.1)\n");
        QCOMPARE(rs.rules[0].fixed, Fixed::Default);
        Interpreter in(rs);
        in.beginEpisode(1);
        Decision d = in.decide(state(20, 30), {});
        QCOMPARE(d.turnRule, 1);
        QCOMPARE(d.action.turn, 20.0);
        QCOMPARE(d.speedRule, -1);  // the default rule is ignored, even for speed
        QCOMPARE(in.matched()[0], std::uint8_t(0));
        d = in.decide(state(100, 30), d.action);
        QCOMPARE(d.match, MatchKind::Full);
        QCOMPARE(d.turnRule, 0);
        QCOMPARE(d.action.speed, 5.0);
        QCOMPARE(in.active()[0], std::uint8_t(3));
        // A default rule with conditions that do not hold leaves the partial match to all.
        const RuleSet conditional = rules(
            "DEFAULT IF range < 50 THEN turn = -5\n"
            "IF forward_sonar < 30 AND bearing > 10 THEN turn = 20\n");
        Interpreter pin(conditional);
        pin.beginEpisode(1);
        d = pin.decide(state(100, 30, 200), {});
        QCOMPARE(d.match, MatchKind::Partial);
        QCOMPARE(d.turnRule, 1);
    }

    void frozenRulesKeepTheirStrength() {
        RuleSet rs = rules(
            "FROZEN IF bearing > 0 THEN turn = 20\n"
            "FIXED IF bearing > 0 THEN turn = -20\n");
        shareProfit(rs, {2, 2}, 1.0, {});
        QCOMPARE(rs.rules[0].stats[1].mu, 0.5);  // Fixed 2: strength never updated
        QVERIFY(rs.rules[1].stats[1].mu > 0.5);  // Fixed 1: learned as usual
    }
};

QTEST_APPLESS_MAIN(TestInterpreter)
#include "test_interpreter.moc"
