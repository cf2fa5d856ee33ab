// The C99 module of a deterministic supervisor (see des/codegen/codegen.h): enumerations of
// events and states, the transitions as constant CSR tables, and init, is_enabled, step
// and is_marked. Generation O(n + m + names); a generated step costs O(log out-degree).

#include <cstdint>
#include <string>

#include "codegen/codegen_common.h"
#include "des/codegen/codegen.h"
#include "des/codegen/codegen_names.h"

namespace des {

namespace {

std::string header(const Automaton& a, const std::string& p, const detail::CodegenNames& names) {
  const std::string guard = [&] {
    std::string g;
    for (char c : p) g += c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
    return g + "_H";
  }();
  std::string out = detail::generated_banner(a, "/*", "*/");
  out += "#ifndef " + guard + "\n#define " + guard + "\n\n";
  out += "#include <stdbool.h>\n#include <stdint.h>\n\n";
  out += "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  out += "/* The events, numbered as in the supervisor's alphabet. */\ntypedef enum {\n";
  for (EventId e = 0; e < a.alphabet().size(); ++e)
    out += "  " + p + "_EVENT_" + names.events[e] + " = " + std::to_string(e) + ", /* " +
           quoted_for_comment(a.alphabet()[e].name) + " */\n";
  out += "  " + p + "_NUM_EVENTS = " + std::to_string(a.alphabet().size()) +
         " /* not an event: their number */\n} " + p + "_event;\n\n";
  out += "/* The states, numbered as in the supervisor. */\ntypedef enum {\n";
  for (StateId s = 0; s < a.num_states(); ++s)
    out += "  " + p + "_STATE_" + names.states[s] + " = " + std::to_string(s) + ", /* " +
           quoted_for_comment(a.state_label(s)) + " */\n";
  out += "  " + p + "_NO_STATE = " + std::to_string(a.num_states()) +
         " /* not a state: where a supervisor without initial state stays */\n} " + p +
         "_state_id;\n\n";
  out += "/* Set by " + p + "_init, changed only by " + p + "_step. */\ntypedef struct {\n  " + p +
         "_state_id current;\n} " + p + "_state;\n\n";
  out += "/* Puts `state` in the initial state. */\nvoid " + p + "_init(" + p + "_state* state);\n";
  out += "/* Whether the supervisor allows `event` in `state`; false for an id that is no\n"
         "   event. */\n";
  out += "bool " + p + "_is_enabled(const " + p + "_state* state, " + p + "_event event);\n";
  out += "/* Takes `event` if it is enabled; otherwise returns false and leaves `state` as\n"
         "   it was. */\n";
  out += "bool " + p + "_step(" + p + "_state* state, " + p + "_event event);\n";
  out += "/* Whether `state` is a marked state (a completed task). */\n";
  out += "bool " + p + "_is_marked(const " + p + "_state* state);\n\n";
  out += "#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
  return out;
}

std::string source(const Automaton& a, const std::string& p) {
  const StateId n = a.num_states();
  const std::size_t m = a.num_transitions();
  std::vector<std::uint64_t> offsets(a.offsets());
  offsets.push_back(m);  // the empty row of the no-state
  std::vector<EventId> events;
  std::vector<StateId> targets;
  events.reserve(m);
  targets.reserve(m);
  for (const Transition& t : a.transitions()) {
    events.push_back(t.event);
    targets.push_back(t.target);
  }
  std::vector<unsigned> marked_bits((n + 1 + 7) / 8);
  for (StateId s = 0; s < n; ++s)
    if (a.is_marked(s)) marked_bits[s / 8] |= 1u << (s % 8);
  const std::string initial =
      a.initial_state() == kNoState ? p + "_NO_STATE" : std::to_string(a.initial_state());

  std::string out = detail::generated_banner(a, "/*", "*/");
  out += "#include \"" + p + ".h\"\n\n";
  out += "/* The transitions of state s are entries offsets[s] to offsets[s + 1] - 1 of events[]\n"
         "   and targets[], sorted by event; the last row, of the no-state, is empty. A step\n"
         "   bisects its row: the tables stay linear in the transitions, where a dense state x\n"
         "   event table would take states x events entries, and rows are short, so a step is\n"
         "   a few comparisons. */\n";
  out += "static const " + std::string(c_unsigned_type(m)) + " " + p + "_offsets[" +
         std::to_string(n + 2) + "] = {\n";
  append_c_values(out, offsets);
  out += "};\nstatic const " + std::string(c_unsigned_type(a.alphabet().size())) + " " + p +
         "_events[" + std::to_string(m == 0 ? 1 : m) + "] = {\n";
  append_c_values(out, events);
  out += "};\nstatic const " + std::string(c_unsigned_type(n)) + " " + p + "_targets[" +
         std::to_string(m == 0 ? 1 : m) + "] = {\n";
  append_c_values(out, targets);
  out += "};\n/* Bit s % 8 of byte s / 8: state s is marked. */\nstatic const uint8_t " + p +
         "_marked[" + std::to_string(marked_bits.size()) + "] = {\n";
  append_c_values(out, marked_bits);
  out += "};\n\n";
  // An id outside the enumeration matches no stored event, so it needs no check of its own.
  out += "/* The position of `event` in the row of `state`, or UINT32_MAX. */\n";
  out += "static uint32_t " + p + "_find(uint32_t state, uint32_t event) {\n";
  out += "  uint32_t low = " + p + "_offsets[state];\n";
  out += "  const uint32_t end = " + p + "_offsets[state + 1u];\n  uint32_t high = end;\n";
  out += "  while (low < high) {\n    const uint32_t mid = low + (high - low) / 2u;\n";
  out += "    if ((uint32_t)" + p + "_events[mid] < event)\n      low = mid + 1u;\n";
  out += "    else\n      high = mid;\n  }\n";
  out += "  return low < end && (uint32_t)" + p + "_events[low] == event ? low : UINT32_MAX;\n";
  out += "}\n\n";
  out += "void " + p + "_init(" + p + "_state* state) {\n  state->current = (" + p + "_state_id)" +
         initial + ";\n}\n\n";
  out += "bool " + p + "_is_enabled(const " + p + "_state* state, " + p + "_event event) {\n";
  out += "  return " + p + "_find((uint32_t)state->current, (uint32_t)event) != UINT32_MAX;\n}\n\n";
  out += "bool " + p + "_step(" + p + "_state* state, " + p + "_event event) {\n";
  out += "  const uint32_t at = " + p + "_find((uint32_t)state->current, (uint32_t)event);\n";
  out += "  if (at == UINT32_MAX) return false;\n";
  out += "  state->current = (" + p + "_state_id)" + p + "_targets[at];\n  return true;\n}\n\n";
  out += "bool " + p + "_is_marked(const " + p + "_state* state) {\n";
  out += "  const uint32_t s = (uint32_t)state->current;\n";
  out += "  return ((" + p + "_marked[s / 8u] >> (s % 8u)) & 1u) != 0u;\n}\n";
  return out;
}

}  // namespace

const char* c_unsigned_type(std::uint64_t max_value) {
  return max_value <= UINT8_MAX ? "uint8_t" : max_value <= UINT16_MAX ? "uint16_t" : "uint32_t";
}

std::vector<GeneratedFile> generate_c(const Automaton& supervisor, const std::string& prefix) {
  const detail::CodegenNames names = detail::checked_codegen_names(supervisor);
  return {{prefix + ".h", header(supervisor, prefix, names)},
          {prefix + ".c", source(supervisor, prefix)}};
}

}  // namespace des
