// One subject on the same trials under several profiles, and the paired comparisons.
#include "core/learn/measure/transfer.h"

#include <algorithm>

#include "core/parallel.h"

namespace samuel::core {

PairedTable pairedTable(const std::vector<EpisodeResult>& first,
                        const std::vector<EpisodeResult>& second) {
    PairedTable t;
    const std::size_t n = std::min(first.size(), second.size());
    for (std::size_t i = 0; i < n; ++i) {
        const bool a = first[i].outcome == Outcome::Success;
        const bool b = second[i].outcome == Outcome::Success;
        (a && b ? t.both : a ? t.firstOnly : b ? t.secondOnly : t.neither) += 1;
    }
    return t;
}

std::vector<TrialSeeds> userTrialSeeds(std::uint64_t seed, int n) {
    std::vector<TrialSeeds> seeds(static_cast<std::size_t>(std::max(n, 0)));
    for (std::size_t t = 0; t < seeds.size(); ++t)
        seeds[t] = trialSeeds(seed, Stream::User, {std::uint64_t(t)});
    return seeds;
}

std::vector<ProfileTrials> playOnProfiles(const PlayTrial& play,
                                          const std::vector<Profile>& profiles,
                                          const std::vector<TrialSeeds>& seeds, int threads,
                                          const TransferProgress& progress) {
    // In chunks, so progress and a stop come between them; results by index, so the chunk
    // size and the threads never change them.
    constexpr std::size_t kChunk = 64;
    const int total = int(profiles.size() * seeds.size());
    std::vector<ProfileTrials> runs;
    int done = 0;
    for (const Profile& p : profiles) {
        ProfileTrials run;
        run.profile = p.name;
        run.results.resize(seeds.size());
        for (std::size_t from = 0; from < seeds.size(); from += kChunk) {
            const std::size_t n = std::min(kChunk, seeds.size() - from);
            parallelFor(n, threads,
                        [&](std::size_t k) { run.results[from + k] = play(seeds[from + k], p); });
            done += int(n);
            if (progress && !progress(done, total)) return {};
        }
        for (const EpisodeResult& r : run.results) run.summary.add(r);
        runs.push_back(std::move(run));
    }
    return runs;
}

std::vector<PairedComparison> compareWithFirst(const std::vector<ProfileTrials>& runs) {
    std::vector<PairedComparison> out;
    for (std::size_t i = 1; i < runs.size(); ++i) {
        PairedComparison c;
        c.profile = runs[i].profile;
        c.versus = runs.front().profile;
        c.table = pairedTable(runs[i].results, runs.front().results);
        c.newcombe95 = newcombePaired(c.table);
        c.mcnemarP = mcnemarExact(c.table.secondOnly, c.table.firstOnly);
        out.push_back(c);
    }
    return out;
}

}  // namespace samuel::core
