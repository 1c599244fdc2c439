#pragma once
/// The experiment file format: `*.experiment.json` read into the settings of settings.h (the
/// spec's defaults for omitted keys, errors with key paths) and written back.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "core/config_reader.h"
#include "core/learn/ga/settings.h"

namespace samuel::core {

/// Reads an experiment from JSON; relative seed paths resolve against baseDir, then the
/// resources folder. Problems go to errors with key paths.
Experiment experimentFromJson(const nlohmann::json& j, const std::filesystem::path& baseDir,
                              ConfigErrors& errors);
/// The fully resolved experiment as JSON (every key, profiles inline).
nlohmann::json experimentToJson(const Experiment& e);
/// experimentToJson() for a file in folder `dir`: seed paths relative to it, so the file and
/// its seeds move together (experimentFromJson() reads them relative to the file).
nlohmann::json experimentToJson(const Experiment& e, const std::filesystem::path& dir);
/// Loads an experiment file; throws std::runtime_error naming the file and every bad key.
Experiment loadExperiment(const std::filesystem::path& path);

}  // namespace samuel::core
