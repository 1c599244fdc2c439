// Polish on many valid rule sets (issue #37): generated from the rule grammar with one- and
// two-sided, open and closed intervals on every attribute, the shipped seeds, and a 99-rule set
// that once crashed it. Every candidate the genes write is a rule set; polish never crashes,
// always returns a rule set that parses, and never one that loses to its input on the final
// trials.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/learn/polish/polish.h"
#include "core/learn/polish/polish_genes.h"
#include "core/random.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "tests/support/random_rules.h"

using namespace samuel::core;

namespace {

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Rule sets whose conditions are each the densest kind to break: half-open intervals one step
// wide (`in [a, a + step)`), bounds at the range's ends (`< min + step`, `> max - step`), and
// wrapping bearing intervals, on every attribute.
std::string edgeRuleSet(Rng& rng) {
    const AttributeTable& t = defaultAttributes();
    std::string out = "ruleset \"edges\"\n";
    const int rules = rng.between(1, 20);
    for (int r = 0; r < rules; ++r) {
        out += "IF ";
        bool first = true;
        for (std::size_t a = 0; a < kAttrCount; ++a) {
            if (!rng.chance(0.4)) continue;
            const AttributeInfo& info = t.attrs[a];
            const int g = AttributeTable::gridCount(info);
            const int k = rng.between(0, g - 2);
            const std::string lo = formatNumber(AttributeTable::gridValue(info, k));
            const std::string hi = formatNumber(AttributeTable::gridValue(info, k + 1));
            const std::string name(info.name);
            std::string c;
            switch (rng.between(0, 4)) {
                case 0:
                    c = name + " in [" + lo + ", " + hi + ")";
                    break;
                case 1:
                    c = name + " in (" + lo + ", " + hi + "]";
                    break;
                case 2:
                    c = name + " < " + formatNumber(AttributeTable::gridValue(info, 1));
                    break;
                case 3:
                    c = name + " > " + formatNumber(AttributeTable::gridValue(info, g - 2));
                    break;
                default:
                    c = info.cyclic ? name + " in [" + hi + ", " + lo + ")" : name + " >= " + lo;
            }
            out += (first ? "" : " AND ") + c;
            first = false;
        }
        if (first) out += "TRUE";
        out += " THEN turn = " + formatNumber(5.0 * rng.between(-8, 8)) + "\n";
    }
    return out;
}

std::vector<std::string> cases() {
    std::vector<std::string> texts;
    Rng rng(37);
    for (int i = 0; i < 150; ++i)
        texts.push_back(printRuleSet(samuel::testing::randomRuleSet(rng)));
    for (int i = 0; i < 150; ++i) texts.push_back(edgeRuleSet(rng));
    for (const auto& f : std::filesystem::directory_iterator(resourcePath("seeds")))
        texts.push_back(readFile(f.path()));
    texts.push_back(
        readFile(std::filesystem::path(SAMUEL_TEST_DATA) / "polish/polish-crash-99-rules.rules"));
    return texts;
}

PolishSettings tinyBudget(long long episodes, std::uint64_t seed) {
    PolishSettings s;
    s.episodes = episodes;
    s.population = 5;
    s.trialsPerCandidate = 2;
    s.checkpoints = 2;  // the validation's best: the path that crashed
    s.validationTrials = 3;
    s.finalTrials = 12;
    s.seed = seed;
    s.sigma0 = 4;  // large moves: bounds cross and meet often
    return s;
}

}  // namespace

class TestPolishProperty : public QObject {
    Q_OBJECT
private slots:
    void everyCandidateIsARuleSet() {
        Rng rng(11);
        int repairedTexts = 0, total = 0;
        for (const std::string& text : cases()) {
            QVERIFY2(parseRuleSet(text).ok(), text.c_str());
            for (GeneLinking l : {GeneLinking::Equal, GeneLinking::Mirror, GeneLinking::None}) {
                const NumberGenes g(text, l);
                // The start writes the input back (a number out of range as the parser
                // clamps it: straight-shot's speed = -10 is -1).
                QVERIFY(parseRuleSet(g.textOf(g.start())).ruleSet == parseRuleSet(text).ruleSet);
                for (int k = 0; k < 20; ++k) {
                    std::vector<double> x = g.start();
                    const double spread = k < 10 ? 1.5 : 40;  // near moves, then wild ones
                    for (double& v : x) v += rng.uniform(-spread, spread);
                    int repaired = 0;
                    const std::string moved = g.textOf(x, &repaired);
                    const ParseResult p = parseRuleSet(moved);
                    if (!p.ok()) QFAIL((moved + "\n" + p.diagnostics.front().message).c_str());
                    repairedTexts += repaired > 0;
                    ++total;
                }
            }
        }
        // The repair is exercised, not only present.
        QVERIFY2(repairedTexts > total / 20, qPrintable(QString::number(repairedTexts)));
    }
    void aCollapsedIntervalStepsApart() {
        const NumberGenes g("IF bearing in [-110, -70) AND time < 8 THEN turn = 40\n",
                            GeneLinking::Equal);  // genes: bearing -110, -70, time 8, turn 40
        int repaired = 0;
        QCOMPARE(g.textOf({-9, -9, 0, 8}, &repaired),
                 std::string("IF bearing in [-90, -80) AND time < 4 THEN turn = 40\n"));
        QCOMPARE(repaired, 2);
        const NumberGenes w("IF bearing in [170, -170) THEN turn = 0\n", GeneLinking::Equal);
        // A wrapping interval whose bounds meet stays wrapping: all but one step of the circle.
        QCOMPARE(w.textOf({-3, -3, 0}), std::string("IF bearing in [-20, -30) THEN turn = 0\n"));
        const NumberGenes top("IF forward_ir in (23, 24] THEN speed = 1\n", GeneLinking::Equal);
        QCOMPARE(top.textOf({24, 24, 1}),
                 std::string("IF forward_ir in (23, 24] THEN speed = 1\n"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)g.textOf({}));
    }
    void polishNeverCrashesNorLoses() {
        const Experiment e;
        const std::vector<std::string> all = cases();
        std::vector<std::string> some;  // every shipped seed and the 99 rules, a few generated
        for (std::size_t i = 0; i < all.size(); ++i)
            if (i % 37 == 0 || i >= 300) some.push_back(all[i]);
        int k = 0;
        for (const std::string& text : some) {
            // Budgets with and without the validation checkpoints, and none at all.
            for (long long episodes : {0LL, 30LL, 60LL}) {
                PolishSettings s = tinyBudget(episodes, std::uint64_t(++k));
                s.linking = k % 3 == 0 ? GeneLinking::Mirror : GeneLinking::Equal;
                const PolishResult r = polishRuleText(text, e, s, 2);
                QVERIFY(parseRuleSet(r.text).ok());
                QVERIFY(parseRuleSet(r.searched).ok());
                if (r.improved)
                    QVERIFY(r.searchedFresh.successes > r.inputFresh.successes);
                else
                    QCOMPARE(r.text, text);
            }
        }
    }
    void progressSaysWhatItMeasures() {
        const std::string text = readFile(std::filesystem::path(SAMUEL_TEST_DATA) /
                                          "polish/polish-crash-99-rules.rules");
        std::vector<PolishProgress> seen;
        const PolishResult r = polishRuleText(text, Experiment{}, tinyBudget(60, 3), 2, nullptr,
                                              [&](const PolishProgress& p) { seen.push_back(p); });
        QVERIFY(!seen.empty());
        for (const PolishProgress& p : seen) {
            QCOMPARE(p.invalid, 0);
            QVERIFY(p.best >= 0 && p.best <= 1);
            QCOMPARE(p.trials, 2);
            const std::string line = describe(p);
            QVERIFY2(line.find("success on its 2 training trials") != std::string::npos &&
                         line.find(" repaired, 0 invalid") != std::string::npos,
                     line.c_str());
        }
        QVERIFY(parseRuleSet(r.text).ok());
    }
};

QTEST_APPLESS_MAIN(TestPolishProperty)
#include "test_polish_property.moc"
