// The reference learner's policy: the forward pass against values worked out by hand, input
// scaling, the file format's round trip, and malformed files rejected with a message that
// names the problem.
#include <QtTest>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/learn/ga/learner.h"
#include "core/reference/mlp_policy.h"
#include "core/resources.h"

using namespace samuel::core;

namespace {

// A 12-2-2 network that reads only the first two inputs.
MlpPolicy handPolicy() {
    MlpPolicy p = MlpPolicy::zeros(PolicyInputs::Virtual, 2);
    const int n = 12;
    p.weights[0] = 0.5;      // W1[0][0]
    p.weights[n + 1] = -1;   // W1[1][1]
    p.weights[2 * n] = 0.1;  // b1[0]
    const std::size_t w2 = 2 * n + 2;
    p.weights[w2 + 0] = 1;     // W2[0][0]
    p.weights[w2 + 3] = 2;     // W2[1][1]
    p.weights[w2 + 5] = -0.5;  // b2[1]
    return p;
}

void expectError(const nlohmann::json& j, const char* fragment) {
    try {
        policyFromJson(j);
        QFAIL(qPrintable(QString("accepted a policy that should fail with: ") + fragment));
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        if (msg.find(fragment) == std::string::npos)
            QFAIL(qPrintable(QString::fromStdString("message '" + msg + "' lacks '") + fragment +
                             "'"));
    }
}

}  // namespace

class TestMlpPolicy : public QObject {
    Q_OBJECT
private slots:
    void shapes() {
        QCOMPARE(policyInputCount(PolicyInputs::Virtual), 12);
        QCOMPARE(policyInputCount(PolicyInputs::Ring), 34);
        QCOMPARE(MlpPolicy::parameterCount(PolicyInputs::Virtual, 16),
                 std::size_t(16 * 12 + 16 + 2 * 16 + 2));
    }

    void forwardPassByHand() {
        PolicyController c(handPolicy());
        std::vector<double> x(12, 0.0);
        x[0] = 0.4;
        x[1] = 0.3;
        // h = tanh(0.5·0.4 + 0.1), tanh(−0.3); out = tanh(h0), tanh(2·h1 − 0.5);
        // speed = −1 + (out0 + 1)/2 · 6, turn = −40 + (out1 + 1)/2 · 80.
        const Action a = c.evaluate(x);
        QVERIFY(std::abs(a.speed - 2.8500274794884035) < 1e-12);
        QVERIFY(std::abs(a.turn - -31.766823906112606) < 1e-12);
        // All-zero weights: the middle of both action ranges.
        PolicyController z(MlpPolicy::zeros(PolicyInputs::Ring, 3));
        const Action m = z.evaluate(std::vector<double>(34, 0.7));
        QCOMPARE(m.speed, 2.0);
        QCOMPARE(m.turn, 0.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, c.evaluate(std::vector<double>(5, 0.0)));
    }

    void inputsAreScaledByTheirRanges() {
        SensorState s{};
        const AttributeTable& t = defaultAttributes();
        for (std::size_t a = 0; a < kAttrCount; ++a) s[a] = t.attrs[a].min;
        RawSensors raw;
        raw.sonar.fill(240);
        raw.ir.fill(0);
        for (double v : policyInput(PolicyInputs::Virtual, s, raw)) QCOMPARE(v, -1.0);
        s[std::size_t(Attr::Bearing)] = 90;  // a quarter turn left: halfway up its range
        s[std::size_t(Attr::Range)] = 240;
        const auto ring = policyInput(PolicyInputs::Ring, s, raw);
        QCOMPARE(ring.size(), std::size_t(34));
        QCOMPARE(ring[0], 1.0);    // sonar at its maximum
        QCOMPARE(ring[16], -1.0);  // IR at zero
        QCOMPARE(ring[32], 0.0);   // range 240 of 0..480
        QCOMPARE(ring[33], 0.5);   // bearing 90 of -180..180
        // decide() sees the same inputs as policyInput.
        PolicyController c(handPolicy());
        c.observe(raw);
        const Decision d = c.decide(s, {});
        QCOMPARE(d.action, c.evaluate(policyInput(PolicyInputs::Virtual, s, raw)));
    }

    void roundTrip() {
        MlpPolicy p = MlpPolicy::zeros(PolicyInputs::Ring, 5);
        for (std::size_t i = 0; i < p.weights.size(); ++i) p.weights[i] = std::sin(1.7 * i) / 3;
        p.name = "wiggle";
        p.trainedJson = R"({"generation":7})";
        const std::string text = policyToJson(p).dump(1);
        const MlpPolicy q = policyFromJson(nlohmann::json::parse(text));
        QCOMPARE(q.weights, p.weights);  // exact: JSON keeps every bit of a double
        QCOMPARE(q.name, p.name);
        QCOMPARE(q.inputs, p.inputs);
        QCOMPARE(q.hidden, p.hidden);
        QCOMPARE(nlohmann::json::parse(q.trainedJson)["generation"].get<int>(), 7);
        const nlohmann::json j = policyToJson(p);
        QCOMPARE(j["layers"][0]["weights"].size(), std::size_t(5));
        QCOMPARE(j["layers"][0]["weights"][0].size(), std::size_t(34));
        QCOMPARE(j["layers"][1]["bias"].size(), std::size_t(2));
    }

    void shippedPoliciesStillDrive() {
        // A change of the network's inputs or scaling would silently spoil the trained policies
        // in resources/policies; on 100 test trials they must still drive as measured
        // (92-93 % and 97 % on 1000, docs/results.md).
        const Experiment e;
        for (auto [file, floor] : {std::pair{"policies/reference-virtual.policy.json", 0.85},
                                   std::pair{"policies/reference-ring.policy.json", 0.92}}) {
            const MlpPolicy p = loadPolicy(resourcePath(file));
            const TrialSummary s =
                testControllerOnTrials(e, Stream::FreshTest, 100, 2, nullptr,
                                       [&] { return std::make_unique<PolicyController>(p); });
            QVERIFY2(s.successRate() >= floor,
                     qPrintable(QString("%1: %2 of 100").arg(file).arg(s.successes)));
        }
    }

    void malformedFilesAreRejected() {
        const nlohmann::json good = policyToJson(handPolicy());
        expectError(nlohmann::json::array(), "expected a JSON object");
        nlohmann::json j = good;
        j["format"] = "samuel-rules";
        expectError(j, "format: expected \"samuel-policy\"");
        j = good;
        j["version"] = 2;
        expectError(j, "version: expected 1");
        j = good;
        j["inputs"] = "camera";
        expectError(j, "inputs 'camera'");
        j = good;
        j["hidden"] = 3;  // the layers hold 2
        expectError(j, "layers[0].weights: expected 3 rows of 12 numbers");
        j = good;
        j["layers"][0]["weights"][1].erase(4);
        expectError(j, "layers[0].weights[1]: expected an array of 12 numbers");
        j = good;
        j["layers"][1]["bias"][1] = "big";
        expectError(j, "layers[1].bias[1]: expected a number");
        j = good;
        j["layers"].erase(1);
        expectError(j, "layers: expected two layers");
        j = good;
        j["activation"] = "relu";
        expectError(j, "activation");
        // A file: the message names it.
        const QString path = QDir::temp().filePath("samuel-bad.policy.json");
        std::ofstream(path.toStdString()) << R"({"format": "samuel-policy", "version": 1})";
        try {
            loadPolicy(path.toStdString());
            QFAIL("loaded a policy without layers");
        } catch (const std::runtime_error& e) {
            QVERIFY(std::string(e.what()).find("samuel-bad.policy.json: inputs") !=
                    std::string::npos);
        }
        QFile::remove(path);
    }
};

QTEST_APPLESS_MAIN(TestMlpPolicy)
#include "test_mlp_policy.moc"
