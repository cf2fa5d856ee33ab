// The IEC 61131-3 Structured Text function block of a deterministic supervisor (see
// des/codegen/codegen.h): enumerations of events and states and one CASE over the event input
// whose branches list that event's transitions. Generation O(n + m + names).

#include <string>
#include <vector>

#include "codegen/codegen_common.h"
#include "des/codegen/codegen.h"
#include "des/codegen/codegen_names.h"

namespace des {

namespace {

// The 2nd edition has neither methods nor enumerations with values; keeping to it lets
// the block load into most PLC tools, at the price of one event per call.
const char* const kDialect =
    "(* IEC 61131-3 Structured Text, 2nd edition: enumerated types without values and a\n"
    "   plain FUNCTION_BLOCK; call it once per event (or with NO_EVENT to read it). *)\n";

std::string truth(bool value) { return value ? "TRUE" : "FALSE"; }

// "  NAME, (* comment *)" lines, the last without its comma.
void append_enumeration(std::string& out, const std::vector<std::string>& values,
                        const std::vector<std::string>& comments) {
  for (std::size_t i = 0; i < values.size(); ++i)
    out += "    " + values[i] + (i + 1 < values.size() ? ", " : " ") + "(* " + comments[i] +
           " *)\n";
}

}  // namespace

std::vector<GeneratedFile> generate_st(const Automaton& a, const std::string& p) {
  const detail::CodegenNames names = detail::checked_codegen_names(a);
  const auto num_events = static_cast<EventId>(a.alphabet().size());
  const StateId n = a.num_states();
  std::vector<std::string> event_ids{p + "_NO_EVENT"}, event_comments{"no event: only report"};
  for (EventId e = 0; e < num_events; ++e) {
    event_ids.push_back(p + "_EVENT_" + names.events[e]);
    event_comments.push_back(quoted_for_comment(a.alphabet()[e].name));
  }
  std::vector<std::string> state_ids, state_comments;
  for (StateId s = 0; s < n; ++s) {
    state_ids.push_back(p + "_STATE_" + names.states[s]);
    state_comments.push_back(quoted_for_comment(a.state_label(s)));
  }
  state_ids.push_back(p + "_NO_STATE");
  state_comments.push_back("not a state: where a supervisor without initial state stays");
  const StateId initial = a.initial_state() == kNoState ? n : a.initial_state();
  const auto enabled = [&](EventId e) { return "enabled_" + names.events[e]; };

  std::string out = detail::generated_banner(a, "(*", "*)") + kDialect + "\nTYPE\n";
  out += "  " + p + "_event : (\n";
  append_enumeration(out, event_ids, event_comments);
  out += "  );\n  " + p + "_state : (\n";
  append_enumeration(out, state_ids, state_comments);
  out += "  );\nEND_TYPE\n\n";

  out += "FUNCTION_BLOCK " + p + "\nVAR_INPUT\n";
  out += "  reset : BOOL; (* TRUE: back to the initial state; the event is not taken *)\n";
  out += "  event : " + p + "_event; (* the event to take in this call *)\nEND_VAR\n";
  out += "VAR_OUTPUT\n  accepted : BOOL; (* the event was enabled and taken *)\n";
  out += "  state : " + p + "_state := " + state_ids[initial] + ";\n";
  // The outputs describe the initial state before the first call, too.
  const bool has_initial = initial < n;
  out += "  marked : BOOL := " + truth(has_initial && a.is_marked(initial)) + ";\n";
  std::vector<bool> initially_enabled(num_events);
  if (has_initial)
    for (const Transition& t : a.transitions_from(initial)) initially_enabled[t.event] = true;
  for (EventId e = 0; e < num_events; ++e)
    out += "  " + enabled(e) + " : BOOL := " + truth(initially_enabled[e]) + "; (* " +
           event_comments[e + 1] + " may be taken now *)\n";
  out += "END_VAR\n\n";

  // Grouping the transitions by event makes each event one branch, as a PLC programmer
  // reads it: when this happens, in which states, to where.
  std::vector<std::vector<std::pair<StateId, StateId>>> by_event(num_events);
  for (StateId s = 0; s < n; ++s)
    for (const Transition& t : a.transitions_from(s)) by_event[t.event].push_back({s, t.target});
  out += "accepted := FALSE;\nIF reset THEN\n  state := " + state_ids[initial] + ";\n";
  // A CASE needs a branch, and an alphabet may be empty.
  if (num_events > 0) out += "ELSE\n  CASE event OF\n";
  for (EventId e = 0; e < num_events; ++e) {
    out += "    " + event_ids[e + 1] + ": (* " + event_comments[e + 1] + " *)\n";
    if (by_event[e].empty()) {
      out += "      accepted := FALSE; (* enabled in no state *)\n";
      continue;
    }
    out += "      CASE state OF\n";
    for (const auto& [source, target] : by_event[e])
      out += "        " + state_ids[source] + ": state := " + state_ids[target] +
             "; accepted := TRUE;\n";
    out += "      END_CASE;\n";
  }
  if (num_events > 0) out += "  END_CASE;\n";
  out += "END_IF;\n\n";

  out += "marked := FALSE;\n";
  for (EventId e = 0; e < num_events; ++e) out += enabled(e) + " := FALSE;\n";
  std::string branches;
  for (StateId s = 0; s < n; ++s) {
    std::string sets = a.is_marked(s) ? " marked := TRUE;" : "";
    for (const Transition& t : a.transitions_from(s)) sets += " " + enabled(t.event) + " := TRUE;";
    if (!sets.empty()) branches += "  " + state_ids[s] + ":" + sets + "\n";
  }
  if (!branches.empty()) out += "CASE state OF\n" + branches + "END_CASE;\n";
  out += "END_FUNCTION_BLOCK\n";
  return {{p + ".st", std::move(out)}};
}

}  // namespace des
