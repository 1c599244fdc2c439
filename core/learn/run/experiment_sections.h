#pragma once
/// The optional sections of an experiment file, each read and written by its key table:
/// `reference` (the reference learner), `polish` (SAMUEL's Lamarckian polish) and `keep` (the
/// best kept, keep.h).
#include <nlohmann/json_fwd.hpp>

#include "core/learn/ga/settings.h"

namespace samuel::core {

class ConfigReader;

/// Reads the `reference` section into s; problems go to parent's errors.
void readReference(ConfigReader& parent, ReferenceSettings& s);
/// The `reference` section as written.
nlohmann::json referenceToJson(const ReferenceSettings& s);
/// Reads the `polish` section into s; problems go to parent's errors.
void readLamarck(ConfigReader& parent, LamarckSettings& s);
/// The `polish` section as written.
nlohmann::json lamarckToJson(const LamarckSettings& s);
/// Reads the `keep` section into s; problems go to parent's errors.
void readKeep(ConfigReader& parent, KeepSettings& s);
/// The `keep` section as written.
nlohmann::json keepToJson(const KeepSettings& s);

}  // namespace samuel::core
