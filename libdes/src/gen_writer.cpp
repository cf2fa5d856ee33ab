// write_gen: automata as libFAUDES .gen generators in the native token format
// (shared/formats/libfaudes-gen.md), names bare or quoted as read_gen reads them back.
// O(n + m), written through one buffer.

#include <algorithm>
#include <ostream>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "des/error.h"
#include "des/gen_format.h"
#include "gen_lexer.h"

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

// Collects output in large chunks: one ostream call per 64 KiB rather than per token.
class Sink {
 public:
  explicit Sink(std::ostream& out) : out_(out) { buffer_.reserve(kChunk + 256); }
  Sink& operator<<(std::string_view text) {
    buffer_ += text;
    if (buffer_.size() >= kChunk) flush();
    return *this;
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kChunk = 1 << 16;
  std::ostream& out_;
  std::string buffer_;
};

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

  Sink sink(out);
  std::string header = "<Generator";
  if (!automaton.name().empty()) {
    header += " name=\"";
    append_escaped(header, automaton.name());
    header += '"';
  }
  sink << header << ">\n\n<Alphabet>\n";
  for (EventId e = 0; e < alphabet.size(); ++e) {
    sink << event_label[e];
    const Event& event = alphabet[e];
    std::string flags;
    if (event.control == Control::controllable) flags += 'C';
    else if (event.control == Control::uncontrollable) flags += 'c';
    if (!event.observable) flags += 'o';
    if (!flags.empty()) sink << " +" << flags << "+";
    sink << "\n";
  }
  sink << "</Alphabet>\n\n<States>\n";
  if (numeric && consecutive) {
    if (n > 0) sink << "<Consecutive> 1 " << state_label[n - 1] << " </Consecutive>\n";
  } else {
    for (StateId s = 0; s < n; ++s) sink << state_label[s] << "\n";
  }
  sink << "</States>\n\n<TransRel>\n";
  for (StateId s = 0; s < n; ++s)
    for (const Transition& t : automaton.transitions_from(s))
      sink << state_label[s] << " " << event_label[t.event] << " " << state_label[t.target]
           << "\n";
  sink << "</TransRel>\n\n<InitStates>\n";
  for (StateId s : automaton.initial_states()) sink << state_label[s] << "\n";
  sink << "</InitStates>\n\n<MarkedStates>\n";
  for (StateId s = 0; s < n; ++s)
    if (automaton.is_marked(s)) sink << state_label[s] << "\n";
  sink << "</MarkedStates>\n\n</Generator>\n";
  sink.flush();
}

}  // namespace des
