// read_ads and write_ads: TCT's ASCII descriptions (.ads), laid out as CTCT writes them
// (docs/formats.md: the name, State size, Marker states, Vocal states, Transitions).
// O(file size + state count), plus the builder's sort of the transitions.

#include "des/io/ads_format.h"

#include <fstream>
#include <istream>
#include <ostream>
#include <string_view>
#include <vector>

#include "des/support/buffered_output.h"
#include "des/support/error.h"
#include "io/text_lines.h"

namespace des {
namespace {

constexpr std::string_view kStateSize = "State size";
constexpr std::string_view kMarkerStates = "Marker states";
constexpr std::string_view kVocalStates = "Vocal states";
constexpr std::string_view kTransitions = "Transitions";

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

// CTCT puts '#' comments under each heading; UltraDES also strips them after content.
std::string_view content(std::string_view line) {
  return text::trim(line.substr(0, line.find('#')));
}

class AdsParser {
 public:
  AdsParser(std::string_view text, const std::string& file) : lines_(text, file) {}
  Automaton parse();

 private:
  // The next line with content, without its comment; false at the end of the text.
  bool next(std::string_view& line) {
    std::string_view raw;
    while (lines_.next(raw)) {
      line = content(raw);
      if (!line.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& reason) const { lines_.fail(reason); }
  void expect_heading(bool found, std::string_view line, std::string_view heading) const {
    if (found && starts_with(line, heading)) return;
    fail("expected '" + std::string(heading) + ":'" +
         (found ? ", found '" + std::string(line) + "'" : " before the end of the file"));
  }
  StateId state(std::string_view field) const;

  text::Lines lines_;
  std::uint64_t size_ = 0;
};

StateId AdsParser::state(std::string_view field) const {
  std::uint64_t value = 0;
  if (!text::parse_count(field, kAdsMaxStates, value))
    fail("expected a state number, found '" + std::string(field) + "'");
  if (value >= size_)
    fail("state " + std::to_string(value) + " is not below the state size " +
         std::to_string(size_));
  return static_cast<StateId>(value);
}

Automaton AdsParser::parse() {
  std::string_view line;
  bool found = next(line);
  std::string name;
  if (found && !starts_with(line, kStateSize)) {
    name = std::string(line);
    found = next(line);
  }
  expect_heading(found, line, kStateSize);
  if (!next(line)) fail("expected the number of states after 'State size'");
  if (!text::parse_count(line, kAdsMaxStates, size_))
    fail("expected the number of states (0 to " + std::to_string(kAdsMaxStates) + "), found '" +
         std::string(line) + "'");

  found = next(line);
  expect_heading(found, line, kMarkerStates);
  std::vector<std::uint8_t> marked(size_, 0);
  while ((found = next(line)) && !starts_with(line, kVocalStates)) {
    if (line == "*") {
      marked.assign(size_, 1);
      continue;
    }
    text::for_each_field(line, [&](std::string_view field) { marked[state(field)] = 1; });
  }
  expect_heading(found, line, kVocalStates);
  // A vocal state emits an output when entered; refusing it keeps the output from being
  // dropped unnoticed.
  if ((found = next(line)) && !starts_with(line, kTransitions))
    fail("vocal output '" + std::string(line) +
         "' is not supported: automata here have no state outputs");
  expect_heading(found, line, kTransitions);

  struct Triple {
    StateId source;
    std::uint32_t event;
    StateId target;
  };
  std::vector<Triple> triples;
  std::vector<EventId> event_id(kAdsMaxEvent + 1, Alphabet::kNoEvent);
  while (next(line)) {
    std::string_view f[3];
    if (text::split_fields(line, f, 3) != 3)
      fail("expected a transition 'source event target', found '" + std::string(line) + "'");
    std::uint64_t event = 0;
    if (!text::parse_count(f[1], kAdsMaxEvent, event))
      fail("expected an event number (0 to " + std::to_string(kAdsMaxEvent) + "), found '" +
           std::string(f[1]) + "'");
    const StateId source = state(f[0]);
    triples.push_back({source, static_cast<std::uint32_t>(event), state(f[2])});
    event_id[event] = 0;  // used; the id comes once all numbers are known
  }

  // Events in order of their numbers, as TCT lists them.
  Alphabet alphabet;
  for (std::uint32_t e = 0; e <= kAdsMaxEvent; ++e)
    if (event_id[e] != Alphabet::kNoEvent)
      event_id[e] = alphabet.add(
          Event{std::to_string(e), e % 2 == 1 ? Control::controllable : Control::uncontrollable});
  AutomatonBuilder builder(std::move(name), std::move(alphabet));
  for (std::uint64_t s = 0; s < size_; ++s) builder.add_state(std::to_string(s));
  if (size_ > 0) builder.add_initial(0);
  for (std::uint64_t s = 0; s < size_; ++s)
    if (marked[s]) builder.set_marked(static_cast<StateId>(s));
  builder.reserve_transitions(triples.size());
  for (const Triple& t : triples) builder.add_transition(t.source, event_id[t.event], t.target);
  return std::move(builder).build();
}

// The plain decimal that read_ads names an event by, so that names survive the trip.
bool event_number(const std::string& name, std::uint64_t& value) {
  if (name.empty() || (name.size() > 1 && name[0] == '0')) return false;
  return text::parse_count(name, kAdsMaxEvent, value);
}

}  // namespace

Automaton read_ads(std::istream& in, const std::string& file) {
  const std::string text = text::read_all(in, file);
  return AdsParser(text, file).parse();
}

Automaton read_ads_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open");
  return read_ads(in, path);
}

void write_ads(std::ostream& out, const Automaton& automaton) {
  const auto refuse = [&](const std::string& reason) {
    throw ModelError("automaton '" + automaton.name() + "' cannot be written as TCT .ads: " +
                     reason);
  };
  const Alphabet& alphabet = automaton.alphabet();
  std::vector<std::uint8_t> used(alphabet.size(), 0);
  for (const Transition& t : automaton.transitions()) used[t.event] = 1;
  for (EventId e = 0; e < alphabet.size(); ++e) {
    const Event& event = alphabet[e];
    const std::string quoted = "event '" + event.name + "'";
    std::uint64_t number = 0;
    if (!event_number(event.name, number))
      refuse(quoted + " is not a TCT event number (0 to " + std::to_string(kAdsMaxEvent) +
             " in plain decimal)");
    if (event.control == Control::controllable && number % 2 == 0)
      refuse(quoted + " is controllable, but even TCT events are uncontrollable");
    if (event.control == Control::uncontrollable && number % 2 == 1)
      refuse(quoted + " is uncontrollable, but odd TCT events are controllable");
    if (!event.observable) refuse(quoted + " is unobservable, which .ads cannot say");
    if (!used[e]) refuse(quoted + " has no transition, and .ads lists only the events of transitions");
  }
  const StateId n = automaton.num_states();
  if (n > kAdsMaxStates)
    refuse(std::to_string(n) + " states, more than TCT's " + std::to_string(kAdsMaxStates));
  if (n > 0 && automaton.initial_states().size() != 1)
    refuse(automaton.initial_states().empty()
               ? "it has states but no initial state, and TCT's state 0 is always initial"
               : std::to_string(automaton.initial_states().size()) +
                     " initial states, and TCT has one");
  const std::string& name = automaton.name();
  if (name.find_first_of("\n#") != std::string::npos || text::trim(name) != name ||
      starts_with(name, kStateSize))
    refuse("its name does not fit on the name line (no line feed, no '#', no blanks around "
           "it, not starting with 'State size')");

  // TCT's initial state is 0: it comes first, the others keep their order.
  const StateId initial = n > 0 ? automaton.initial_state() : 0;
  const auto number = [initial](StateId s) -> std::uint64_t {
    return s == initial ? 0 : s < initial ? std::uint64_t{s} + 1 : s;
  };
  const auto original = [initial](StateId k) -> StateId {
    return k == 0 ? initial : k <= initial ? k - 1 : k;
  };

  platform::BufferedOutput sink(out);
  sink.text("# TCT ASCII description written by des\n\n");
  if (!name.empty()) {
    sink.text(name);
    sink.text("\n\n");
  }
  sink.text("State size (State set will be (0,1....,size-1)):\n");
  sink.number(n);
  sink.text("\n\nMarker states:\n");
  for (StateId k = 0; k < n; ++k)
    if (automaton.is_marked(original(k))) {
      sink.number(k);
      sink.text("\n");
    }
  sink.text("\nVocal states:\n\nTransitions:\n");
  for (StateId k = 0; k < n; ++k)
    for (const Transition& t : automaton.transitions_from(original(k))) {
      sink.number(k);
      sink.text(" ");
      sink.text(alphabet[t.event].name);
      sink.text(" ");
      sink.number(number(t.target));
      sink.text("\n");
    }
  sink.flush();
}

}  // namespace des
