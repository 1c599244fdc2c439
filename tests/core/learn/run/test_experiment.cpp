// Experiment files: defaults, the shipped paper experiment, errors that name the key.
#include <QtTest>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/learn/ga/population.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"

using namespace samuel::core;

namespace {
ConfigErrors parse(const char* text, Experiment* out = nullptr) {
    ConfigErrors e;
    Experiment x = experimentFromJson(nlohmann::json::parse(text), resourcePath("experiments"), e);
    if (out) *out = x;
    return e;
}
}  // namespace

class TestExperiment : public QObject {
    Q_OBJECT
private slots:
    void omittedKeysTakeDefaults() {
        Experiment e;
        QVERIFY(parse("{}", &e).empty());
        QCOMPARE(e.ga.populationSize, 50);
        QCOMPARE(e.ga.trialsPerEvaluation, 20);
        QCOMPARE(e.ga.generations, 50);
        QCOMPARE(e.ga.credit.alpha, 0.01);
        QCOMPARE(e.ga.credit.beta, 0.1);
        QCOMPARE(e.ga.elitism, 0);
        QCOMPARE(e.protocol.every, 5);
        QCOMPARE(e.task.maxSteps, 80);
    }

    void paperExperimentLoads() {
        const Experiment e = loadExperiment(resourcePath("experiments/paper.experiment.json"));
        QCOMPARE(e.ga.populationSize, 50);
        QCOMPARE(e.ga.trialsPerEvaluation, 20);
        QCOMPARE(e.ga.generations, 50);
        QVERIFY(e.seedFiles.size() >= 5);
        // The resolved form reads back to the same experiment.
        ConfigErrors errors;
        const Experiment back = experimentFromJson(experimentToJson(e), ".", errors);
        QVERIFY(errors.empty());
        QCOMPARE(experimentToJson(back), experimentToJson(e));
    }

    void seedWeightsShareTheVariants() {
        // Equal shares are the round-robin of before: 45 variants over 5 seeds, 9 each.
        QCOMPARE(variantsPerSeed(5, 50), (std::vector<int>{9, 9, 9, 9, 9}));
        QCOMPARE(variantsPerSeed(3, 10), (std::vector<int>{3, 2, 2}));
        QCOMPARE(variantsPerSeed(5, 50, {3, 1, 1, 0, 0}), (std::vector<int>{27, 9, 9, 0, 0}));
        QCOMPARE(variantsPerSeed(2, 2, {1, 1}), (std::vector<int>{0, 0}));
        QCOMPARE(variantsPerSeed(2, 10, {1}), (std::vector<int>{4, 4}));  // wrong count: equal
        Experiment e;
        QVERIFY(parse(R"({"seeds": ["../seeds/dodge-and-seek.rules", "../seeds/wanderer.rules"],
                          "seed_weights": [4, 1]})",
                      &e)
                    .empty());
        QCOMPARE(e.seedWeights, (std::vector<double>{4, 1}));
        QCOMPARE(experimentToJson(e)["seed_weights"].size(), std::size_t(2));
        const std::string wrong =
            parse(R"({"seeds": ["../seeds/wanderer.rules"], "seed_weights": [1, 2]})").join("x");
        QVERIFY2(wrong.find("2 weights for 1 seeds") != std::string::npos, wrong.c_str());
        QVERIFY(parse(R"({"seeds": ["../seeds/wanderer.rules"], "seed_weights": [0]})")
                    .join("x")
                    .find("at least one weight") != std::string::npos);
        QVERIFY(parse(R"({"seed_weights": [-1]})").join("x").find("each value must be in") !=
                std::string::npos);
        QVERIFY(!experimentToJson(Experiment{}).contains("seed_weights"));
    }

    void unknownKeysAreNamed() {
        const ConfigErrors e = parse(R"({"ga": {"populaton_size": 10}, "colour": 1})");
        QCOMPARE(e.messages.size(), std::size_t(2));
        const std::string all = e.join("x.json");
        QVERIFY(all.find("'ga.populaton_size'") != std::string::npos);
        QVERIFY(all.find("'colour'") != std::string::npos);
    }

    void badValuesAreNamed() {
        const ConfigErrors e = parse(
            R"({"ga": {"population_size": 1, "selection": "tournament", "alpha": "fast",
                       "specificity_bid": -1, "specialize_all_attributes": 3},
                "task": {"goal_x_in": 5000, "obstacles": {"quarter_overlap": 0.9}},
                "protocol": {"every": 0}})");
        const std::string all = e.join("");
        for (const char* key :
             {"ga.population_size", "ga.selection", "ga.alpha", "ga.specificity_bid",
              "ga.specialize_all_attributes", "task.goal_x_in", "task.obstacles.quarter_overlap",
              "protocol.every"})
            QVERIFY2(all.find(key) != std::string::npos, key);
    }

    void missingSeedFileIsNamed() {
        const ConfigErrors e = parse(R"({"seeds": ["nowhere.rules"]})");
        QVERIFY(e.join("").find("nowhere.rules") != std::string::npos);
    }

    void badProfileIsNamed() {
        const ConfigErrors e = parse(R"({"training_profile": {"sonar": {"dropout": 2}}})");
        QVERIFY2(e.join("").find("training_profile.key 'sonar.dropout'") != std::string::npos,
                 e.join("").c_str());
    }

    void invalidJsonSaysWhere() {
        const std::string path = QDir::temp().filePath("bad.experiment.json").toStdString();
        std::ofstream(path) << "{\n  \"ga\": {\n    \"generations\": 5,\n  }\n}\n";
        try {
            loadExperiment(path);
            QFAIL("expected an error");
        } catch (const std::exception& ex) {
            QVERIFY2(std::string(ex.what()).find(path + ":4:") != std::string::npos, ex.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestExperiment)
#include "test_experiment.moc"
