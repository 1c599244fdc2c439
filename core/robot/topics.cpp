// The link's topic names: the keys, their defaults and the checks of a ROS graph name.
#include "core/robot/messages.h"

#include <utility>

namespace samuel::core::robot {

const std::array<std::string_view, 6>& topicKeys() {
    static const std::array<std::string_view, 6> keys{"cmd_vel", "sonar", "ir",
                                                      "bumper",  "odom",  "estop"};
    return keys;
}

const std::string* topicOf(const Topics& t, std::string_view key) {
    if (key == "cmd_vel") return &t.cmdVel;
    if (key == "sonar") return &t.sonar;
    if (key == "ir") return &t.ir;
    if (key == "bumper") return &t.bumper;
    if (key == "odom") return &t.odom;
    if (key == "estop") return &t.estop;
    return nullptr;
}

std::string* topicOf(Topics& t, std::string_view key) {
    return const_cast<std::string*>(topicOf(std::as_const(t), key));
}

std::string checkTopicName(std::string_view name) {
    // ROS graph resource names: '/'-separated tokens of letters, digits and '_', each token
    // starting with a letter; absolute here, since the link has no namespace of its own.
    if (name.empty() || name.front() != '/') return "a topic name must start with '/'";
    if (name.size() > 256) return "a topic name is at most 256 characters";
    std::size_t tokenStart = 1;
    for (std::size_t i = 1; i <= name.size(); ++i) {
        if (i < name.size() && name[i] != '/') {
            const char c = name[i];
            const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
            const bool digit = c >= '0' && c <= '9';
            if (!alpha && !digit && c != '_')
                return "'" + std::string(1, c) + "' is not allowed in a topic name";
            if (i == tokenStart && !alpha)
                return "each part of a topic name must start with a letter";
            continue;
        }
        if (i == tokenStart) return "a topic name has no empty parts (no '//' or trailing '/')";
        tokenStart = i + 1;
    }
    return {};
}

std::string setTopic(Topics& t, std::string_view assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos) return "expected KEY=NAME, e.g. cmd_vel=/robot1/cmd_vel";
    const std::string_view key = assignment.substr(0, eq), name = assignment.substr(eq + 1);
    std::string* slot = topicOf(t, key);
    if (!slot) {
        std::string keys;
        for (auto k : topicKeys()) keys += (keys.empty() ? "" : ", ") + std::string(k);
        return "unknown topic key '" + std::string(key) + "' (expected one of " + keys + ")";
    }
    if (std::string why = checkTopicName(name); !why.empty()) return std::string(key) + ": " + why;
    for (auto k : topicKeys())
        if (k != key && *topicOf(t, k) == name)
            return std::string(key) + ": '" + std::string(name) + "' is already the " +
                   std::string(k) + " topic";
    *slot = std::string(name);
    return {};
}

}  // namespace samuel::core::robot
