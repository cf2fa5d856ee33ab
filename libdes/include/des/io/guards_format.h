#pragma once
// The files of a symbolic supervisor (docs/formats.md, "Guards"): its guards and state
// set as one shared node list in JSON, and the same diagram as Graphviz DOT. O(nodes +
// component states).

#include <iosfwd>
#include <vector>

#include "des/core/automaton.h"
#include "des/symbolic/symbolic_supervisor.h"

namespace des {

/// `components` are the automata the supervisor was synthesised from (their state names
/// go into the file).
void write_guards_json(std::ostream& out, const SymbolicSupervisor& supervisor,
                       const std::vector<const Automaton*>& components);

/// One graph: a root per guard (and one for the supervisor's states) labelled with its
/// event, nodes labelled component.bit, low edges dashed.
void write_guards_dot(std::ostream& out, const SymbolicSupervisor& supervisor);

}  // namespace des
