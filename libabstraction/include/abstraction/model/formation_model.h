#pragma once
// One scenario's formation model (Karimoddini et al., Sections II-V), computed once: the
// partition, control tables and mission of the scenario, their certificates, the leader's
// forbidden and obstacle regions, the target ring, the plant and specification over them
// and the plant's event ids. Every later stage (synthesis, controller, detector,
// simulation, summary, verifier) reads these facts from here. O(regions) to build, plus
// the certification.

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/certification/certification.h"
#include "abstraction/model/event_naming.h"
#include "abstraction/model/plant_builder.h"
#include "abstraction/model/scenario.h"
#include "des/core/automaton.h"

namespace abstraction {

struct ModelOptions {
  /// Offer every label that is not structurally excluded, whatever its certificate.
  bool assume_certified = false;
  /// Name the plant's states (off for very large partitions).
  bool state_names = true;
};

/// The scenario's certificates (Theorems 1, 2, Corollary 2), every label assumed
/// certified when options.assume_certified.
Certification certify_scenario(const Scenario& scenario, const ModelOptions& options = {});

class FormationModel {
 public:
  /// Certifies the scenario, locates the leader's regions and builds plant and
  /// specification. Throws des::ModelError when the formation is impossible.
  explicit FormationModel(Scenario scenario, const ModelOptions& options = {});

  /// The model of a plant built before (read from `plant_file`), which is neither
  /// rebuilt nor re-certified: its layout is read off the plant, which must be this
  /// scenario's abstraction (the same events, one decision state per region the leader
  /// leaves free, the moves of the partition, the hold states of the target ring
  /// marked). `certification` is kept when given (the verifier needs it). Throws
  /// des::InputError naming the file and the first state that differs.
  FormationModel(Scenario scenario, des::Automaton plant, const std::string& plant_file,
                 std::optional<Certification> certification = std::nullopt);

  const Scenario& scenario() const { return scenario_; }
  const PolarPartition& partition() const { return scenario_.partition; }
  const FormationEvents& events() const { return events_; }
  const Abstraction& abstraction() const { return abstraction_; }
  const des::Automaton& plant() const { return abstraction_.plant; }
  /// Throws std::logic_error for a model of a given plant built without certificates.
  const Certification& certification() const;
  bool certified() const { return certification_.has_value(); }

  bool forbidden(RegionId id) const { return abstraction_.forbidden[id] != 0; }
  bool obstacle(RegionId id) const { return abstraction_.obstacle[id] != 0; }
  bool in_target(RegionId id) const { return abstraction_.target[id] != 0; }
  std::string event_name(des::EventId event) const { return events_.name(partition(), event); }

 private:
  Scenario scenario_;
  std::optional<Certification> certification_;
  Abstraction abstraction_;
  FormationEvents events_;
};

/// The line des abstract prints: "regions", "labels_available", "labels_failed",
/// "worst_margin" (null when no label is certified), "max_disturbance_mps" (robust
/// certification only), "forbidden_regions", "obstacle_regions", "plant_states",
/// "plant_transitions", "spec_states".
nlohmann::ordered_json abstraction_line(const FormationModel& model);

}  // namespace abstraction
