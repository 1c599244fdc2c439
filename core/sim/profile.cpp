// Simulation profiles: read and written through one key table.
#include "core/sim/profile.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/config_keys.h"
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

void checkRing(ConfigErrors& errors, const char* key, const RangeSensorModel& m) {
    if (m.reflectanceMin > m.reflectanceMax)
        errors.messages.push_back(std::string("key '") + key +
                                  ".reflectance_min': must not exceed reflectance_max");
}

}  // namespace

Profile profileFromJson(const nlohmann::json& j, ConfigErrors& errors) {
    Profile p;
    ConfigReader r(j, "", errors);
    r.string("name", p.name);
    readKeys(r, kProfileKeys, p);
    checkRing(errors, "sonar", p.sonar);
    checkRing(errors, "ir", p.ir);
    if (p.delay + p.delayJitter > 0.95)
        errors.messages.push_back("key 'link.delay_s': delay plus jitter must stay below 0.95 s");
    return p;
}

nlohmann::json profileToJson(const Profile& p) {
    nlohmann::json j = writeKeys(kProfileKeys, p);
    j["name"] = p.name;
    return j;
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
