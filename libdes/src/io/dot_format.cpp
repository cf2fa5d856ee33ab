// Graphviz DOT export: states as circles (marked: double circles), transitions grouped
// by (source, target, line style) into one labelled edge. O(n + m log d) for the
// per-state sort that groups parallel transitions.

#include "des/io/dot_format.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <string_view>
#include <tuple>

#include "des/support/error.h"

namespace des {

std::string dot_quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      continue;
    } else {
      out += c;
    }
  }
  out += '"';
  return out;
}

namespace {

std::string event_list(const Alphabet& alphabet, const std::vector<EventId>& events) {
  std::string list;
  for (EventId e : events) {
    if (!list.empty()) list += ", ";
    list += alphabet[e].name;
  }
  return list;
}

}  // namespace

void write_dot(std::ostream& out, const Automaton& automaton, const DotOptions& options) {
  const StateId n = automaton.num_states();
  const Alphabet& alphabet = automaton.alphabet();
  if (options.max_states != 0 && n > options.max_states)
    throw ResourceLimit("DOT export of '" + automaton.name() + "': " + std::to_string(n) +
                        " states exceed the limit of " + std::to_string(options.max_states));
  if (options.disabled != nullptr) {
    if (options.disabled->size() != n)
      throw ModelError("DOT export of '" + automaton.name() + "': control data has " +
                       std::to_string(options.disabled->size()) + " entries for " +
                       std::to_string(n) + " states");
    for (const auto& events : *options.disabled)
      for (EventId e : events)
        if (e >= alphabet.size())
          throw ModelError("DOT export of '" + automaton.name() +
                           "': control data names event id " + std::to_string(e) +
                           ", which is not in the alphabet");
  }

  const bool any_declared = std::any_of(alphabet.begin(), alphabet.end(), [](const Event& e) {
    return e.control != Control::unspecified;
  });
  std::vector<std::uint8_t> dashed(alphabet.size(), 0);
  for (EventId e = 0; e < alphabet.size(); ++e)
    dashed[e] = any_declared && !alphabet[e].controllable() ? 1 : 0;

  out << "digraph " << dot_quoted(automaton.name()) << " {\n  rankdir=LR;\n";
  if (options.disabled != nullptr) out << "  forcelabels=true;\n";
  out << "  node [shape=circle];\n";
  if (!automaton.initial_states().empty()) out << "  start [shape=point, style=invis];\n";
  for (StateId s = 0; s < n; ++s) {
    out << "  s" << s << " [label=" << dot_quoted(automaton.state_label(s));
    if (automaton.is_marked(s)) out << ", shape=doublecircle";
    if (options.disabled != nullptr && !(*options.disabled)[s].empty())
      out << ", xlabel=" << dot_quoted("disabled: " + event_list(alphabet, (*options.disabled)[s]));
    out << "];\n";
  }
  for (StateId s : automaton.initial_states()) out << "  start -> s" << s << ";\n";

  struct Edge {
    StateId target;
    std::uint8_t dashed;
    EventId event;
  };
  std::vector<Edge> edges;
  std::vector<EventId> group;
  for (StateId s = 0; s < n; ++s) {
    edges.clear();
    for (const Transition& t : automaton.transitions_from(s))
      edges.push_back({t.target, dashed[t.event], t.event});
    std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
      return std::tie(a.target, a.dashed, a.event) < std::tie(b.target, b.dashed, b.event);
    });
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      group.clear();
      while (j < edges.size() && edges[j].target == edges[i].target &&
             edges[j].dashed == edges[i].dashed)
        group.push_back(edges[j++].event);
      out << "  s" << s << " -> s" << edges[i].target
          << " [label=" << dot_quoted(event_list(alphabet, group));
      if (edges[i].dashed != 0) out << ", style=dashed";
      out << "];\n";
      i = j;
    }
  }
  out << "}\n";
}

}  // namespace des
