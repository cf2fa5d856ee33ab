#pragma once
// Reads and writes automata as JSON (docs/formats.md): a named form for hand-written
// models and a compact integer form for large ones. Reading is a single streaming SAX
// pass, O(size of the file) plus the builder's O(m log d) sort; writing is O(n + m).

#include <iosfwd>
#include <string>

#include "des/core/automaton.h"
#include "des/support/error.h"

namespace des {

/// Reads one automaton; `file` names the source in error messages. Throws InputError
/// with the JSON pointer of the offending value, or "line L, column C" for bad syntax.
Automaton read_automaton_json(std::istream& in, const std::string& file);
/// As read_automaton_json; throws InputError(path, "", ...) when the file cannot be opened.
Automaton read_automaton_json_file(const std::string& path);

struct JsonWriteOptions {
  /// false: the compact form (states as integers, events by index). Automata without
  /// state names are always written in the compact form.
  bool state_names = true;
};

/// Writes `automaton` so that read_automaton_json gives it back unchanged: one
/// transition per line. Throws ModelError when a name is not valid UTF-8 (JSON cannot
/// carry it).
void write_automaton_json(std::ostream& out, const Automaton& automaton,
                          const JsonWriteOptions& options = {});

}  // namespace des
