// write_automaton_json: automata in the JSON format of docs/formats.md, the named form
// when the automaton has state names and the caller wants them, else the compact one;
// names escaped as JSON strings, one transition per line. O(n + m).

#include "des/io/automaton_json.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "des/support/buffered_output.h"

namespace des {

namespace {

// RFC 3629 well-formedness, the same rule nlohmann's lexer enforces when reading back.
bool valid_utf8(const std::string& s) {
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;
      if (c == 0xED) high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;
      if (c == 0xF4) high = 0x8F;
    } else {
      return false;
    }
    if (n - i < length) return false;
    auto c1 = static_cast<unsigned char>(s[i + 1]);
    if (c1 < low || c1 > high) return false;
    for (std::size_t k = 2; k < length; ++k) {
      auto ck = static_cast<unsigned char>(s[i + k]);
      if (ck < 0x80 || ck > 0xBF) return false;
    }
    i += length;
  }
  return true;
}

// The JSON string literal for `s`, or nothing when `s` is not valid UTF-8.
std::optional<std::string> json_quoted(const std::string& s) {
  if (!valid_utf8(s)) return std::nullopt;
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          constexpr char kHex[] = "0123456789abcdef";
          out += "\\u00";
          out += kHex[(ch >> 4) & 0xF];
          out += kHex[ch & 0xF];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

std::size_t decimal_width(std::uint64_t value) {
  std::size_t width = 1;
  while (value >= 10) {
    value /= 10;
    ++width;
  }
  return width;
}

// Writes a list of short items, wrapping lines so that the state list stays readable.
class WrappedList {
 public:
  explicit WrappedList(platform::BufferedOutput& out) : out_(out) { out_.text("["); }
  void item(std::string_view s) {
    separate(s.size());
    out_.text(s);
  }
  void item(std::uint64_t value) {
    separate(decimal_width(value));
    out_.number(value);
  }
  void close() { out_.text("]"); }

 private:
  void separate(std::size_t width) {
    if (count_++ > 0) {
      if (column_ + width > kWidth) {
        out_.text(",\n  ");
        column_ = 2;
      } else {
        out_.text(", ");
        column_ += 2;
      }
    }
    column_ += width;
  }
  static constexpr std::size_t kWidth = 100;
  platform::BufferedOutput& out_;
  std::size_t count_ = 0;
  std::size_t column_ = 14;
};

}  // namespace

void write_automaton_json(std::ostream& out, const Automaton& automaton,
                          const JsonWriteOptions& options) {
  const bool named = options.state_names && automaton.has_state_names();
  const Alphabet& alphabet = automaton.alphabet();
  // Everything that can fail is checked before the first byte goes out.
  auto quoted = [&](const std::string& s, const auto& what) {
    std::optional<std::string> q = json_quoted(s);
    if (!q)
      throw ModelError("automaton '" + automaton.name() + "': " + what() +
                       " is not valid UTF-8, which JSON cannot represent");
    return std::move(*q);
  };
  std::vector<std::string> event_names;
  event_names.reserve(alphabet.size());
  for (EventId e = 0; e < alphabet.size(); ++e)
    event_names.push_back(
        quoted(alphabet[e].name, [&] { return "the name of event " + std::to_string(e); }));
  std::vector<std::string> state_names;
  if (named) {
    std::unordered_set<std::string_view> seen;
    seen.reserve(automaton.num_states());
    state_names.reserve(automaton.num_states());
    for (StateId s = 0; s < automaton.num_states(); ++s) {
      const std::string& name = automaton.state_names()[s];
      if (!seen.insert(name).second)
        throw ModelError("automaton '" + automaton.name() + "': state name '" + name +
                         "' is used twice; write the compact form (no state names) instead");
      state_names.push_back(
          quoted(name, [&] { return "the name of state " + std::to_string(s); }));
    }
  }
  const std::string automaton_name = automaton.name().empty()
                                         ? std::string()
                                         : quoted(automaton.name(), [] { return std::string("its name"); });

  platform::BufferedOutput o(out);
  auto state = [&](StateId s) {
    if (named)
      o.text(state_names[s]);
    else
      o.number(s);
  };
  o.text("{");
  if (!automaton_name.empty()) {
    o.text("\"name\": ");
    o.text(automaton_name);
    o.text(",\n ");
  }

  o.text("\"events\": [");
  for (EventId e = 0; e < alphabet.size(); ++e) {
    o.text(e == 0 ? "\n  " : ",\n  ");
    const Event& event = alphabet[e];
    if (event.control == Control::unspecified && event.observable) {
      o.text(event_names[e]);
      continue;
    }
    o.text("{\"name\": ");
    o.text(event_names[e]);
    if (event.control != Control::unspecified)
      o.text(event.controllable() ? ", \"controllable\": true" : ", \"controllable\": false");
    if (!event.observable) o.text(", \"observable\": false");
    o.text("}");
  }
  o.text(alphabet.empty() ? "],\n " : "\n ],\n ");

  o.text("\"states\": ");
  if (named) {
    WrappedList list(o);
    for (const std::string& name : state_names) list.item(name);
    list.close();
  } else {
    o.number(automaton.num_states());
  }

  o.text(",\n \"initial\": ");
  const auto& initial = automaton.initial_states();
  if (initial.size() == 1) {
    state(initial.front());
  } else {
    WrappedList list(o);
    for (StateId s : initial) {
      if (named)
        list.item(state_names[s]);
      else
        list.item(s);
    }
    list.close();
  }

  o.text(",\n \"marked\": ");
  {
    WrappedList list(o);
    for (StateId s = 0; s < automaton.num_states(); ++s) {
      if (!automaton.is_marked(s)) continue;
      if (named)
        list.item(state_names[s]);
      else
        list.item(s);
    }
    list.close();
  }

  o.text(",\n \"transitions\": [");
  bool first = true;
  if (named) {
    for (StateId s = 0; s < automaton.num_states(); ++s)
      for (const Transition& t : automaton.transitions_from(s)) {
        o.text(first ? "\n  [" : ",\n  [");
        first = false;
        o.text(state_names[s]);
        o.text(", ");
        o.text(event_names[t.event]);
        o.text(", ");
        o.text(state_names[t.target]);
        o.text("]");
      }
  } else {
    // The compact form is the one of large automata: one transition per line without
    // spaces, since its size bounds the time of writing, and straight into the buffer
    // through fixed-size copies: ",\n[source," once per state, "event," once per event,
    // then only the target is formatted per transition.
    struct Piece {
      char text[32];
      std::size_t size;
    };
    std::vector<Piece> events(alphabet.size());
    for (EventId e = 0; e < alphabet.size(); ++e) {
      char* end = std::to_chars(events[e].text, events[e].text + 10, e).ptr;
      *end++ = ',';
      events[e].size = static_cast<std::size_t>(end - events[e].text);
    }
    Piece source{",\n[", 0};
    constexpr std::size_t kMaxTransition = 64;  // what the copies below may touch
    for (StateId s = 0; s < automaton.num_states(); ++s) {
      const TransitionRange row = automaton.transitions_from(s);
      if (row.empty()) continue;
      char* end = std::to_chars(source.text + 3, source.text + 13, s).ptr;
      *end++ = ',';
      source.size = static_cast<std::size_t>(end - source.text);
      for (const Transition& t : row) {
        const std::size_t skip = first ? 1 : 0;  // no comma before the first
        first = false;
        char* p = o.room(kMaxTransition);
        std::memcpy(p, source.text + skip, sizeof source.text - 1);
        p += source.size - skip;
        std::memcpy(p, events[t.event].text, sizeof events[t.event].text);
        p += events[t.event].size;
        p = std::to_chars(p, p + 10, t.target).ptr;
        *p++ = ']';
        o.commit(p);
      }
    }
  }
  o.text(first ? "]}\n" : "\n ]}\n");
  o.flush();
}

}  // namespace des
