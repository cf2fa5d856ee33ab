#pragma once
// A reduced ordered binary decision diagram as plain data, independent of the BDD
// package that built it: each node tests one bit of one component's local state. The
// symbolic engine exports its supervisors in this form, so that they can be written,
// read back and executed without the package. Evaluation walks one path: O(bits).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "des/core/alphabet.h"

namespace des {

struct DecisionDiagram {
  /// Bit `bit` of component `component`'s local state id (bit 0: least significant).
  struct Variable {
    std::size_t component;
    unsigned bit;
  };
  /// Node ids: 0 is false, 1 is true, n + 2 is nodes[n].
  struct Node {
    std::uint32_t variable;  // index into `variables`
    std::uint32_t low, high;
  };
  static constexpr std::uint32_t kFalse = 0, kTrue = 1;

  /// In the order of the diagram, top first.
  std::vector<Variable> variables;
  /// Children before their parents; shared between all roots.
  std::vector<Node> nodes;

  /// Whether the composed state with these local states (one per component) is in the
  /// set that `root` stands for.
  bool contains(std::uint32_t root, const StateId* local_states) const {
    while (root > kTrue) {
      const Node& node = nodes[root - 2];
      const Variable& v = variables[node.variable];
      root = (local_states[v.component] >> v.bit) & 1u ? node.high : node.low;
    }
    return root == kTrue;
  }
};

}  // namespace des
