/// The reference learner's policy: network evaluation and the policy file format.
#include "core/reference/mlp_policy.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/resources.h"

namespace samuel::core {

namespace {

constexpr int kOutputs = 2;

double scale(double v, double lo, double hi) {
    return 2 * (v - lo) / (hi - lo) - 1;
}

double scale(const AttributeInfo& info, double v) {
    return scale(v, info.min, info.max);
}

// Sonar ranges on a log scale: what matters is a few feet, and 0..240 in read linearly would
// crowd everything under 4 ft into a tenth of the input's span.
double scaleSonar(double v) {
    static const double top = std::log1p(kSonarMax / 12);
    return 2 * std::log1p(std::max(0.0, v) / 12) / top - 1;
}

[[noreturn]] void bad(const std::string& what) {
    throw std::invalid_argument(what);
}

}  // namespace

std::string_view policyInputsName(PolicyInputs in) {
    return in == PolicyInputs::Virtual ? "virtual" : "ring";
}

PolicyInputs policyInputsFromName(std::string_view name) {
    if (name == "virtual") return PolicyInputs::Virtual;
    if (name == "ring") return PolicyInputs::Ring;
    bad("inputs '" + std::string(name) + "': expected \"virtual\" or \"ring\"");
}

int policyInputCount(PolicyInputs in) {
    return in == PolicyInputs::Virtual ? int(kAttrCount) : 2 * kRangeSensors + 2;
}

std::size_t MlpPolicy::parameterCount(PolicyInputs in, int hidden) {
    const auto n = std::size_t(policyInputCount(in));
    const auto h = std::size_t(hidden);
    return h * n + h + kOutputs * h + kOutputs;
}

MlpPolicy MlpPolicy::zeros(PolicyInputs in, int hidden) {
    MlpPolicy p;
    p.inputs = in;
    p.hidden = hidden;
    p.weights.assign(parameterCount(in, hidden), 0.0);
    return p;
}

namespace {

// Appends the scaled inputs to x (cleared first): one definition for files, tests and decide().
void fillInput(PolicyInputs in, const SensorState& s, const RawSensors& raw,
               std::vector<double>& x) {
    const AttributeTable& t = defaultAttributes();
    x.clear();
    if (in == PolicyInputs::Virtual) {
        for (std::size_t a = 0; a < kAttrCount; ++a)
            x.push_back(a <= std::size_t(Attr::RightSonar) ? scaleSonar(s[a])
                                                           : scale(t.attrs[a], s[a]));
        return;
    }
    for (double v : raw.sonar) x.push_back(scaleSonar(v));
    for (double v : raw.ir) x.push_back(scale(v, 0, kIrMax));
    x.push_back(scale(t[Attr::Range], s[std::size_t(Attr::Range)]));
    x.push_back(scale(t[Attr::Bearing], s[std::size_t(Attr::Bearing)]));
}

}  // namespace

std::vector<double> policyInput(PolicyInputs in, const SensorState& s, const RawSensors& raw) {
    std::vector<double> x;
    fillInput(in, s, raw, x);
    return x;
}

struct PolicyController::Net {
    Eigen::MatrixXd w1, w2;
    Eigen::VectorXd b1, b2, h, out, in;
};

PolicyController::PolicyController(const MlpPolicy& p) : net_(std::make_unique<Net>()) {
    inputs_ = p.inputs;
    const int n = policyInputCount(p.inputs);
    const int h = p.hidden;
    if (p.weights.size() != MlpPolicy::parameterCount(p.inputs, h))
        bad("policy '" + p.name + "': " + std::to_string(p.weights.size()) + " weights for a " +
            std::to_string(n) + "-" + std::to_string(h) + "-2 network, which needs " +
            std::to_string(MlpPolicy::parameterCount(p.inputs, h)));
    const double* w = p.weights.data();
    Net& net = *net_;
    net.w1.resize(h, n);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < n; ++c) net.w1(r, c) = *w++;
    net.b1 = Eigen::Map<const Eigen::VectorXd>(w, h);
    w += h;
    net.w2.resize(kOutputs, h);
    for (int r = 0; r < kOutputs; ++r)
        for (int c = 0; c < h; ++c) net.w2(r, c) = *w++;
    net.b2 = Eigen::Map<const Eigen::VectorXd>(w, kOutputs);
    net.h.resize(h);
    net.out.resize(kOutputs);
    net.in.resize(n);
    x_.reserve(std::size_t(n));
}

PolicyController::~PolicyController() = default;

Action PolicyController::evaluate(const std::vector<double>& input) {
    Net& net = *net_;
    if (input.size() != std::size_t(net.in.size()))
        bad("policy input of " + std::to_string(input.size()) + " values for a network of " +
            std::to_string(net.in.size()) + " inputs");
    for (std::size_t i = 0; i < input.size(); ++i) net.in(Eigen::Index(i)) = input[i];
    net.h.noalias() = net.w1 * net.in;
    net.h = (net.h + net.b1).array().tanh().matrix();
    net.out.noalias() = net.w2 * net.h;
    net.out = (net.out + net.b2).array().tanh().matrix();
    const AttributeTable& t = defaultAttributes();
    auto unscale = [](const AttributeInfo& info, double y) {
        return info.min + (y + 1) / 2 * (info.max - info.min);
    };
    return {unscale(t[Act::Speed], net.out(0)), unscale(t[Act::Turn], net.out(1))};
}

Decision PolicyController::decide(const SensorState& s, const Action&) {
    fillInput(inputs_, s, raw_, x_);  // x_ keeps its capacity: no allocation per decision
    Decision d;
    d.action = evaluate(x_);
    return d;
}

nlohmann::json policyToJson(const MlpPolicy& p) {
    const int n = policyInputCount(p.inputs);
    const int h = p.hidden;
    std::size_t k = 0;
    auto matrix = [&](int rows, int cols) {
        nlohmann::json m = nlohmann::json::array();
        for (int r = 0; r < rows; ++r) {
            nlohmann::json row = nlohmann::json::array();
            for (int c = 0; c < cols; ++c) row.push_back(p.weights.at(k++));
            m.push_back(row);
        }
        return m;
    };
    auto vector = [&](int size) {
        nlohmann::json v = nlohmann::json::array();
        for (int i = 0; i < size; ++i) v.push_back(p.weights.at(k++));
        return v;
    };
    nlohmann::json j;
    j["format"] = "samuel-policy";
    j["version"] = 1;
    j["name"] = p.name;
    j["inputs"] = policyInputsName(p.inputs);
    j["hidden"] = h;
    j["activation"] = "tanh";
    j["outputs"] = {"speed", "turn"};
    nlohmann::json hiddenLayer = {{"weights", matrix(h, n)}, {"bias", vector(h)}};
    nlohmann::json outputLayer = {{"weights", matrix(kOutputs, h)}, {"bias", vector(kOutputs)}};
    j["layers"] = {hiddenLayer, outputLayer};
    j["trained"] = nlohmann::json::parse(p.trainedJson);
    return j;
}

namespace {

void readNumbers(const nlohmann::json& v, const std::string& where, std::size_t size,
                 std::vector<double>& out) {
    if (!v.is_array() || v.size() != size)
        bad(where + ": expected an array of " + std::to_string(size) + " numbers");
    for (std::size_t i = 0; i < size; ++i) {
        if (!v[i].is_number())
            bad(where + "[" + std::to_string(i) + "]: expected a number, got " + v[i].dump());
        const double x = v[i].get<double>();
        if (!std::isfinite(x)) bad(where + "[" + std::to_string(i) + "]: not a finite number");
        out.push_back(x);
    }
}

void readLayer(const nlohmann::json& layers, std::size_t index, int rows, int cols,
               std::vector<double>& out) {
    const std::string where = "layers[" + std::to_string(index) + "]";
    const nlohmann::json& l = layers[index];
    if (!l.is_object() || !l.contains("weights") || !l.contains("bias"))
        bad(where + ": expected an object with \"weights\" and \"bias\"");
    const nlohmann::json& w = l["weights"];
    if (!w.is_array() || w.size() != std::size_t(rows))
        bad(where + ".weights: expected " + std::to_string(rows) + " rows of " +
            std::to_string(cols) + " numbers");
    for (std::size_t r = 0; r < std::size_t(rows); ++r)
        readNumbers(w[r], where + ".weights[" + std::to_string(r) + "]", std::size_t(cols), out);
    readNumbers(l["bias"], where + ".bias", std::size_t(rows), out);
}

}  // namespace

MlpPolicy policyFromJson(const nlohmann::json& j) {
    if (!j.is_object()) bad("expected a JSON object");
    if (j.value("format", std::string()) != "samuel-policy")
        bad("format: expected \"samuel-policy\" (is this a policy file?)");
    if (!j.contains("version") || j["version"] != 1) bad("version: expected 1");
    MlpPolicy p;
    if (j.contains("name")) {
        if (!j["name"].is_string()) bad("name: expected a string");
        p.name = j["name"].get<std::string>();
    }
    if (!j.contains("inputs") || !j["inputs"].is_string())
        bad("inputs: expected \"virtual\" or \"ring\"");
    p.inputs = policyInputsFromName(j["inputs"].get<std::string>());
    if (!j.contains("hidden") || !j["hidden"].is_number_integer() || j["hidden"].get<int>() < 1 ||
        j["hidden"].get<int>() > 1024)
        bad("hidden: expected a whole number of hidden units, 1 to 1024");
    p.hidden = j["hidden"].get<int>();
    if (j.value("activation", std::string("tanh")) != "tanh")
        bad("activation: only \"tanh\" is supported");
    if (!j.contains("layers") || !j["layers"].is_array() || j["layers"].size() != 2)
        bad("layers: expected two layers (hidden, output)");
    readLayer(j["layers"], 0, p.hidden, policyInputCount(p.inputs), p.weights);
    readLayer(j["layers"], 1, kOutputs, p.hidden, p.weights);
    if (j.contains("trained")) p.trainedJson = j["trained"].dump();
    return p;
}

MlpPolicy loadPolicy(const std::filesystem::path& path) {
    const nlohmann::json j = readJsonFile(path);
    try {
        return policyFromJson(j);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(path.string() + ": " + e.what());
    }
}

void savePolicy(const MlpPolicy& p, const std::filesystem::path& path) {
    writeFileAtomic(path, policyToJson(p).dump(1) + "\n");
}

}  // namespace samuel::core
