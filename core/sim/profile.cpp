// Simulation profiles: read and written through one key table.
#include "core/sim/profile.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/config_keys.h"
#include "core/random.h"
#include "core/resources.h"

namespace samuel::core {

bool Profile::deterministic() const {
    auto quiet = [](const RangeSensorModel& m) {
        return m.noiseSd == 0 && m.noiseFraction == 0 && m.dropout == 0 &&
               m.reflectanceMin == m.reflectanceMax;
    };
    return quiet(sonar) && quiet(ir) && slipMax == 0 && turnSlipMax == 0 && odometryDriftSd == 0 &&
           odometryScaleSd == 0 && delayJitter == 0;
}

namespace {

// Every key of a profile, once: these tables read (ranges, messages) and write it.
auto self = [](Profile& p) -> Profile& { return p; };

// clang-format off
const KeyTable<RangeSensorModel> kRingKeys = {
    choiceKey<RangeSensorModel>("model", SAMUEL_FIELD(model),
                                std::vector<std::pair<std::string, std::string>>{
                                    {"ray", "ray"}, {"beam", "beam"}}),
    numberKey<RangeSensorModel>("beam_width_deg", SAMUEL_FIELD(beamWidth), 0.0, 90.0),
    integerKey<RangeSensorModel>("beam_rays", SAMUEL_FIELD(beamRays), 1, 64),
    numberKey<RangeSensorModel>("specular_cutoff_deg", SAMUEL_FIELD(specularCutoff), 0.0, 90.0),
    numberKey<RangeSensorModel>("noise_sd_in", SAMUEL_FIELD(noiseSd), 0.0, 100.0),
    numberKey<RangeSensorModel>("noise_fraction", SAMUEL_FIELD(noiseFraction), 0.0, 1.0),
    numberKey<RangeSensorModel>("dropout", SAMUEL_FIELD(dropout), 0.0, 1.0),
    numberKey<RangeSensorModel>("reflectance_min", SAMUEL_FIELD(reflectanceMin), 0.05, 4.0),
    numberKey<RangeSensorModel>("reflectance_max", SAMUEL_FIELD(reflectanceMax), 0.05, 4.0),
    numberKey<RangeSensorModel>("wall_reflectance", SAMUEL_FIELD(wallReflectance), 0.05, 4.0),
};

const KeyTable<Profile> kTactileKeys = {
    numberKey<Profile>("force_threshold_n", SAMUEL_FIELD(tactileForceThreshold), 0.0, 1000.0),
};

const KeyTable<Profile> kDriveKeys = {
    numberKey<Profile>("mass_kg", SAMUEL_FIELD(robotMass), 1.0, 1000.0),
    numberKey<Profile>("slip_max", SAMUEL_FIELD(slipMax), 0.0, 0.9),
    numberKey<Profile>("turn_slip_max", SAMUEL_FIELD(turnSlipMax), 0.0, 0.9),
    numberKey<Profile>("odometry_drift_sd_deg", SAMUEL_FIELD(odometryDriftSd), 0.0, 45.0),
    numberKey<Profile>("odometry_scale_sd", SAMUEL_FIELD(odometryScaleSd), 0.0, 0.5),
    numberKey<Profile>("accel_limit_in_s2", SAMUEL_FIELD(accelLimit), 0.0, 1000.0),
    numberKey<Profile>("turn_accel_limit_deg_s2", SAMUEL_FIELD(turnAccelLimit), 0.0, 10000.0),
};

const KeyTable<Profile> kLinkKeys = {
    numberKey<Profile>("delay_s", SAMUEL_FIELD(delay), 0.0, 0.9),
    numberKey<Profile>("jitter_s", SAMUEL_FIELD(delayJitter), 0.0, 0.9),
    numberKey<Profile>("loss", SAMUEL_FIELD(linkLoss), 0.0, 0.5),
};

const KeyTable<Profile> kPhysicsKeys = {
    numberKey<Profile>("substep_s", SAMUEL_FIELD(substep), 0.01, 0.5),
};

const KeyTable<Profile> kProfileKeys = {
    objectKey<Profile>("sonar", kRingKeys, SAMUEL_FIELD(sonar)),
    objectKey<Profile>("ir", kRingKeys, SAMUEL_FIELD(ir)),
    objectKey<Profile>("tactile", kTactileKeys, self),
    objectKey<Profile>("drive", kDriveKeys, self),
    objectKey<Profile>("link", kLinkKeys, self),
    objectKey<Profile>("physics", kPhysicsKeys, self),
};
// clang-format on

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// A range's bounds, or the fixed value v twice.
std::pair<double, double> bounds(const std::vector<ProfileRange>& ranges, const char* key,
                                 double v) {
    for (const auto& r : ranges)
        if (r.key == key) return {r.lo, r.hi};
    return {v, v};
}

// Cross-key checks that must hold in every draw: at the ranges' worst ends.
void checkPairs(ConfigErrors& errors, const Profile& p) {
    for (const char* ring : {"sonar", "ir"}) {
        const RangeSensorModel& m = std::string(ring) == "sonar" ? p.sonar : p.ir;
        const std::string key = std::string(ring) + ".reflectance_";
        const double minHi = bounds(p.ranges, (key + "min").c_str(), m.reflectanceMin).second;
        const double maxLo = bounds(p.ranges, (key + "max").c_str(), m.reflectanceMax).first;
        if (minHi > maxLo)
            errors.messages.push_back("key '" + key +
                                      "min': must not exceed reflectance_max (in every draw)");
    }
    const double delayHi = bounds(p.ranges, "link.delay_s", p.delay).second;
    const double jitterHi = bounds(p.ranges, "link.jitter_s", p.delayJitter).second;
    if (delayHi + jitterHi > 0.95)
        errors.messages.push_back("key 'link.delay_s': delay plus jitter must stay below 0.95 s");
}

// One array value at `path`: a numeric key's [lo, hi] or a choice key's list, checked against
// the key's own range or choices. Returns the value the fixed reading sees, or null to drop it.
nlohmann::json readRange(const std::string& path, const nlohmann::json& v,
                         std::vector<ProfileRange>& ranges, ConfigErrors& errors) {
    const Slot<Profile> slot = findSlot(kProfileKeys, path);
    auto fail = [&](const std::string& what) {
        errors.messages.push_back("key '" + path + "': " + what);
        return nlohmann::json();
    };
    ProfileRange r;
    r.key = path;
    if (slot.kind == SlotKind::Choice) {
        for (const auto& c : v) {
            if (!c.is_string() ||
                std::find(slot.choices.begin(), slot.choices.end(), c) == slot.choices.end())
                return fail("each choice must be one of '" + slot.choices.front() + "', '" +
                            slot.choices.back() + "', got " + c.dump());
            r.choices.push_back(c.get<std::string>());
        }
        if (r.choices.empty()) return fail("a list of choices must not be empty");
        ranges.push_back(r);
        return r.choices.front();
    }
    if (slot.kind == SlotKind::None)
        return fail("an interval [lo, hi] is allowed only on a numeric key, got " + v.dump());
    const bool integral = slot.kind == SlotKind::Integer;
    if (v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
        (integral && !(v[0].is_number_integer() && v[1].is_number_integer())))
        return fail(std::string("an interval must be [lo, hi], two ") +
                    (integral ? "integers" : "numbers") + ", got " + v.dump());
    r.lo = v[0].get<double>(), r.hi = v[1].get<double>();
    if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.lo < slot.lo || r.hi > slot.hi)
        return fail("an interval must lie in [" + fmt(slot.lo) + ", " + fmt(slot.hi) + "], got " +
                    v.dump());
    if (r.lo > r.hi) return fail("an interval's lo must not exceed its hi, got " + v.dump());
    ranges.push_back(r);
    return v[0];
}

// Replaces every array in the object at `path` by its fixed reading, collecting the ranges.
void takeRanges(nlohmann::json& object, const std::string& path, std::vector<ProfileRange>& ranges,
                ConfigErrors& errors) {
    std::vector<std::string> drop;
    for (auto it = object.begin(); it != object.end(); ++it) {
        const std::string key = path.empty() ? it.key() : path + "." + it.key();
        if (it.value().is_object()) {
            takeRanges(it.value(), key, ranges, errors);
        } else if (it.value().is_array() &&
                   (key == "name" || findSlot(kProfileKeys, key).kind != SlotKind::None)) {
            // (An array on a key the profile lacks, or on a section, is left to the reader,
            // which names it as unknown or as not an object.)
            nlohmann::json fixed = readRange(key, it.value(), ranges, errors);
            if (fixed.is_null())
                drop.push_back(it.key());
            else
                it.value() = std::move(fixed);
        }
    }
    for (const auto& k : drop) object.erase(k);
}

// The file's "comments" object: each names a key of the profile and says why its value.
void takeComments(nlohmann::json& j, Profile& p, ConfigErrors& errors) {
    auto it = j.find("comments");
    if (it == j.end()) return;
    if (!it->is_object()) {
        errors.messages.push_back("key 'comments': expected an object of key: text");
    } else {
        for (auto c = it->begin(); c != it->end(); ++c) {
            if (!c->is_string())
                errors.messages.push_back("key 'comments." + c.key() + "': expected a string");
            else if (findSlot(kProfileKeys, c.key()).kind == SlotKind::None)
                errors.messages.push_back("key 'comments." + c.key() +
                                          "': names no key of the profile");
            else
                p.comments[c.key()] = c->get<std::string>();
        }
    }
    j.erase(it);
}

nlohmann::json::json_pointer pointerOf(const std::string& key) {
    std::string s = "/" + key;
    std::replace(s.begin(), s.end(), '.', '/');
    return nlohmann::json::json_pointer(s);
}

}  // namespace

Profile profileFromJson(const nlohmann::json& j, ConfigErrors& errors) {
    Profile p;
    nlohmann::json fixed = j;  // ranges read as their low ends, comments taken out
    std::vector<ProfileRange> ranges;
    if (fixed.is_object()) {
        takeComments(fixed, p, errors);
        takeRanges(fixed, "", ranges, errors);
    }
    ConfigReader r(fixed, "", errors);
    r.string("name", p.name);
    readKeys(r, kProfileKeys, p);
    r.finish();
    p.ranges = std::move(ranges);
    checkPairs(errors, p);
    return p;
}

nlohmann::json profileToJson(const Profile& p) {
    nlohmann::json j = writeKeys(kProfileKeys, p);
    j["name"] = p.name;
    for (const ProfileRange& r : p.ranges) {
        nlohmann::json& v = j[pointerOf(r.key)];
        if (!r.choices.empty())
            v = r.choices;
        else if (findSlot(kProfileKeys, r.key).kind == SlotKind::Integer)
            v = {std::lround(r.lo), std::lround(r.hi)};
        else
            v = {r.lo, r.hi};
    }
    if (!p.comments.empty()) j["comments"] = p.comments;
    return j;
}

Profile drawProfile(const Profile& p, std::uint64_t seed) {
    if (p.ranges.empty()) return p;
    Profile out = p;
    out.ranges.clear();
    Rng rng(seed);
    for (const ProfileRange& r : p.ranges) {
        const Slot<Profile> slot = findSlot(kProfileKeys, r.key);
        if (!r.choices.empty())
            slot.setChoice(out, r.choices[rng.below(r.choices.size())]);
        else if (slot.kind == SlotKind::Integer)
            slot.setNumber(out, rng.between(int(std::lround(r.lo)), int(std::lround(r.hi))));
        else
            slot.setNumber(out, rng.uniform(r.lo, r.hi));
    }
    return out;
}

std::vector<std::string> shippedProfileNames() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& f : std::filesystem::directory_iterator(resourcePath("profiles"), ec))
        if (f.path().extension() == ".json") names.push_back(f.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

Profile loadProfile(const std::string& nameOrPath) {
    std::filesystem::path path(nameOrPath);
    if (!std::filesystem::exists(path) && path.extension().empty() && !path.has_parent_path())
        path = resourcePath("profiles/" + nameOrPath + ".json");
    const nlohmann::json j = readJsonFile(path);
    ConfigErrors errors;
    Profile p = profileFromJson(j, errors);
    if (!errors.empty()) throw std::runtime_error(errors.join(path.string()));
    return p;
}

}  // namespace samuel::core
