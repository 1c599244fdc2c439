#include "sim/profile.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "resources.h"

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

void readRing(ConfigReader& parent, const char* key, RangeSensorModel& m) {
    ConfigReader r(parent.object(key), parent.pathOf(key), parent.errors());
    r.choice("model", m.model, {"ray", "beam"});
    r.number("beam_width_deg", m.beamWidth, 0.0, 90.0);
    r.integer("beam_rays", m.beamRays, 1, 64);
    r.number("specular_cutoff_deg", m.specularCutoff, 0.0, 90.0);
    r.number("noise_sd_in", m.noiseSd, 0.0, 100.0);
    r.number("noise_fraction", m.noiseFraction, 0.0, 1.0);
    r.number("dropout", m.dropout, 0.0, 1.0);
    r.number("reflectance_min", m.reflectanceMin, 0.05, 4.0);
    r.number("reflectance_max", m.reflectanceMax, 0.05, 4.0);
    r.number("wall_reflectance", m.wallReflectance, 0.05, 4.0);
    if (m.reflectanceMin > m.reflectanceMax)
        parent.errors().messages.push_back("key '" + parent.pathOf(key) +
                                           ".reflectance_min': must not exceed reflectance_max");
}

nlohmann::json ringToJson(const RangeSensorModel& m) {
    return {{"model", m.model},
            {"beam_width_deg", m.beamWidth},
            {"beam_rays", m.beamRays},
            {"specular_cutoff_deg", m.specularCutoff},
            {"noise_sd_in", m.noiseSd},
            {"noise_fraction", m.noiseFraction},
            {"dropout", m.dropout},
            {"reflectance_min", m.reflectanceMin},
            {"reflectance_max", m.reflectanceMax},
            {"wall_reflectance", m.wallReflectance}};
}

}  // namespace

Profile profileFromJson(const nlohmann::json& j, ConfigErrors& errors) {
    Profile p;
    ConfigReader r(j, "", errors);
    r.string("name", p.name);
    readRing(r, "sonar", p.sonar);
    readRing(r, "ir", p.ir);
    {
        ConfigReader t(r.object("tactile"), "tactile", errors);
        t.number("force_threshold_n", p.tactileForceThreshold, 0.0, 1000.0);
    }
    {
        ConfigReader d(r.object("drive"), "drive", errors);
        d.number("mass_kg", p.robotMass, 1.0, 1000.0);
        d.number("slip_max", p.slipMax, 0.0, 0.9);
        d.number("turn_slip_max", p.turnSlipMax, 0.0, 0.9);
        d.number("odometry_drift_sd_deg", p.odometryDriftSd, 0.0, 45.0);
        d.number("odometry_scale_sd", p.odometryScaleSd, 0.0, 0.5);
        d.number("accel_limit_in_s2", p.accelLimit, 0.0, 1000.0);
        d.number("turn_accel_limit_deg_s2", p.turnAccelLimit, 0.0, 10000.0);
    }
    {
        ConfigReader l(r.object("link"), "link", errors);
        l.number("delay_s", p.delay, 0.0, 0.9);
        l.number("jitter_s", p.delayJitter, 0.0, 0.9);
        l.number("loss", p.linkLoss, 0.0, 0.5);
    }
    {
        ConfigReader s(r.object("physics"), "physics", errors);
        s.number("substep_s", p.substep, 0.01, 0.5);
    }
    if (p.delay + p.delayJitter > 0.95)
        errors.messages.push_back("key 'link.delay_s': delay plus jitter must stay below 0.95 s");
    return p;
}

nlohmann::json profileToJson(const Profile& p) {
    return {{"name", p.name},
            {"sonar", ringToJson(p.sonar)},
            {"ir", ringToJson(p.ir)},
            {"tactile", {{"force_threshold_n", p.tactileForceThreshold}}},
            {"drive",
             {{"mass_kg", p.robotMass},
              {"slip_max", p.slipMax},
              {"turn_slip_max", p.turnSlipMax},
              {"odometry_drift_sd_deg", p.odometryDriftSd},
              {"odometry_scale_sd", p.odometryScaleSd},
              {"accel_limit_in_s2", p.accelLimit},
              {"turn_accel_limit_deg_s2", p.turnAccelLimit}}},
            {"link", {{"delay_s", p.delay}, {"jitter_s", p.delayJitter}, {"loss", p.linkLoss}}},
            {"physics", {{"substep_s", p.substep}}}};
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
