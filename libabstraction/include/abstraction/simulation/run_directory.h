#pragma once
// The directory des run writes, all or nothing through des::OutputDirectory, owned by
// its manifest run_manifest.json: for one follower its plant, specification, supervisor
// (JSON, and DOT with the labels each state disables), certification report, region
// map, both flights (CSV and JSON) and summary; for a team each follower's folder of
// those but the supervisor, then the modules or guards, team.json and the summary; and
// the figures python/plot_formation.py adds after the commit. O(size of the files).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/model/formation_model.h"
#include "abstraction/simulation/formation_run.h"
#include "abstraction/simulation/simulation.h"
#include "des/support/output_directory.h"

namespace abstraction {

/// The manifest by which des run (single or team) owns its output directory.
inline const std::string kRunManifest = "run_manifest.json";

/// How des run owns its directory: by kRunManifest or, in a directory written before
/// des run wrote one, by the names it wrote then for these followers (none: one
/// follower), figures included, so that such a directory is replaced too.
des::OutputOwnership run_ownership(const std::vector<std::string>& followers);

/// Stages a single follower's run and declares its figures; the caller commits.
void stage_run(des::OutputDirectory& output, const FormationModel& model, const FormationRun& run);

/// Stages the files every follower's folder holds, under `folder` ("" or "NAME/"):
/// plant, specification, the supervisor when given (JSON, and DOT with the labels each
/// state disables), certification report, region map (`labels` per region) and both
/// flights; not its summary.
void stage_follower_files(des::OutputDirectory& output, const std::string& folder, const FormationModel& model,
                          const des::Automaton& plant, const des::Automaton& spec,
                          const des::Automaton* supervisor, const std::vector<std::optional<Label>>& labels,
                          const SimulationResult& smoothed, const SimulationResult& unsmoothed);

/// Declares in `output`'s manifest the figures plot_formation.py draws after the commit:
/// a single run's, or with `followers`, each follower's in its folder and the team's.
void add_figures(des::OutputDirectory& output, const std::vector<std::string>& followers);

/// Stages `json`, indented, as `name`.
void stage_json(des::OutputDirectory& output, const std::string& name, const nlohmann::ordered_json& json);

/// A flight as CSV (.csv) or JSON (.json), by the extension of `path`, atomically.
/// Throws des::InputError for any other extension.
void write_simulation_file(const std::string& path, const FormationModel& model, const SimulationResult& result);

}  // namespace abstraction
