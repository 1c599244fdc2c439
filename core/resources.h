#pragma once
/// Locating shipped resources and reading JSON files with clear errors.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace samuel::core {

/// The resources folder: $SAMUEL_RESOURCES, else ../share/samuel-studio next to the running
/// program when installed, else the source tree's resources/.
std::filesystem::path resourceDir();
/// A path inside resourceDir().
std::filesystem::path resourcePath(const std::string& relative);
/// Reads and parses a JSON file; throws std::runtime_error "path:line:column: message".
nlohmann::json readJsonFile(const std::filesystem::path& path);
/// Reads a whole text file; throws std::runtime_error naming the path when it cannot.
std::string readTextFile(const std::filesystem::path& path);
/// Writes a file atomically (temporary file, flush, rename), so a crash never leaves it
/// half-written. Throws std::runtime_error on failure.
void writeFileAtomic(const std::filesystem::path& path, const std::string& contents);

}  // namespace samuel::core
