#pragma once
// libFAUDES generator files (.gen): the native token format of libFAUDES 2.x, its
// legacy <cGenerator> wrapper and its XML variant, as summarised in
// docs/formats.md. Reading and writing are linear in the file size.

#include <iosfwd>
#include <string>

#include "des/core/automaton.h"

namespace des {

/// Reads one generator. `file` names the source in error messages; every error is an
/// InputError(file, "line N", reason).
///
/// States are numbered in increasing order of their libFAUDES index. Named states keep
/// their names; anonymous (numeric) states are named by their index ("1", "7"), so the
/// result has state names whenever it has states. Events that the file says nothing
/// about are Control::unspecified, except in a System (`ftype="System"`) or a legacy
/// <cGenerator>, where libFAUDES's default (uncontrollable) is made explicit.
/// The bare words true/false/inf are names here, whereas libFAUDES reads them as numbers.
Automaton read_gen(std::istream& in, const std::string& file);

/// Throws InputError(path, "", "cannot open") when the file cannot be read.
Automaton read_gen_file(const std::string& path);

/// Writes the native token format: <Generator name="...">, Alphabet (+C+ controllable,
/// +c+ declared uncontrollable, +o+ unobservable), States, TransRel, InitStates,
/// MarkedStates. States whose names are increasing decimal indices, and anonymous
/// states (as id + 1), are written as numbers; other names bare or quoted as needed.
/// read_gen gives back an equal automaton (anonymous states come back named "id+1").
/// Throws ModelError when an event or state name is empty or two states share a name.
void write_gen(std::ostream& out, const Automaton& automaton);

}  // namespace des
