#pragma once
// Synthesis problem files (docs/formats.md): plant and specification components given
// as .json/.gen paths relative to the problem file or as inline JSON automata, plus
// controllable events, forbidden plant states and options. O(size of all inputs).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "des/core/automaton.h"
#include "des/core/composition.h"

namespace des {

struct SynthesisProblem {
  std::string name;
  std::vector<Automaton> plants, specs;
  /// When present, exactly these events are controllable.
  std::optional<std::vector<std::string>> controllable;
  /// The "forbidden" patterns resolved: component indices into `plants`, state ids.
  std::vector<ForbiddenStates> forbidden;
  bool closed = false, minimize = false;
  /// 0 = no limit.
  std::size_t max_states = 0;
};

/// Reads a problem file and every component it names. Errors in the problem file are
/// InputError(path, json_pointer, reason); errors inside a component file name that
/// file; errors inside an inline component carry the full pointer ("/plant/2/events/0").
SynthesisProblem read_synthesis_problem_file(const std::string& path);

/// The "forbidden" patterns of a problem file, given as JSON (an array of objects mapping
/// plant component names to state names), resolved against `plants`; InputError(source,
/// json_pointer, reason) for a pattern that names no component or state, or one of two
/// components of the same name.
std::vector<ForbiddenStates> read_forbidden_states(const nlohmann::json& patterns,
                                                   const std::vector<Automaton>& plants,
                                                   const std::string& source);

/// Adds components given beside the problem file (des synth --plant and --spec, the
/// Python module's plants= and specs=) after its own. InputError(source, "/forbidden/i",
/// ...) when an added plant has the name of a component a forbidden pattern names, since
/// the pattern would then be ambiguous.
void add_components(SynthesisProblem& problem, std::vector<Automaton> plants,
                    std::vector<Automaton> specs, const std::string& source);

}  // namespace des
