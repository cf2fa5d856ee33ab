#pragma once
// The settings of the symbolic (BDD) engine shared by its synthesis and its checks
// (docs/symbolic.md explains each choice and what it was measured to buy).

#include <cstddef>

namespace des {

/// Where each component's state bits go in the BDD variable order.
enum class VariableOrder {
  given,  // the components in input order (plants, then specifications)
  force,  // the FORCE heuristic: components sharing events next to each other
};

/// How reachability applies the per-event transition relations.
enum class ImageSchedule {
  breadth_first,  // one image of the frontier under every event per step
  chaining,       // each event's image is added at once, so later events see it
};

struct SymbolicOptions {
  VariableOrder order = VariableOrder::force;
  ImageSchedule schedule = ImageSchedule::chaining;
  /// BuDDy's dynamic reordering (sifting of whole components) when the table grows.
  bool reorder = false;
  /// Most BDD nodes (0: 2^25, under 1 GiB with the caches); beyond: ResourceLimit.
  std::size_t max_nodes = 0;
};

}  // namespace des
