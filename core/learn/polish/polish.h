#pragma once
/// Polish (spec §6a, issue #27): an evolution strategy (pagmo2's CMA-ES or xNES) over a rule
/// set's numbers, candidates scored on common layouts, the input kept unless the result wins on
/// the same fresh trials. Only numbers change: the result is the input text with number tokens
/// replaced. Deterministic: the same seed gives the same result for any thread count.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/learn/ga/settings.h"
#include "core/learn/measure/trials.h"

namespace samuel::core {

/// What a candidate's score on its training trials is.
enum class PolishFitness { Payoff, Success };
/// The evolution strategy.
enum class PolishAlgorithm { Cmaes, Xnes };

/// How to polish.
struct PolishSettings {
    long long episodes = 200000;  ///< training budget (the final comparison is extra)
    /// Candidates per iteration (30 measured best for side-aware's 32 genes); 0: the
    /// strategy's default 4 + 3 ln n.
    int population = 30;
    int trialsPerCandidate = 30;  ///< common layouts every candidate of an iteration plays
    double sigma0 = 1.0;          ///< initial step size, in grid steps
    int finalTrials = 1000;       ///< fresh trials of the input-against-result comparison
    /// Times the search's mean is scored on the same validation trials; the best of them is
    /// the search's answer (noise makes the last mean a drifting one). Paid from the budget;
    /// none when the budget is under twice their cost.
    int checkpoints = 10;
    int validationTrials = 1000;  ///< trials of each checkpoint
    std::uint64_t seed = 1;       ///< layouts of every iteration and of the comparison, ES seed
    GeneLinking linking = GeneLinking::Equal;        ///< which numbers move as one gene
    PolishFitness fitness = PolishFitness::Success;  ///< success climbs better (docs/results.md)
    PolishAlgorithm algorithm = PolishAlgorithm::Cmaes;
};

/// One iteration's report.
struct PolishProgress {
    int iteration = 0;
    int iterations = 0;  ///< the budget's iterations
    /// The iteration's best valid candidate's training score: its success rate (or mean payoff,
    /// as `fitness` says) on the iteration's `trials` common layouts; -1 when none was valid.
    double best = 0;
    PolishFitness fitness = PolishFitness::Success;
    int trials = 0;          ///< training trials each candidate played
    long long episodes = 0;  ///< training episodes spent so far
    int distinct = 0;        ///< distinct candidates after snapping (a collapsed search: 1)
    int moved = 0;           ///< genes of the new mean off their input value
    /// Candidates whose numbers would have emptied a condition (`in [a, a)`), moved one grid
    /// step apart so that they stay rule sets (NumberGenes::textOf).
    int repaired = 0;
    /// Candidates that were no rule set even so, ranked below every valid one and never
    /// counted as 0 % (none is expected: a repair keeps every condition satisfiable).
    int invalid = 0;
};

/// The report as a line: "iteration 3/11: best candidate 85.0 % success on its 30 training
/// trials, 12 repaired, 0 invalid; 2700 episodes, 30 distinct, 5 moved".
std::string describe(const PolishProgress& p);

/// The outcome.
struct PolishResult {
    std::string text;        ///< the polished text, or the input unchanged
    std::string searched;    ///< the search's final point as text, whether it won or not
    bool improved = false;   ///< the search's point won the fresh comparison
    bool cancelled = false;  ///< stopped early; the comparison still ran on the best so far
    int genes = 0;
    int iterations = 0;          ///< iterations completed
    long long episodes = 0;      ///< training episodes spent
    TrialSummary inputFresh;     ///< the input on the fresh trials
    TrialSummary searchedFresh;  ///< the search's point on the same trials
};

/// Polishes rule-set text under experiment e (training profile for the search, test profile
/// for the comparison). Throws std::runtime_error when the text does not parse. With `cancel`
/// raised the search stops after the current candidate and the best so far is compared.
PolishResult polishRuleText(const std::string& text, const Experiment& e,
                            const PolishSettings& settings, int threads = 0,
                            const std::atomic<bool>* cancel = nullptr,
                            const std::function<void(const PolishProgress&)>& progress = {});

/// Where polish changed a number: [begin, end) byte ranges in `after` of the number tokens that
/// differ from `before`'s (the two texts alike but for numbers, as polish writes them).
std::vector<std::pair<std::size_t, std::size_t>> changedNumbers(const std::string& before,
                                                                const std::string& after);

}  // namespace samuel::core
