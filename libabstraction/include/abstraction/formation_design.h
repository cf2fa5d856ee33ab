#pragma once
// The paper's design chain for one scenario: certify the vertex tables (Theorems 1, 2,
// Corollary 2), abstract the partition into plant and formation specification, and
// take the supervisor from Ramadge-Wonham synthesis or from the rules of Fig. 3.
// O(regions) plus the synthesis over plant x spec.

#include <optional>
#include <vector>

#include "abstraction/abstraction_builder.h"
#include "abstraction/certification.h"
#include "abstraction/controller.h"
#include "abstraction/scenario.h"
#include "des/supcon.h"

namespace abstraction {

enum class SupervisorSource { synthesis, fig3 };

struct DesignOptions {
  /// Offer every label that is not structurally excluded, whatever its certificate.
  bool assume_certified = false;
  SupervisorSource source = SupervisorSource::synthesis;
  bool state_names = true;
};

/// The certified abstraction of a scenario: certificates, then plant and specification
/// over the labels they make available and the leader's forbidden regions.
struct ScenarioAbstraction {
  Certification certification;
  Abstraction abstraction;
};

struct FormationDesign : ScenarioAbstraction {
  des::Automaton supervisor;
  des::SupconStats synthesis;  // zeros for the Fig. 3 supervisor
};

/// Throws des::ModelError (from build_abstraction) when the formation is impossible.
/// `options.source` is not used.
ScenarioAbstraction abstract_scenario(const Scenario& scenario, const DesignOptions& options = {});
/// abstract_scenario, then the supervisor.
FormationDesign design_formation(const Scenario& scenario, const DesignOptions& options = {});

/// For each region, the label the controller applies when a run starts there (after the
/// region's detection and, in obstacle regions, Ob); nullopt in forbidden regions and
/// where the start has no rank. Leaves the controller reset.
std::vector<std::optional<Label>> entry_labels(const Abstraction& abstraction,
                                               const PolarPartition& partition,
                                               Controller& controller);

}  // namespace abstraction
