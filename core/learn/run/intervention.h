#pragma once
/// Human interventions in a run (the paper's future work: "modifying the rule sets during
/// evolution through human interaction"). Each is recorded in the run directory
/// (interventions.json) and in the checkpoint, and applied at the start of its generation,
/// before that generation is evaluated; a run replayed with the same interventions
/// (`samuel learn --interventions FILE`) gives the same results.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace samuel::core {

/// One edited rule set put into a run.
struct Intervention {
    int generation = 0;  ///< applied before this generation is evaluated
    /// "replace": takes the place of member `member` of that generation;
    /// "add": joins that generation as one more member (the next is bred at the usual size).
    std::string mode = "replace";
    int member = 0;
    std::string source;  ///< what was edited (a member's name, a file), for the record
    std::string text;    ///< the rule set, in the text format
    bool operator==(const Intervention&) const = default;
};

nlohmann::json interventionsToJson(const std::vector<Intervention>& list);
/// Reads a list; a bad entry throws std::runtime_error naming `where`, the entry and the key
/// (e.g. "interventions.json: entry 2: 'generation' must be a whole number >= 0"); a rule
/// text that does not parse names its line and column.
std::vector<Intervention> interventionsFromJson(const nlohmann::json& j, const std::string& where);
/// Reads interventions.json (or any file of that form).
std::vector<Intervention> loadInterventions(const std::filesystem::path& path);

struct Member;
/// Puts the intervention's rule set into `population` (the generation about to be evaluated):
/// a fresh member born in that generation, origin "edited <source>". Throws
/// std::runtime_error when a replaced member does not exist.
void applyIntervention(std::vector<Member>& population, const Intervention& iv);

}  // namespace samuel::core
