#pragma once
/// A reactive policy for the reference learner (issue #12): a one-hidden-layer perceptron from
/// sensor readings to the two actions, and its human-readable file format
/// (`*.policy.json`, docs/reference-learner.md).

#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/reference/reference_settings.h"
#include "core/sim/episode.h"

namespace samuel::core {

/// "virtual" or "ring".
std::string_view policyInputsName(PolicyInputs in);
/// Parses "virtual" or "ring"; throws std::invalid_argument otherwise.
PolicyInputs policyInputsFromName(std::string_view name);
/// Number of network inputs for a kind of input.
int policyInputCount(PolicyInputs in);

/// tanh(W2 · tanh(W1 · x + b1) + b2), outputs mapped linearly onto the action ranges. Inputs
/// are scaled to [-1, 1] by their ranges (attribute table; ring: 0..240 in sonar, 0..24 in IR).
struct MlpPolicy {
    std::string name = "policy";
    PolicyInputs inputs = PolicyInputs::Virtual;
    int hidden = 16;
    /// Parameters, flattened: W1 row by row (hidden × inputs), b1, W2 row by row (2 × hidden),
    /// b2. Speed is output row 0, turn row 1.
    std::vector<double> weights;
    /// Free-form facts about how it was trained (experiment, generation, episodes, scores).
    std::string trainedJson = "{}";

    /// Number of parameters for this shape.
    static std::size_t parameterCount(PolicyInputs in, int hidden);
    /// A policy of this shape with every weight zero.
    static MlpPolicy zeros(PolicyInputs in, int hidden);
    bool operator==(const MlpPolicy&) const = default;
};

/// The network's input vector for one decision (scaled to [-1, 1]).
std::vector<double> policyInput(PolicyInputs in, const SensorState& sensors, const RawSensors& raw);

/// Runs a policy as a controller: observe() keeps the rings, decide() evaluates the network.
/// Allocates nothing per decision.
class PolicyController : public Controller {
public:
    explicit PolicyController(const MlpPolicy& policy);
    ~PolicyController() override;
    PolicyController(const PolicyController&) = delete;
    PolicyController& operator=(const PolicyController&) = delete;
    void observe(const RawSensors& raw) override { raw_ = raw; }
    Decision decide(const SensorState& sensors, const Action& previous) override;
    /// The action for one input vector (already scaled), for tests.
    Action evaluate(const std::vector<double>& input);

private:
    struct Net;
    std::unique_ptr<Net> net_;
    PolicyInputs inputs_;
    RawSensors raw_;
    std::vector<double> x_;
};

/// The policy as JSON (format "samuel-policy", version 1; layers as nested arrays).
nlohmann::json policyToJson(const MlpPolicy& p);
/// Reads a policy; throws std::invalid_argument saying which key is wrong and how.
MlpPolicy policyFromJson(const nlohmann::json& j);
/// Loads a policy file; errors name the file.
MlpPolicy loadPolicy(const std::filesystem::path& path);
/// Writes a policy file atomically.
void savePolicy(const MlpPolicy& p, const std::filesystem::path& path);

}  // namespace samuel::core
