// Profiles: the shipped ones load; unknown keys and bad values are errors naming the key.
#include <QtTest>

#include <algorithm>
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

    void rangesReadAndRoundTrip() {
        ConfigErrors e;
        const Profile p = profileFromJson(nlohmann::json::parse(R"({
            "sonar": {"model": ["ray", "beam"], "beam_rays": [3, 7], "noise_sd_in": [0.5, 2]},
            "link": {"delay_s": [0, 0.5]},
            "comments": {"link.delay_s": "the radio link round trip"}})"),
                                          e);
        QVERIFY2(e.empty(), e.join("").c_str());
        QCOMPARE(p.ranges.size(), std::size_t(4));
        QVERIFY(p.ranged());
        QCOMPARE(p.sonar.noiseSd, 0.5);  // the fields hold the low ends
        QCOMPARE(QString::fromStdString(p.sonar.model), QString("ray"));
        QCOMPARE(QString::fromStdString(p.comments.at("link.delay_s")),
                 QString("the radio link round trip"));
        const nlohmann::json j = profileToJson(p);
        QCOMPARE(j["sonar"]["beam_rays"], nlohmann::json::parse("[3, 7]"));
        QCOMPARE(j["link"]["delay_s"], nlohmann::json::parse("[0.0, 0.5]"));
        QCOMPARE(j["sonar"]["model"], nlohmann::json::parse(R"(["ray", "beam"])"));
        const Profile back = profileFromJson(nlohmann::json::parse(j.dump()), e);
        QVERIFY2(e.empty(), e.join("").c_str());
        QVERIFY(back.ranges == p.ranges);
        QCOMPARE(profileToJson(back), j);
    }

    void drawsStayInTheirRangesAndFollowTheSeed() {
        ConfigErrors e;
        const Profile p = profileFromJson(nlohmann::json::parse(R"({
            "sonar": {"model": ["ray", "beam"], "beam_rays": [3, 7], "noise_sd_in": [0.5, 2]},
            "drive": {"slip_max": [0.01, 0.2]}})"),
                                          e);
        QVERIFY(e.empty());
        int beams = 0;
        for (std::uint64_t seed = 0; seed < 200; ++seed) {
            const Profile d = drawProfile(p, seed);
            QVERIFY(!d.ranged());
            QVERIFY(d.sonar.noiseSd >= 0.5 && d.sonar.noiseSd <= 2);
            QVERIFY(d.slipMax >= 0.01 && d.slipMax <= 0.2);
            QVERIFY(d.sonar.beamRays >= 3 && d.sonar.beamRays <= 7);
            beams += d.sonar.model == "beam";
            QCOMPARE(profileToJson(drawProfile(p, seed)), profileToJson(d));
        }
        QVERIFY(beams > 60 && beams < 140);
        QVERIFY(profileToJson(drawProfile(p, 1)) != profileToJson(drawProfile(p, 2)));
        const Profile real = loadProfile("reality");  // a fixed profile is returned as is
        QCOMPARE(profileToJson(drawProfile(real, 9)), profileToJson(real));
    }

    void badRangesNameTheKey() {
        const std::pair<const char*, const char*> cases[] = {
            {R"({"sonar": {"noise_sd_in": [2, 1]}})", "'sonar.noise_sd_in': an interval's lo"},
            {R"({"ir": {"dropout": [0, 1.5]}})", "'ir.dropout': an interval must lie in [0, 1]"},
            {R"({"link": {"loss": [0, 0.1, 0.2]}})", "'link.loss': an interval must be [lo, hi]"},
            {R"({"link": {"loss": ["a", "b"]}})", "'link.loss': an interval must be [lo, hi]"},
            {R"({"sonar": {"beam_rays": [2.5, 4]}})", "'sonar.beam_rays': an interval must be"},
            {R"({"name": ["a", "b"]})", "'name': an interval [lo, hi] is allowed only"},
            {R"({"sonar": {"model": ["ray", "laser"]}})", "'sonar.model': each choice must be"},
            {R"({"sonar": {"model": []}})", "'sonar.model': a list of choices must not be empty"},
            {R"({"link": {"delay_s": [0, 0.9], "jitter_s": [0, 0.1]}})",
             "'link.delay_s': delay plus jitter"},
            {R"({"ir": {"reflectance_min": [0.5, 1.2], "reflectance_max": [1, 2]}})",
             "'ir.reflectance_min': must not exceed"},
            {R"({"comments": {"sonar.nose": "x"}})", "'comments.sonar.nose': names no key"},
            {R"({"sonar": {"nois_sd_in": [0, 1]}})", "unknown key 'sonar.nois_sd_in'"},
            {R"({"drive": [0, 1]})", "'drive': expected an object"},
        };
        for (const auto& [text, want] : cases) {
            ConfigErrors e;
            profileFromJson(nlohmann::json::parse(text), e);
            QVERIFY2(e.messages.size() == 1, (text + (" -> " + e.join(""))).c_str());
            QVERIFY2(e.messages[0].find(want) != std::string::npos, e.messages[0].c_str());
        }
    }

    void generalIsTheEnvelopeOfReality() {
        // Every key where reality differs from paper is ranged in general, around reality's value.
        const Profile paper = loadProfile("paper"), real = loadProfile("reality");
        const Profile general = loadProfile("general");
        QVERIFY(general.ranged());
        const nlohmann::json pj = profileToJson(paper), rj = profileToJson(real);
        const nlohmann::json gj = profileToJson(general);
        const nlohmann::json diff = nlohmann::json::diff(pj, rj);
        int checked = 0;
        for (const auto& d : diff) {
            const std::string path = d["path"];
            if (path == "/name" || path == "/physics/substep_s" || path == "/drive/mass_kg")
                continue;
            const auto ptr = nlohmann::json::json_pointer(path);
            const nlohmann::json& g = gj[ptr];
            const nlohmann::json& r = rj[ptr];
            if (path.ends_with("beam_rays")) continue;  // the model's sampling, not a fact
            if (r.is_string()) {
                QVERIFY2(g == r || std::find(g.begin(), g.end(), r) != g.end(), path.c_str());
            } else {
                QVERIFY2(g.is_array(), path.c_str());
                QVERIFY2(g[0].get<double>() <= r.get<double>(), path.c_str());
                QVERIFY2(g[1].get<double>() >= r.get<double>(), path.c_str());
            }
            std::string key = path.substr(1);
            std::replace(key.begin(), key.end(), '/', '.');
            QVERIFY2(general.comments.count(key), key.c_str());
            ++checked;
        }
        QVERIFY(checked >= 15);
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
