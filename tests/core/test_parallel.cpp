// The distributed loop of a job's processes (issue #28), against a stand-in group: which items
// a rank runs, how the others' results arrive, and what a wrong message says.
#include <QtTest>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <thread>

#include "core/parallel.h"

using namespace samuel::core;

namespace {
// Rank `rank` of `size`; the other ranks' bytes are given, what this one sends is kept.
class StandInGroup : public ProcessGroup {
public:
    StandInGroup(int rank, std::vector<std::string> others)
        : rank_(rank), parts_(std::move(others)) {}
    int rank() const override { return rank_; }
    int size() const override { return int(parts_.size()); }
    std::vector<std::string> allGather(const std::string& mine) override {
        ++gathers;
        sent = mine;
        auto all = parts_;
        all[std::size_t(rank_)] = mine;
        return all;
    }
    int gathers = 0;
    std::string sent;

private:
    int rank_;
    std::vector<std::string> parts_;
};

// What rank r of `size` would send for items i < n with value 1000 * i.
std::string partOf(int r, int size, std::size_t n) {
    std::string bytes;
    for (std::size_t i = std::size_t(r); i < n; i += std::size_t(size))
        putBytes(bytes, std::int64_t(1000 * i));
    return bytes;
}

struct Joined {
    explicit Joined(ProcessGroup* g) { joinProcessGroup(g); }
    ~Joined() { joinProcessGroup(nullptr); }
};
}  // namespace

class TestParallel : public QObject {
    Q_OBJECT
private slots:
    void aRankRunsItsShareAndReceivesTheRest() {
        const std::size_t n = 11;
        for (int threads : {1, 2}) {
            StandInGroup g(1, {partOf(0, 3, n), "", partOf(2, 3, n)});
            const Joined joined(&g);
            std::vector<std::atomic<int>> calls(n);
            std::vector<std::int64_t> out(n, -1);
            distributedFill(out, threads, [&](std::size_t i) {
                ++calls[i];
                return std::int64_t(i);  // unlike the others' 1000 * i, to tell them apart
            });
            QCOMPARE(g.gathers, 1);
            for (std::size_t i = 0; i < n; ++i) {
                QCOMPARE(calls[i].load(), i % 3 == 1 ? 1 : 0);
                QCOMPARE(out[i], i % 3 == 1 ? std::int64_t(i) : std::int64_t(1000 * i));
            }
            // It sent its own items in index order: 1, 4, 7, 10.
            ByteReader sent(g.sent);
            for (std::int64_t i : {1, 4, 7, 10}) QCOMPARE(sent.get<std::int64_t>(), i);
            QVERIFY(sent.done());
        }
    }

    void moreRanksThanItemsLeaveSomeWithout() {
        StandInGroup g(3, {partOf(0, 4, 2), partOf(1, 4, 2), "", ""});
        const Joined joined(&g);
        std::vector<std::int64_t> out(2, -1);
        distributedFill(out, 1, [](std::size_t) -> std::int64_t {
            throw std::logic_error("rank 3 has no item of 2");
        });
        QCOMPARE(out, (std::vector<std::int64_t>{0, 1000}));
        QVERIFY(g.sent.empty());
    }

    void aShortOrLongMessageIsAnErrorNotAGuess() {
        for (const std::string& extra : {std::string("x"), std::string()}) {
            std::string other = partOf(0, 2, 5);
            if (extra.empty())
                other.pop_back();  // a byte short
            else
                other += extra;  // a byte too many
            StandInGroup g(1, {other, ""});
            const Joined joined(&g);
            std::vector<std::int64_t> out(5);
            try {
                distributedFill(out, 1, [](std::size_t i) { return std::int64_t(i); });
                QFAIL("a wrong message was accepted");
            } catch (const std::runtime_error& e) {
                QVERIFY2(QString(e.what()).contains(extra.empty() ? "fewer" : "more"), e.what());
            }
        }
    }

    void aLoopOffTheJoiningThreadIsRefused() {
        StandInGroup g(0, {"", partOf(1, 2, 4)});
        const Joined joined(&g);
        bool refused = false;
        std::thread other([&] {
            std::vector<std::int64_t> out(4);
            try {
                distributedFill(out, 1, [](std::size_t i) { return std::int64_t(i); });
            } catch (const std::logic_error&) {
                refused = true;
            }
        });
        other.join();
        QVERIFY(refused);
        QCOMPARE(g.gathers, 0);
    }

    void aloneItIsTheThreadedLoop() {
        std::vector<std::int64_t> a(100), b(100);
        distributedFill(a, 1, [](std::size_t i) { return std::int64_t(i * i); });
        distributedFill(b, 2, [](std::size_t i) { return std::int64_t(i * i); });
        QCOMPARE(a, b);
        QCOMPARE(a[9], std::int64_t(81));
    }
};

QTEST_APPLESS_MAIN(TestParallel)
#include "test_parallel.moc"
