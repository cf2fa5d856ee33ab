#pragma once
// TCT's ASCII description files (.ads, Wonham's TCT): a name, a state count, marker
// states, vocal states and transitions between numbered states on numbered events, odd
// numbers controllable, as summarised in docs/formats.md. Linear in the file size plus
// the state count the file declares.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "des/core/automaton.h"

namespace des {

/// TCT's own bounds on a description: states 0 .. size - 1 with size at most 2000000,
/// events numbered 0 .. 9999.
inline constexpr std::uint64_t kAdsMaxStates = 2'000'000;
inline constexpr std::uint64_t kAdsMaxEvent = 9'999;

/// Reads one description. `file` names the source in error messages; every error is an
/// InputError(file, "line N", reason). Lines and the text after a '#' are comments.
///
/// States are named by their numbers ("0", "1", ...) and state 0 is initial (when there
/// are states). Events are named by their numbers ("11") and ordered by number; odd
/// numbers are controllable, even ones uncontrollable, and all are observable. A file
/// that lists vocal states is refused, as automata here have no state outputs.
Automaton read_ads(std::istream& in, const std::string& file);

/// Throws InputError(path, "", "cannot open") when the file cannot be read.
Automaton read_ads_file(const std::string& path);

/// Writes a description that read_ads reads back equal, except that states lose their
/// names and are numbered with the initial state first (0), the others in their order;
/// and that events without declared controllability come back declared by parity.
/// Throws ModelError naming the event or state when the automaton does not fit TCT: an
/// event name that is not a number up to 9999 in plain decimal, a controllable event with
/// an even number or an uncontrollable one with an odd number, an unobservable event, an
/// event without transitions (.ads lists only the events of transitions), more than one
/// initial state, states but no initial state, more than kAdsMaxStates states, or a name
/// that does not fit on its line.
void write_ads(std::ostream& out, const Automaton& automaton);

}  // namespace des
