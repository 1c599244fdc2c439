// Finding shipped resources; reading and atomically writing files.
#include "core/resources.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#ifndef SAMUEL_SOURCE_RESOURCES
#define SAMUEL_SOURCE_RESOURCES "resources"
#endif

namespace samuel::core {

std::filesystem::path resourceDir() {
    if (const char* env = std::getenv("SAMUEL_RESOURCES"); env && *env) return env;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        auto installed = exe.parent_path().parent_path() / "share" / "samuel-studio";
        if (std::filesystem::exists(installed / "profiles", ec)) return installed;
    }
    return SAMUEL_SOURCE_RESOURCES;
}

std::filesystem::path resourcePath(const std::string& relative) {
    return resourceDir() / relative;
}

std::string readTextFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path.string() + ": cannot open file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json readJsonFile(const std::filesystem::path& path) {
    const std::string text = readTextFile(path);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // Turn the byte offset into line:column for the message.
        std::size_t line = 1, col = 1;
        for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        std::string what = e.what();
        if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
        throw std::runtime_error(path.string() + ":" + std::to_string(line) + ":" +
                                 std::to_string(col) + ": invalid JSON: " + what);
    }
}

void writeFileAtomic(const std::filesystem::path& path, const std::string& contents) {
    const auto tmp = path.string() + ".tmp";
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error(tmp + ": cannot write file");
    const bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() &&
                    std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
    std::fclose(f);
    if (!ok) throw std::runtime_error(tmp + ": write failed");
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error(path.string() + ": cannot replace file: " + ec.message());
}

}  // namespace samuel::core
