#pragma once
// Graphviz DOT drawing of an automaton (https://graphviz.org/doc/info/lang.html), for
// small graphs: one node per state, parallel transitions merged. O(n + m log d).

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "des/core/automaton.h"

namespace des {

struct DotOptions {
  /// Optional control data: per state, disabled controllable events, drawn as a note
  /// (an xlabel) next to the state. Must have one entry per state.
  const std::vector<std::vector<EventId>>* disabled = nullptr;
  /// 0 = no limit; else throw ResourceLimit when larger (DOT is for small graphs).
  std::size_t max_states = 0;
};

/// Writes `digraph` with rankdir=LR, an invisible start node pointing at each initial
/// state, marked states as double circles. Transitions between the same pair of states
/// with the same style share one edge whose label lists the events. Uncontrollable
/// events are dashed; when the alphabet declares no controllability at all, every edge
/// is solid, otherwise unspecified events count as uncontrollable (as in synthesis).
/// Throws ModelError when `disabled` does not fit the automaton.
void write_dot(std::ostream& out, const Automaton& automaton, const DotOptions& options = {});

/// A DOT double-quoted string. Backslashes are doubled so that label escapes such as \N
/// or \l cannot be triggered by a name.
std::string dot_quoted(std::string_view text);

}  // namespace des
