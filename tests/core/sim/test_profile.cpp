// Profiles: the shipped ones load; unknown keys and bad values are errors naming the key.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/sim/profile.h"

using namespace samuel::core;

class TestProfile : public QObject {
    Q_OBJECT
private slots:
    void shippedProfilesLoad() {
        const Profile paper = loadProfile("paper");
        QCOMPARE(QString::fromStdString(paper.sonar.model), QString("ray"));
        QVERIFY(paper.deterministic());
        const Profile real = loadProfile("reality");
        QCOMPARE(QString::fromStdString(real.sonar.model), QString("beam"));
        QVERIFY(real.sonar.specularCutoff < 90);
        QVERIFY(real.sonar.dropout > 0 && real.sonar.noiseSd > 0);
        QVERIFY(real.ir.reflectanceMin < real.ir.reflectanceMax);
        QVERIFY(real.tactileForceThreshold > 0);
        QVERIFY(real.slipMax > 0 && real.odometryDriftSd > 0);
        QVERIFY(real.delay > 0 && real.delayJitter > 0);
        QVERIFY(!real.deterministic());
    }

    void roundTripsThroughJson() {
        const Profile real = loadProfile("reality");
        ConfigErrors e;
        const Profile back = profileFromJson(profileToJson(real), e);
        QVERIFY(e.empty());
        QCOMPARE(profileToJson(back), profileToJson(real));
    }

    void unknownKeyIsNamed() {
        ConfigErrors e;
        profileFromJson(nlohmann::json::parse(R"({"sonar": {"modle": "ray"}})"), e);
        QCOMPARE(e.messages.size(), std::size_t(1));
        QVERIFY2(e.messages[0].find("'sonar.modle'") != std::string::npos, e.messages[0].c_str());
    }

    void outOfRangeValueIsNamed() {
        ConfigErrors e;
        profileFromJson(
            nlohmann::json::parse(R"({"link": {"delay_s": 5}, "ir": {"dropout": "x"}})"), e);
        QCOMPARE(e.messages.size(), std::size_t(2));
        QVERIFY(e.join("f").find("link.delay_s") != std::string::npos);
        QVERIFY(e.join("f").find("ir.dropout") != std::string::npos);
    }

    void badChoiceListsTheChoices() {
        ConfigErrors e;
        profileFromJson(nlohmann::json::parse(R"({"sonar": {"model": "laser"}})"), e);
        QVERIFY(e.join("").find("'ray', 'beam'") != std::string::npos);
    }

    void missingProfileNamesTheFile() {
        try {
            loadProfile("no-such-profile");
            QFAIL("expected an error");
        } catch (const std::exception& ex) {
            QVERIFY(std::string(ex.what()).find("no-such-profile") != std::string::npos);
        }
    }
};

QTEST_APPLESS_MAIN(TestProfile)
#include "test_profile.moc"
