#pragma once
// UMDES / DESUMA finite-state machine files (.fsm): the number of states, then per state
// its name, marking and transitions, each with its event's controllability (c/uc) and
// observability (o/uo), as summarised in docs/formats.md. Linear in the file size.

#include <iosfwd>
#include <string>

#include "des/core/automaton.h"

namespace des {

/// Reads one machine and names it `name`, as .fsm files carry no name. `file` names the
/// source in error messages; every error is an InputError(file, "line N", reason).
///
/// Fields are separated by tabs or spaces. The first state is the initial one. Events
/// come in order of first use, with the controllability and observability of their
/// transitions, which must agree for every transition of an event. Nondeterministic
/// machines read as they are.
Automaton read_fsm(std::istream& in, const std::string& file, std::string name = {});

/// Names the automaton by the file's name without folder and extension, as UltraDES
/// does. Throws InputError(path, "", "cannot open") when the file cannot be read.
Automaton read_fsm_file(const std::string& path);

/// Writes a machine, tab-separated, that read_fsm reads back equal except for the
/// automaton's name (which .fsm cannot hold), for the order of the states (the initial
/// state first, the others in their order) and of the events (first use), and for events
/// without declared controllability, which are written uncontrollable ("uc"), as
/// synthesis treats them. Anonymous states are named by their ids.
/// Throws ModelError naming the event or state when the automaton does not fit: an
/// event without transitions (.fsm declares events only on transitions), an empty name
/// or one with blanks or line breaks, two states of the same name, more than one initial
/// state, or states but no initial state.
void write_fsm(std::ostream& out, const Automaton& automaton);

}  // namespace des
