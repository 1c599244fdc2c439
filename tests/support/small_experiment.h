#pragma once
// The paper's experiment shrunk for tests: a few members, trials and generations, and a
// Figure-2 protocol small enough to run in moments.
#include "core/learn/run/experiment.h"
#include "core/resources.h"

namespace samuel::test {

/// Shrinks paper.experiment.json: `population` members, `trials` per evaluation, `generations`;
/// a Figure-2 point every `every` generations from `candidates` candidates, tested on
/// `screenTrials` then `finalTrials` trials.
inline core::Experiment smallExperiment(int population, int trials, int generations, int every = 2,
                                        int candidates = 2, int screenTrials = 6,
                                        int finalTrials = 10) {
    core::Experiment e =
        core::loadExperiment(core::resourcePath("experiments/paper.experiment.json"));
    e.ga.populationSize = population;
    e.ga.trialsPerEvaluation = trials;
    e.ga.generations = generations;
    e.protocol.every = every;
    e.protocol.candidates = candidates;
    e.protocol.screenTrials = screenTrials;
    e.protocol.finalTrials = finalTrials;
    return e;
}

}  // namespace samuel::test
