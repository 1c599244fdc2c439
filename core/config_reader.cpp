// Reading a JSON object key by key, with errors that name the key.
#include "core/config_reader.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace samuel::core {

namespace {
const nlohmann::json& emptyObject() {
    static const nlohmann::json empty = nlohmann::json::object();
    return empty;
}
std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
}  // namespace

std::string ConfigErrors::join(const std::string& where) const {
    std::string out;
    for (const auto& m : messages) {
        if (!out.empty()) out += '\n';
        if (!where.empty()) out += where + ": ";
        out += m;
    }
    return out;
}

ConfigReader::ConfigReader(const nlohmann::json& object, std::string path, ConfigErrors& errors)
    : object_(object.is_object() ? object : emptyObject()),
      path_(std::move(path)),
      errors_(errors) {
    if (!object.is_object() && !object.is_null())
        errors_.messages.push_back((path_.empty() ? std::string("the file") : "'" + path_ + "'") +
                                   ": expected a JSON object");
}

ConfigReader::~ConfigReader() {
    // finish() only appends messages; out of memory there, the messages are lost, not the run.
    try {
        if (!finished_) finish();
    } catch (...) {  // NOLINT(bugprone-empty-catch)
    }
}

std::string ConfigReader::pathOf(const char* key) const {
    return path_.empty() ? std::string(key) : path_ + "." + key;
}

const nlohmann::json* ConfigReader::find(const char* key) {
    known_.emplace_back(key);
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
}

bool ConfigReader::has(const char* key) {
    return find(key) != nullptr;
}

void ConfigReader::fail(const char* key, const std::string& what) {
    errors_.messages.push_back("key '" + pathOf(key) + "': " + what);
}

void ConfigReader::number(const char* key, double& value, double lo, double hi) {
    const auto* j = find(key);
    if (!j) return;
    if (!j->is_number()) return fail(key, "expected a number, got " + j->dump());
    const double v = j->get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
        return fail(key, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + j->dump());
    value = v;
}

void ConfigReader::integer(const char* key, int& value, int lo, int hi) {
    const auto* j = find(key);
    if (!j) return;
    if (!j->is_number_integer()) return fail(key, "expected an integer, got " + j->dump());
    const auto v = j->get<long long>();
    if (v < lo || v > hi)
        return fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "], got " + j->dump());
    value = static_cast<int>(v);
}

void ConfigReader::seed(const char* key, std::uint64_t& value) {
    const auto* j = find(key);
    if (!j) return;
    if (j->is_number_unsigned() || (j->is_number_integer() && j->get<long long>() >= 0))
        value = j->get<std::uint64_t>();
    else
        fail(key, "expected a non-negative integer, got " + j->dump());
}

void ConfigReader::boolean(const char* key, bool& value) {
    const auto* j = find(key);
    if (!j) return;
    if (!j->is_boolean()) return fail(key, "expected true or false, got " + j->dump());
    value = j->get<bool>();
}

void ConfigReader::string(const char* key, std::string& value) {
    const auto* j = find(key);
    if (!j) return;
    if (!j->is_string()) return fail(key, "expected a string, got " + j->dump());
    value = j->get<std::string>();
}

void ConfigReader::choice(const char* key, std::string& value,
                          const std::vector<std::string>& choices) {
    std::string v = value;
    const auto before = errors_.messages.size();
    string(key, v);
    if (errors_.messages.size() != before) return;
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
        std::string list;
        for (const auto& c : choices) list += (list.empty() ? "'" : ", '") + c + "'";
        return fail(key, "must be one of " + list + ", got '" + v + "'");
    }
    value = v;
}

void ConfigReader::strings(const char* key, std::vector<std::string>& value) {
    const auto* j = find(key);
    if (!j) return;
    if (!j->is_array()) return fail(key, "expected an array of strings, got " + j->dump());
    std::vector<std::string> out;
    for (const auto& e : *j) {
        if (!e.is_string()) return fail(key, "expected an array of strings, got " + e.dump());
        out.push_back(e.get<std::string>());
    }
    value = std::move(out);
}

void ConfigReader::numbers(const char* key, std::vector<double>& value, double lo, double hi) {
    const auto* j = find(key);
    if (!j) return;
    if (!j->is_array()) return fail(key, "expected an array of numbers, got " + j->dump());
    std::vector<double> out;
    for (const auto& e : *j) {
        if (!e.is_number()) return fail(key, "expected an array of numbers, got " + e.dump());
        const double v = e.get<double>();
        if (!(v >= lo && v <= hi))
            return fail(key, "each value must be in [" + nlohmann::json(lo).dump() + ", " +
                                 nlohmann::json(hi).dump() + "], got " + e.dump());
        out.push_back(v);
    }
    value = std::move(out);
}

const nlohmann::json& ConfigReader::object(const char* key) {
    const auto* j = find(key);
    if (!j) return emptyObject();
    if (!j->is_object()) {
        fail(key, "expected an object, got " + j->dump());
        return emptyObject();
    }
    return *j;
}

void ConfigReader::finish() {
    finished_ = true;
    for (auto it = object_.begin(); it != object_.end(); ++it)
        if (std::find(known_.begin(), known_.end(), it.key()) == known_.end())
            errors_.messages.push_back("unknown key '" + pathOf(it.key().c_str()) + "'");
}

}  // namespace samuel::core
