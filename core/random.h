#pragma once
/// Counter-based seeding and a small fast generator (xoshiro256**).
///
/// Every stochastic choice of a run derives from (master seed, stream, generation, rule set,
/// trial) through deriveSeed(), so results do not depend on thread count or on resuming.

#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace samuel::core {

/// SplitMix64 finaliser: a bijective 64-bit mix.
constexpr std::uint64_t mix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

/// Named random streams, so that e.g. training and test layouts never share seeds.
enum class Stream : std::uint64_t {
    // Explicit values: they feed deriveSeed, so renumbering would change every result.
    TrainLayout = 1,
    Noise = 2,  ///< a trial's profile knobs, derived from its layout seed
    Decision = 3,
    Breeding = 4,
    TestLayout50 = 5,
    TestLayout200 = 6,
    Initial = 8,
    User = 9,
    FreshTest = 10,       ///< the champion's re-test at the end of a run, unseen by any checkpoint
    ReferenceTrain = 11,  ///< the reference learner's training layouts and its CMA-ES seed
    ProfileDraw = 12,     ///< a trial's draw of a ranged profile, derived from its noise seed
    Polish = 13,          ///< polish's layouts and ES seed, under its own seed (polish.h)
    LamarckianPolish = 14,  ///< the seed of each polish a run makes (experiment "polish")
    KeepRace = 15,          ///< the race layouts of the kept rule sets (experiment "keep")
    Distill = 16,           ///< distill's rollouts, validation layouts and polish seed
};

/// Seed derived from a master seed and a path of counters; order matters.
inline std::uint64_t deriveSeed(std::uint64_t master, Stream stream,
                                std::initializer_list<std::uint64_t> path = {}) {
    std::uint64_t h = mix64(master ^ mix64(static_cast<std::uint64_t>(stream)));
    for (std::uint64_t p : path) h = mix64(h ^ mix64(p + 0x632BE59BD9B4E019ULL));
    return h;
}

/// xoshiro256** seeded through SplitMix64. Not thread-safe: one per task.
class Rng {
public:
    explicit Rng(std::uint64_t seed) {
        for (auto& s : s_) {
            seed += 0x9E3779B97F4A7C15ULL;
            s = mix64(seed);
        }
    }
    /// Next raw 64 bits.
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Uniform integer in [0, n); n > 0.
    std::uint64_t below(std::uint64_t n) {
        __extension__ typedef unsigned __int128 U128;
        return static_cast<std::uint64_t>((static_cast<U128>(next()) * n) >> 64);
    }
    /// Uniform integer in [lo, hi].
    int between(int lo, int hi) {
        return lo + static_cast<int>(below(static_cast<std::uint64_t>(std::int64_t{hi} - lo + 1)));
    }
    /// True with probability p.
    bool chance(double p) { return uniform() < p; }
    /// Standard normal deviate (Box-Muller; one value per call keeps the stream simple).
    double normal() {
        const double u1 = 1.0 - uniform();
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4]{};
};

}  // namespace samuel::core
