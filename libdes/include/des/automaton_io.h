#pragma once
// Automaton files chosen by extension: .json (des/automaton_json.h), .gen
// (des/gen_format.h) and, for writing only, .dot (des/dot_format.h). Writes are atomic:
// a temporary file in the target's directory renamed over the target. O(file size).

#include <string>

#include "des/automaton.h"
#include "des/automaton_json.h"

namespace des {

enum class AutomatonFileFormat { json, gen, dot, unknown };

/// The format named by the extension of `path` (".json", ".gen", ".dot", case-sensitive).
AutomatonFileFormat automaton_file_format(const std::string& path);

/// Reads an automaton by extension (.json or .gen); throws InputError otherwise.
Automaton read_automaton_file(const std::string& path);

/// Writes `automaton` as .json (with `options`), .gen or .dot, by extension. Either the
/// whole file appears under `path` or, on any error, nothing does (no partial output, no
/// stray temporary file). Throws InputError(path, "", reason) for an unknown extension
/// or a file-system error; errors of the writers themselves (ModelError,
/// ResourceLimit) pass through.
void write_automaton_file(const std::string& path, const Automaton& automaton,
                          const JsonWriteOptions& options = {});

}  // namespace des
