#pragma once
// Automaton files chosen by extension: .json (des/io/automaton_json.h), .gen
// (des/io/gen_format.h), TCT's .ads (des/io/ads_format.h), UMDES's .fsm
// (des/io/fsm_format.h) and, for writing only, .dot (des/io/dot_format.h); streams such as
// standard input in a named or sniffed format. Writes to files are atomic: a temporary
// file in the target's directory renamed over the target. O(file size).

#include <iosfwd>
#include <string>
#include <string_view>

#include "des/core/automaton.h"
#include "des/io/automaton_json.h"

namespace des {

enum class AutomatonFileFormat { json, gen, ads, fsm, dot, unknown };

/// The format named by the extension of `path` (".json", ".gen", ".ads", ".fsm", ".dot",
/// case-sensitive).
AutomatonFileFormat automaton_file_format(const std::string& path);

/// Reads an automaton by extension (.json, .gen, .ads or .fsm); throws InputError
/// otherwise. An .fsm automaton is named by the file's stem (read_fsm_file).
Automaton read_automaton_file(const std::string& path);

/// The format of automaton text by its content: json when its first character after
/// blanks (and a UTF-8 byte order mark) is '{', gen otherwise: .ads and .fsm streams
/// must be named.
AutomatonFileFormat sniff_automaton_format(std::string_view text);

/// Reads one automaton from `in` as `format` (json, gen, ads or fsm; an fsm one is
/// unnamed) or, when `format` is unknown, as the format sniff_automaton_format finds in
/// the whole stream. `file` names the source in error messages (e.g. "<stdin>"). Throws
/// InputError for dot.
Automaton read_automaton(std::istream& in, const std::string& file,
                         AutomatonFileFormat format = AutomatonFileFormat::unknown);

/// Writes `automaton` to `out` as json (with `options`), gen, ads, fsm or dot; throws
/// std::invalid_argument for unknown.
void write_automaton(std::ostream& out, const Automaton& automaton, AutomatonFileFormat format,
                     const JsonWriteOptions& options = {});

/// Writes `automaton` as .json (with `options`), .gen, .ads, .fsm or .dot, by extension. Either the
/// whole file appears under `path` or, on any error, nothing does (no partial output, no
/// stray temporary file). Throws InputError(path, "", reason) for an unknown extension
/// or a file-system error; errors of the writers themselves (ModelError,
/// ResourceLimit) pass through.
void write_automaton_file(const std::string& path, const Automaton& automaton,
                          const JsonWriteOptions& options = {});

}  // namespace des
