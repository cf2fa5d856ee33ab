// The directory of des run, see abstraction/simulation/run_directory.h.

#include "abstraction/simulation/run_directory.h"

#include <ostream>

#include <nlohmann/json.hpp>

#include "abstraction/certification/certification_report.h"
#include "des/io/automaton_io.h"
#include "des/io/dot_format.h"
#include "des/support/atomic_write.h"
#include "des/support/error.h"
#include "des/synthesis/control_data.h"

namespace abstraction {

namespace {

// What plot_formation.py writes (its docstring lists them); a change there must be made
// here too, or a second des run into the directory refuses the figures it does not know.
const char* const kFigures[] = {"paths.png", "follower_states.png", "control.png", "distance.png",
                                "label_map.png"};
const char* const kTeamFigures[] = {"team_paths.png", "team_separation.png", "team_labels.png"};

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void stage_json(des::OutputDirectory& output, const std::string& name, const nlohmann::ordered_json& json) {
  output.write(name, [&](std::ostream& out) { out << json.dump(2) << '\n'; });
}

des::OutputOwnership run_ownership(const std::vector<std::string>& followers) {
  // What des run wrote before its manifest; fixed, as those directories are.
  const char* const single[] = {"plant.json", "spec.json", "supervisor.json", "supervisor.dot",
                                "certification.json", "regions.json", "run.csv", "run.json",
                                "run_unsmoothed.csv", "summary.json"};
  const char* const member[] = {"plant.json", "spec.json", "certification.json", "regions.json",
                                "run.csv", "run.json", "run_unsmoothed.csv", "summary.json"};
  std::vector<std::string> names;
  const auto add = [&](const std::string& folder, const auto& files) {
    for (const char* file : files) names.push_back(folder + file);
  };
  if (followers.empty()) {
    add("", single);
    add("", kFigures);
  }
  for (std::size_t i = 0; i < followers.size(); ++i) {
    add(followers[i] + "/", member);
    add(followers[i] + "/", kFigures);
    names.push_back("supervisors/" + followers[i] + ".json");
    for (std::size_t j = i + 1; j < followers.size(); ++j)
      names.push_back("supervisors/" + followers[i] + "|" + followers[j] + ".json");
  }
  if (!followers.empty()) {
    add("", kTeamFigures);
    for (const char* file : {"guards.json", "team.json", "summary.json"}) names.push_back(file);
  }
  return des::OutputOwnership::manifest(kRunManifest, std::move(names));
}

void add_figures(des::OutputDirectory& output, const std::vector<std::string>& followers) {
  if (followers.empty()) {
    for (const char* figure : kFigures) output.add_later(figure);
    return;
  }
  for (const std::string& follower : followers)
    for (const char* figure : kFigures) output.add_later(follower + "/" + figure);
  for (const char* figure : kTeamFigures) output.add_later(figure);
}

void write_simulation_file(const std::string& path, const FormationModel& model, const SimulationResult& result) {
  if (ends_with(path, ".csv")) {
    des::write_file_atomically(path, [&](std::ostream& out) { write_simulation_csv(out, model.partition(), result); });
  } else if (ends_with(path, ".json")) {
    des::write_file_atomically(path, [&](std::ostream& out) { write_simulation_json(out, model, result); });
  } else {
    throw des::InputError(path, "", "unknown file extension (expected .csv or .json)");
  }
}

void stage_follower_files(des::OutputDirectory& output, const std::string& folder, const FormationModel& model,
                          const des::Automaton& plant, const des::Automaton& spec,
                          const des::Automaton* supervisor, const std::vector<std::optional<Label>>& labels,
                          const SimulationResult& smoothed, const SimulationResult& unsmoothed) {
  des::write_automaton_file(output.stage(folder + "plant.json"), plant);
  des::write_automaton_file(output.stage(folder + "spec.json"), spec);
  if (supervisor) {
    des::write_automaton_file(output.stage(folder + "supervisor.json"), *supervisor);
    const des::ControlData data = des::control_data({&plant}, *supervisor);
    des::DotOptions dot;
    dot.disabled = &data.disabled;
    output.write(folder + "supervisor.dot", [&](std::ostream& out) { des::write_dot(out, *supervisor, dot); });
  }
  stage_json(output, folder + "certification.json", certification_report(model.partition(), model.certification()));
  stage_json(output, folder + "regions.json", region_map(model, labels));
  write_simulation_file(output.stage(folder + "run.csv"), model, smoothed);
  write_simulation_file(output.stage(folder + "run.json"), model, smoothed);
  write_simulation_file(output.stage(folder + "run_unsmoothed.csv"), model, unsmoothed);
}

void stage_run(des::OutputDirectory& output, const FormationModel& model, const FormationRun& run) {
  stage_follower_files(output, "", model, model.plant(), model.abstraction().spec, &run.design.supervisor,
                       run.entry_labels, run.smoothed, run.unsmoothed);
  stage_json(output, "summary.json", to_json(model, run));
  add_figures(output, {});
}

}  // namespace abstraction
