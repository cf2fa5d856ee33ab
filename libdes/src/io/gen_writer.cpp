// write_gen: automata as libFAUDES .gen generators in the native token format
// (docs/formats.md), names bare or quoted as read_gen reads them back.
// O(n + m), written through one buffer.

#include <algorithm>
#include <ostream>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "des/io/gen_format.h"
#include "des/support/buffered_output.h"
#include "des/support/error.h"
#include "io/gen_lexer.h"

namespace des {
namespace {

using gen::is_alpha;
using gen::is_digit;

// A name libFAUDES (and read_gen) reads back as the same name without quotes: it must
// not look like a number, option, name#index or a keyword read as a number.
bool bare_safe(std::string_view name) {
  if (name.empty() || !(is_alpha(name[0]) || name[0] == '_')) return false;
  for (char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c <= ' ' || c >= 0x7F || c == '"' || c == '\'' || c == '<' || c == '>' || c == '%' ||
        c == '&' || c == '#')
      return false;
  }
  return name != "true" && name != "True" && name != "false" && name != "False" &&
         name != "inf";
}

void append_escaped(std::string& out, std::string_view text) {
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else if (c < 0x20 || c == 0x7F) out += "&#" + std::to_string(c) + ";";
    else out += ch;
  }
}

std::string gen_name(std::string_view name) {
  if (bare_safe(name)) return std::string(name);
  std::string quoted = "\"";
  append_escaped(quoted, name);
  quoted += '"';
  return quoted;
}

// Decimal without sign or leading zeros, small enough for read_gen's index range.
bool canonical_index(const std::string& name, std::uint64_t& value) {
  if (name.empty() || name.size() > 18 || (name.size() > 1 && name[0] == '0') ||
      !std::all_of(name.begin(), name.end(), is_digit))
    return false;
  value = std::stoull(name);
  return true;
}

}  // namespace

void write_gen(std::ostream& out, const Automaton& automaton) {
  const Alphabet& alphabet = automaton.alphabet();
  const StateId n = automaton.num_states();

  std::vector<std::string> event_label(alphabet.size());
  for (EventId e = 0; e < alphabet.size(); ++e) {
    if (alphabet[e].name.empty())
      throw ModelError("automaton '" + automaton.name() + "': an event has an empty name");
    event_label[e] = gen_name(alphabet[e].name);
  }

  // Numbers when the states are anonymous or named by increasing indices (as read_gen
  // names numeric files), so that a numeric file stays numeric; names otherwise.
  const std::vector<std::string>& names = automaton.state_names();
  bool numeric = true, consecutive = true;
  if (automaton.has_state_names()) {
    std::uint64_t previous = 0;
    for (StateId s = 0; s < n && numeric; ++s) {
      std::uint64_t value = 0;
      numeric = canonical_index(names[s], value) && (s == 0 || value > previous);
      consecutive = consecutive && value == static_cast<std::uint64_t>(s) + 1;
      previous = value;
    }
  }
  std::vector<std::string> state_label(n);
  if (!automaton.has_state_names()) {
    for (StateId s = 0; s < n; ++s) state_label[s] = std::to_string(std::uint64_t{s} + 1);
  } else if (numeric) {
    state_label = names;
  } else {
    std::unordered_set<std::string_view> seen;
    for (StateId s = 0; s < n; ++s) {
      if (names[s].empty())
        throw ModelError("automaton '" + automaton.name() + "': state " + std::to_string(s) +
                         " has an empty name");
      if (!seen.insert(names[s]).second)
        throw ModelError("automaton '" + automaton.name() + "': state name '" + names[s] +
                         "' is used twice; .gen needs unique names");
      state_label[s] = gen_name(names[s]);
    }
  }

  platform::BufferedOutput sink(out);
  const auto put = [&sink](const auto&... pieces) { (sink.text(pieces), ...); };
  std::string header = "<Generator";
  if (!automaton.name().empty()) {
    header += " name=\"";
    append_escaped(header, automaton.name());
    header += '"';
  }
  put(header, ">\n\n<Alphabet>\n");
  for (EventId e = 0; e < alphabet.size(); ++e) {
    put(event_label[e]);
    const Event& event = alphabet[e];
    std::string flags;
    if (event.control == Control::controllable) flags += 'C';
    else if (event.control == Control::uncontrollable) flags += 'c';
    if (!event.observable) flags += 'o';
    if (!flags.empty()) put(" +", flags, "+");
    put("\n");
  }
  put("</Alphabet>\n\n<States>\n");
  if (numeric && consecutive) {
    if (n > 0) put("<Consecutive> 1 ", state_label[n - 1], " </Consecutive>\n");
  } else {
    for (StateId s = 0; s < n; ++s) put(state_label[s], "\n");
  }
  put("</States>\n\n<TransRel>\n");
  for (StateId s = 0; s < n; ++s)
    for (const Transition& t : automaton.transitions_from(s))
      put(state_label[s], " ", event_label[t.event], " ", state_label[t.target], "\n");
  put("</TransRel>\n\n<InitStates>\n");
  for (StateId s : automaton.initial_states()) put(state_label[s], "\n");
  put("</InitStates>\n\n<MarkedStates>\n");
  for (StateId s = 0; s < n; ++s)
    if (automaton.is_marked(s)) put(state_label[s], "\n");
  put("</MarkedStates>\n\n</Generator>\n");
  sink.flush();
}

}  // namespace des
