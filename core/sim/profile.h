#pragma once
/// Simulation profiles (spec §8): named simulator settings, loaded from JSON.

#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/config_reader.h"

namespace samuel::core {

/// Sensor model of one ring (sonar or IR).
struct RangeSensorModel {
    std::string model = "ray";     ///< "ray" or "beam"
    double beamWidth = 22.5;       ///< cone width, deg (beam model)
    int beamRays = 5;              ///< rays sampled across the cone (beam model)
    double specularCutoff = 90.0;  ///< incidence above this (deg) returns no echo; 90 = never
    double noiseSd = 0.0;          ///< Gaussian range noise, in
    double noiseFraction = 0.0;    ///< Gaussian noise proportional to range (sd / range)
    double dropout = 0.0;          ///< chance that a reading is lost (reads the maximum)
    double reflectanceMin = 1.0;   ///< per-box reflectance drawn in [min, max] (IR)
    double reflectanceMax = 1.0;
    double wallReflectance = 1.0;  ///< reflectance of the walls (IR)
};

/// A key drawn once per episode (spec §8): a numeric key's interval or a choice key's list.
struct ProfileRange {
    std::string key;                   ///< dotted path, e.g. "sonar.noise_sd_in"
    double lo = 0, hi = 0;             ///< the interval of a numeric key, drawn uniformly
    std::vector<std::string> choices;  ///< the choices of a choice key, equally likely
    bool operator==(const ProfileRange&) const = default;
};

/// A named set of simulator settings.
struct Profile {
    std::string name = "paper";
    RangeSensorModel sonar;
    RangeSensorModel ir;
    double tactileForceThreshold = 0.0;  ///< N; 0 = any contact fires
    double robotMass = 60.0;             ///< kg, for contact forces
    double slipMax = 0.0;                ///< per-step wheel slip drawn in [0, slipMax]
    double turnSlipMax = 0.0;            ///< per-step turn slip drawn in [0, turnSlipMax]
    double odometryDriftSd = 0.0;        ///< deg of heading error per step, sd
    double odometryScaleSd = 0.0;        ///< relative distance error per step, sd
    double accelLimit = 0.0;             ///< in/s^2; 0 = unlimited
    double turnAccelLimit = 0.0;         ///< deg/s^2; 0 = unlimited
    double delay = 0.0;                  ///< sensing-to-action delay, s
    double delayJitter = 0.0;            ///< delay drawn uniformly in delay +- jitter
    double linkLoss = 0.0;  ///< chance that a message on the robot link is lost (samuel-robotd)
    double substep = 0.25;  ///< physics sub-step, s
    /// Keys drawn per episode; the fields above then hold each range's low end (first choice).
    std::vector<ProfileRange> ranges;
    /// The file's "comments": dotted key -> the physical fact behind its value.
    std::map<std::string, std::string> comments;

    /// True when some key is drawn per episode.
    bool ranged() const { return !ranges.empty(); }

    /// True when no knob adds randomness (the episode needs no noise stream).
    bool deterministic() const;
    /// True when odometry is the true motion (no slip, drift or scale error).
    bool perfectOdometry() const {
        return slipMax == 0 && turnSlipMax == 0 && odometryDriftSd == 0 && odometryScaleSd == 0;
    }
};

/// Reads a profile from parsed JSON; problems go to errors with key paths.
Profile profileFromJson(const nlohmann::json& j, ConfigErrors& errors);
/// The profile as JSON (every key).
nlohmann::json profileToJson(const Profile& p);

/// The fixed profile one episode plays: every ranged key drawn from `seed` (uniform in its
/// interval, or one of its choices), in the order of p.ranges. A fixed profile is returned as is.
Profile drawProfile(const Profile& p, std::uint64_t seed);

/// Loads a profile by name (a file in resources/profiles/) or path.
/// Throws std::runtime_error naming the file and key on any problem.
Profile loadProfile(const std::string& nameOrPath);

/// The names loadProfile() finds in resources/profiles/, sorted.
std::vector<std::string> shippedProfileNames();

}  // namespace samuel::core
