// The checks and names both code generators start from (see codegen_common.h): one
// determinism check, O(n + m), and the stems of all names, O(their length) expected.

#include "codegen/codegen_common.h"

#include <cstdint>

#include "des/codegen/codegen.h"
#include "des/codegen/codegen_names.h"
#include "des/support/error.h"

namespace des::detail {

CodegenNames checked_codegen_names(const Automaton& supervisor) {
  require_deterministic(supervisor, "des codegen");
  // Enumeration constants are ints in C, and one more state (the "no state") is needed.
  constexpr std::uint64_t kLimit = INT32_MAX - 1;
  if (supervisor.num_states() >= kLimit || supervisor.num_transitions() >= kLimit ||
      supervisor.alphabet().size() >= kLimit)
    throw ModelError("des codegen: '" + supervisor.name() +
                     "' has too many states, events or transitions for generated tables");
  std::vector<std::string> events, states;
  events.reserve(supervisor.alphabet().size());
  for (const Event& e : supervisor.alphabet()) events.push_back(e.name);
  states.reserve(supervisor.num_states());
  for (StateId s = 0; s < supervisor.num_states(); ++s) states.push_back(supervisor.state_label(s));
  return {identifier_stems(events), identifier_stems(states)};
}

std::string generated_banner(const Automaton& supervisor, const std::string& open,
                             const std::string& close) {
  return open + " " + std::string(kGeneratedMarker) + " from supervisor " +
         quoted_for_comment(supervisor.name()) + ": " + std::to_string(supervisor.num_states()) +
         " states, " + std::to_string(supervisor.num_transitions()) + " transitions, " +
         std::to_string(supervisor.alphabet().size()) + " events. Regenerate rather than edit. " +
         close + "\n";
}

}  // namespace des::detail
