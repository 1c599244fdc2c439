#pragma once
/// Transfer measured paired (spec §8, issue #26): one subject on the same trials — the same
/// layouts and random streams — under several profiles, each profile after the first against
/// the first. `samuel test --profile A --profile B`, a run's fresh re-test and the Studio's
/// transfer view all measure with it.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/learn/measure/stats.h"
#include "core/learn/measure/trials.h"
#include "core/sim/profile.h"

namespace samuel::core {

/// Trial by trial, successes of `first` against `second` (the same trials, in order).
PairedTable pairedTable(const std::vector<EpisodeResult>& first,
                        const std::vector<EpisodeResult>& second);

/// The seeds of n trials a person asked for by master seed (`samuel test --seed`).
std::vector<TrialSeeds> userTrialSeeds(std::uint64_t seed, int n);

/// A subject's results under one profile, in trial order.
struct ProfileTrials {
    std::string profile;
    std::vector<EpisodeResult> results;
    TrialSummary summary;
    /// Wilson's 95 % interval of the success rate.
    Interval wilson95() const { return wilson(summary.successes, summary.trials); }
};

/// One profile against the first on the same trials.
struct PairedComparison {
    std::string profile;
    std::string versus;
    PairedTable table;  ///< first: profile, second: versus
    Interval newcombe95;
    double mcnemarP = 1;
};

/// Plays one trial of the subject under a profile (called from worker threads).
using PlayTrial = std::function<EpisodeResult(const TrialSeeds&, const Profile&)>;
/// Progress (trials played, of all); returns false to stop.
using TransferProgress = std::function<bool(int done, int total)>;

/// The subject on `seeds` under every profile, in order. Reports progress on the caller's
/// thread every few dozen trials; an empty result when progress said stop.
std::vector<ProfileTrials> playOnProfiles(const PlayTrial& play,
                                          const std::vector<Profile>& profiles,
                                          const std::vector<TrialSeeds>& seeds, int threads,
                                          const TransferProgress& progress = {});

/// Each profile after the first against the first.
std::vector<PairedComparison> compareWithFirst(const std::vector<ProfileTrials>& runs);

}  // namespace samuel::core
