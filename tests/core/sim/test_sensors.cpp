// Sensor readings against hand-computed distances, virtual-sensor grouping, tactile contact.
#include <QtTest>

#include <cmath>
#include <limits>

#include "core/random.h"
#include "core/sim/episode.h"
#include "core/sim/layout.h"
#include "core/sim/profile.h"
#include "core/sim/sensors.h"
#include "core/sim/units.h"
#include "core/sim/world.h"

using namespace samuel::core;

class TestSensors : public QObject {
    Q_OBJECT
private slots:
    // A box straight along each of the 16 bearings reads (distance to its near face) - radius.
    void rayReadingInEachDirection() {
        const Task task;
        Profile profile;  // paper: ray model
        const Pose pose{180, 144, units::degToRad(10)};
        for (int k = 0; k < kRangeSensors; ++k) {
            const double a = pose.theta + units::degToRad(22.5 * k);
            const double centreDist = 40 + 3 * k;  // box centre distance along the ray
            // Place an 8-inch box so the ray hits the middle of a face.
            const double half = 4;
            Layout l;
            l.boxes.push_back(
                {pose.x + centreDist * std::cos(a), pose.y + centreDist * std::sin(a), 2 * half});
            SensorArray s(task, l, profile, nullptr);
            RawSensors raw;
            s.read(pose, raw);
            // Hand computation: the ray enters the box where it has crossed both slabs,
            // at D - h/|cos| for the x slab and D - h/|sin| for the y slab.
            const double c = std::fabs(std::cos(a)), sn = std::fabs(std::sin(a));
            const double entry = std::max(c > 1e-9 ? centreDist - half / c : -1e9,
                                          sn > 1e-9 ? centreDist - half / sn : -1e9);
            const double want = entry - task.robotRadius;
            QVERIFY2(std::fabs(raw.sonar[k] - std::max(want, kSonarMin)) < 0.5,
                     qPrintable(QString("sonar %1: %2 vs %3").arg(k).arg(raw.sonar[k]).arg(want)));
            QVERIFY2(std::fabs(raw.ir[k] - std::min(want, kIrMax)) < 0.5,
                     qPrintable(QString("ir %1: %2 vs %3").arg(k).arg(raw.ir[k]).arg(want)));
        }
    }

    // read() casts all sixteen rays at once (boxes placed once per read, two at a time); each
    // reading must be the one cast() gives for that ray, bit for bit.
    void readingsAreTheCastsOfTheirRays() {
        const Task task;
        Rng rng(5);
        for (std::uint64_t seed = 1; seed <= 200; ++seed) {
            const Layout l = generateLayout(task, seed);
            SensorArray s(task, l, Profile{}, nullptr);
            const Pose pose{rng.uniform(20, 340), rng.uniform(20, 268), rng.uniform(-4, 4)};
            RawSensors raw;
            s.read(pose, raw);
            // The ring's directions as read() makes them: one rotation per transducer.
            const double kc = std::cos(2 * units::kPi / kRangeSensors);
            const double ks = std::sin(2 * units::kPi / kRangeSensors);
            double c = std::cos(pose.theta), sn = std::sin(pose.theta);
            for (int k = 0; k < kRangeSensors; ++k) {
                const double d = s.cast(pose.x, pose.y, c, sn) - task.robotRadius;
                QVERIFY(raw.sonar[k] == std::clamp(d, kSonarMin, kSonarMax));  // exact, not fuzzy
                QVERIFY(raw.ir[k] == std::clamp(d, 0.0, kIrMax));
                const double nc = c * kc - sn * ks;
                sn = sn * kc + c * ks;
                c = nc;
            }
        }
    }

    void beamReadingsAreTheCastsOfTheirRays() {
        // The beam models cast only the boxes within a ring's reach: the readings must be those
        // of every ray cast against the whole room, exactly, with specular loss and reflectance.
        const Task task;
        Profile p = loadProfile("reality");
        for (RangeSensorModel* m : {&p.sonar, &p.ir})
            m->noiseSd = m->noiseFraction = m->dropout = 0;
        p.ir.specularCutoff = 70;
        Rng rng(9);
        int inRange = 0;
        for (std::uint64_t seed = 1; seed <= 150; ++seed) {
            const Layout l = generateLayout(task, seed);
            Rng noise(seed);
            SensorArray s(task, l, p, &noise);
            for (int k = 0; k < 4; ++k) {
                const Pose pose{rng.uniform(12, 348), rng.uniform(12, 276), rng.uniform(-4, 4)};
                RawSensors raw;
                s.read(pose, raw);
                for (int i = 0; i < kRangeSensors; ++i) {
                    const double a = pose.theta + i * 2 * units::kPi / kRangeSensors;
                    const double c = std::cos(a), sn = std::sin(a);
                    auto expected = [&](const RangeSensorModel& m, double lo, double hi, bool ir) {
                        double nearest = std::numeric_limits<double>::infinity();
                        const double w = units::degToRad(m.beamWidth);
                        for (int r = 0; r < m.beamRays; ++r) {
                            const double off = w * (r / double(m.beamRays - 1) - 0.5);
                            const double co = std::cos(off), so = std::sin(off);
                            double inc = 1, refl = 1;
                            const double t = s.cast(pose.x, pose.y, c * co - sn * so,
                                                    sn * co + c * so, &inc, &refl);
                            if (m.specularCutoff < 90 &&
                                inc < std::cos(units::degToRad(m.specularCutoff)))
                                continue;
                            double d = t - task.robotRadius;
                            if (ir) d /= std::sqrt(refl);
                            nearest = std::min(nearest, d);
                        }
                        return std::clamp(nearest < hi ? nearest : hi, lo, hi);
                    };
                    QVERIFY(raw.sonar[i] == expected(p.sonar, kSonarMin, kSonarMax, false));
                    QVERIFY(raw.ir[i] == expected(p.ir, 0.0, kIrMax, true));
                    inRange += raw.ir[i] < kIrMax;
                }
            }
        }
        QVERIFY(inRange > 100);  // the IR's short reach was exercised, not only its maximum
    }

    void nothingInRangeReadsMaximum() {
        Task task;
        task.roomWidth = task.roomHeight = 5000;
        Layout l;
        SensorArray s(task, l, Profile{}, nullptr);
        RawSensors raw;
        s.read({2500, 2500, 0}, raw);
        for (int k = 0; k < kRangeSensors; ++k) {
            QCOMPARE(raw.sonar[k], kSonarMax);
            QCOMPARE(raw.ir[k], kIrMax);
        }
    }

    void wallsAreObstacles() {
        const Task task;
        SensorArray s(task, Layout{}, Profile{}, nullptr);
        RawSensors raw;
        s.read({100, 144, 0}, raw);
        QVERIFY(std::fabs(raw.sonar[0] - (260 > 240 ? 240 : 260 - task.robotRadius)) < 0.5);
        QVERIFY(std::fabs(raw.sonar[8] - (100 - task.robotRadius)) < 0.5);   // west wall behind
        QVERIFY(std::fabs(raw.sonar[4] - (144 - task.robotRadius)) < 0.5);   // north wall at 90 deg
        QVERIFY(std::fabs(raw.sonar[12] - (144 - task.robotRadius)) < 0.5);  // south wall
    }

    void virtualSensorGrouping() {
        RawSensors raw;
        for (int k = 0; k < kRangeSensors; ++k) raw.sonar[k] = 100 + k, raw.ir[k] = 20;
        raw.sonar[1] = 30;    // forward group: 15, 0, 1
        raw.sonar[6] = 40;    // left: 2..6
        raw.sonar[7] = 50;    // rear: 7, 8, 9
        raw.sonar[14] = 60;   // right: 10..14
        raw.sonar[2] = 99.5;  // left, not forward
        raw.ir[15] = 3;
        const Task task;
        const SensorState v =
            virtualSensors(raw, {task.goalX - 100, task.goalY + 100, 0}, task, 7, 4);
        QCOMPARE(v[size_t(Attr::ForwardSonar)], 30.0);
        QCOMPARE(v[size_t(Attr::LeftSonar)], 40.0);
        QCOMPARE(v[size_t(Attr::RearSonar)], 50.0);
        QCOMPARE(v[size_t(Attr::RightSonar)], 60.0);
        QCOMPARE(v[size_t(Attr::ForwardIr)], 3.0);
        QCOMPARE(v[size_t(Attr::LeftIr)], 20.0);
        QCOMPARE(v[size_t(Attr::Time)], 7.0);
        QCOMPARE(v[size_t(Attr::Speed)], 4.0);
        QVERIFY(std::fabs(v[size_t(Attr::Range)] - std::sqrt(2.0) * 100) < 1e-9);
        QVERIFY(std::fabs(v[size_t(Attr::Bearing)] - (-45.0)) < 1e-9);  // goal to the right
    }

    void beamSeesWhatRayMisses() {
        const Task task;
        Profile beam;
        beam.sonar.model = "beam";
        beam.sonar.beamRays = 9;
        // A small box just off the straight-ahead axis, inside the 22.5-degree cone.
        Layout l;
        l.boxes.push_back({180 + 60, 144 + 14, 8});
        RawSensors ray, wide;
        SensorArray(task, l, Profile{}, nullptr).read({180, 144, 0}, ray);
        SensorArray(task, l, beam, nullptr).read({180, 144, 0}, wide);
        QVERIFY(ray.sonar[0] > 150);
        QVERIFY(wide.sonar[0] < 60);
        // Specular cut-off: a wall met at a grazing angle returns no echo.
        Profile spec = beam;
        spec.sonar.specularCutoff = 10;
        RawSensors graze;
        SensorArray(task, Layout{}, spec, nullptr).read({180, 144, units::degToRad(60)}, graze);
        RawSensors plain;
        SensorArray(task, Layout{}, beam, nullptr).read({180, 144, units::degToRad(60)}, plain);
        QVERIFY(graze.sonar[0] > plain.sonar[0]);
    }

    void tactileFiresOnContact() {
        Task task;
        Layout l;
        l.boxes.push_back({task.startX + task.robotRadius + 9 + 3, task.startY, 18});  // 3 in ahead
        Profile paper;
        RobotWorld w(task, l, paper);
        const Contact c = w.drive(5, 0, 1.0);
        QVERIFY(c.segments != 0);
        QVERIFY(c.segments & 1u);  // segment 0 faces forward
        QVERIFY(w.pose().x < task.startX + 3.6);
    }

    void tactileThresholdIgnoresGentleTouch() {
        Task task;
        Layout l;
        l.boxes.push_back({task.startX + task.robotRadius + 9 + 0.5, task.startY, 18});
        Profile reality;
        reality.tactileForceThreshold = 60;
        RobotWorld w(task, l, reality);
        const Contact gentle = w.drive(1, 0, 1.0);  // 1 in/s push
        QVERIFY(gentle.touched);
        QCOMPARE(gentle.segments, 0u);
        Profile paper;
        RobotWorld w2(task, l, paper);
        QVERIFY(w2.drive(1, 0, 1.0).segments != 0);
    }

    void tactileSegments() {
        QCOMPARE(tactileSegment(0.0), 0);
        QCOMPARE(tactileSegment(units::degToRad(19)), 1);
        QCOMPARE(tactileSegment(units::degToRad(-1)), 19);
        QCOMPARE(tactileSegment(units::degToRad(180)), 10);
    }
};

QTEST_APPLESS_MAIN(TestSensors)
#include "test_sensors.moc"
