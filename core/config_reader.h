#pragma once
/// Reads a JSON object into a defaults struct, checking every key and range once.
/// Unknown keys and bad values become errors that name the key's full path.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace samuel::core {

/// Accumulated problems with a configuration file; empty means valid.
struct ConfigErrors {
    std::vector<std::string> messages;
    bool empty() const { return messages.empty(); }
    /// All messages joined by newlines, each prefixed by `where`.
    std::string join(const std::string& where) const;
};

/// A view of one JSON object at a dotted path, e.g. "sonar" inside a profile.
class ConfigReader {
public:
    ConfigReader(const nlohmann::json& object, std::string path, ConfigErrors& errors);
    ~ConfigReader();
    ConfigReader(const ConfigReader&) = delete;
    ConfigReader& operator=(const ConfigReader&) = delete;

    /// Reads a number in [lo, hi] into value when present.
    void number(const char* key, double& value, double lo, double hi);
    /// Reads an integer in [lo, hi] into value when present.
    void integer(const char* key, int& value, int lo, int hi);
    /// Reads an unsigned 64-bit integer (seeds) into value when present.
    void seed(const char* key, std::uint64_t& value);
    /// Reads a boolean into value when present.
    void boolean(const char* key, bool& value);
    /// Reads a string that must be one of choices.
    void choice(const char* key, std::string& value, const std::vector<std::string>& choices);
    /// Reads any string.
    void string(const char* key, std::string& value);
    /// Reads an array of strings.
    void strings(const char* key, std::vector<std::string>& value);
    /// Reads an array of numbers, each in [lo, hi].
    void numbers(const char* key, std::vector<double>& value, double lo, double hi);
    /// True when key is present (and marks it as known).
    bool has(const char* key);
    /// The nested object at key (an empty object when absent); a non-object is an error.
    const nlohmann::json& object(const char* key);
    /// Dotted path of key under this reader.
    std::string pathOf(const char* key) const;
    /// Reports every key of the object that was never asked for.
    void finish();

    ConfigErrors& errors() { return errors_; }

private:
    const nlohmann::json* find(const char* key);
    void fail(const char* key, const std::string& what);

    const nlohmann::json& object_;
    std::string path_;
    ConfigErrors& errors_;
    std::vector<std::string> known_;
    bool finished_ = false;
};

}  // namespace samuel::core
