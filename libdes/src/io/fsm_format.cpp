// read_fsm and write_fsm: UMDES / DESUMA .fsm machines (docs/formats.md), as DESUMA,
// DESops and UltraDES write them: a state count, then blocks "name marked count" with
// "event target c|uc o|uo" lines. O(file size) expected (hash lookups), plus the
// builder's sort of the transitions.

#include "des/io/fsm_format.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "des/support/buffered_output.h"
#include "des/support/error.h"
#include "io/text_lines.h"

namespace des {
namespace {

// A count beyond StateId's range cannot be met by the blocks that follow it.
constexpr std::uint64_t kMaxCount = kNoState - 1;

class FsmParser {
 public:
  FsmParser(std::string_view text, const std::string& file) : lines_(text, file) {}
  Automaton parse(std::string name);

 private:
  bool next(std::string_view& line) {
    std::string_view raw;
    while (lines_.next(raw)) {
      line = text::trim(raw);
      if (!line.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& reason) const { lines_.fail(reason); }
  std::uint64_t count(std::string_view field, const char* what) const {
    std::uint64_t value = 0;
    if (!text::parse_count(field, kMaxCount, value))
      fail("expected " + std::string(what) + ", found '" + std::string(field) + "'");
    return value;
  }
  void read_state();
  void read_transition(StateId source);

  struct Attributes {
    bool controllable, observable;
    std::uint32_t line;  // where the event was first used
  };
  struct Pending {
    StateId source;
    EventId event;
    std::string_view target;
    std::uint32_t line;
  };

  text::Lines lines_;
  std::uint64_t expected_ = 0;  // the number of states the first line declares
  Alphabet alphabet_;
  std::vector<Attributes> attributes_;  // by event id
  std::vector<std::string_view> state_names_;
  std::vector<std::uint8_t> marked_;
  std::unordered_map<std::string_view, StateId> state_id_;
  std::vector<Pending> transitions_;  // targets are resolved once every state is known
  std::string key_;
};

void FsmParser::read_state() {
  std::string_view line;
  if (!next(line))
    fail("expected " + std::to_string(expected_) + " states, found " +
         std::to_string(state_names_.size()) + " before the end of the file");
  std::string_view f[3];
  if (text::split_fields(line, f, 3) != 3)
    fail("expected a state 'name marked transitions', found '" + std::string(line) + "'");
  if (f[1] != "0" && f[1] != "1")
    fail("state '" + std::string(f[0]) + "': marked must be 0 or 1, found '" + std::string(f[1]) +
         "'");
  const std::uint64_t transitions = count(f[2], "the number of transitions");
  const auto id = static_cast<StateId>(state_names_.size());
  if (!state_id_.emplace(f[0], id).second) fail("state '" + std::string(f[0]) + "' declared twice");
  state_names_.push_back(f[0]);
  marked_.push_back(f[1] == "1" ? 1 : 0);
  for (std::uint64_t k = 0; k < transitions; ++k) {
    if (!next(line))
      fail("state '" + std::string(f[0]) + "' declares " + std::to_string(transitions) +
           " transitions, the file ends after " + std::to_string(k));
    std::string_view t[4];
    const std::size_t fields = text::split_fields(line, t, 4);
    if (fields != 4)
      fail(fields > 4 ? "a transition has four fields 'event target c|uc o|uo'; more (such as "
                        "a probability) are not supported"
                      : "expected a transition 'event target c|uc o|uo', found '" +
                            std::string(line) + "'");
    if (t[2] != "c" && t[2] != "uc")
      fail("expected c or uc for the controllability of '" + std::string(t[0]) + "', found '" +
           std::string(t[2]) + "'");
    if (t[3] != "o" && t[3] != "uo")
      fail("expected o or uo for the observability of '" + std::string(t[0]) + "', found '" +
           std::string(t[3]) + "'");
    const bool controllable = t[2] == "c", observable = t[3] == "o";
    key_.assign(t[0]);
    EventId event = alphabet_.find(key_);
    if (event == Alphabet::kNoEvent) {
      event = alphabet_.add(Event{key_, controllable ? Control::controllable
                                                     : Control::uncontrollable, observable});
      attributes_.push_back({controllable, observable, lines_.number()});
    } else {
      const Attributes& first = attributes_[event];
      if (first.controllable != controllable || first.observable != observable)
        fail("event '" + key_ + "' is " + std::string(t[2]) + " " + std::string(t[3]) +
             " here but " + (first.controllable ? "c" : "uc") + " " +
             (first.observable ? "o" : "uo") + " at line " + std::to_string(first.line));
    }
    transitions_.push_back({id, event, t[1], lines_.number()});
  }
}

Automaton FsmParser::parse(std::string name) {
  std::string_view line;
  if (!next(line)) fail("expected the number of states");
  std::string_view f[1];
  if (text::split_fields(line, f, 1) != 1)
    fail("expected the number of states alone on the first line, found '" + std::string(line) +
         "'");
  const std::uint64_t n = count(f[0], "the number of states");
  expected_ = n;
  // Memory follows the blocks actually read, not the count, which may be a lie.
  state_names_.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 1 << 16)));
  for (std::uint64_t s = 0; s < n; ++s) read_state();
  if (next(line))
    fail("the first line declares " + std::to_string(n) + " states, but more follow: '" +
         std::string(line) + "'");

  AutomatonBuilder builder(std::move(name), std::move(alphabet_));
  for (std::string_view s : state_names_) builder.add_state(std::string(s));
  if (n > 0) builder.add_initial(0);
  for (StateId s = 0; s < marked_.size(); ++s)
    if (marked_[s]) builder.set_marked(s);
  builder.reserve_transitions(transitions_.size());
  for (const Pending& t : transitions_) {
    const auto target = state_id_.find(t.target);
    if (target == state_id_.end())
      lines_.fail_at(t.line, "unknown target state '" + std::string(t.target) + "'");
    builder.add_transition(t.source, t.event, target->second);
  }
  return std::move(builder).build();
}

// A field read_fsm gives back unchanged: not empty and without blanks or line breaks.
bool fits_field(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (text::is_blank(c) || c == '\n') return false;
  return true;
}

}  // namespace

Automaton read_fsm(std::istream& in, const std::string& file, std::string name) {
  const std::string text = text::read_all(in, file);
  return FsmParser(text, file).parse(std::move(name));
}

Automaton read_fsm_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open");
  return read_fsm(in, path, std::filesystem::path(path).stem().string());
}

void write_fsm(std::ostream& out, const Automaton& automaton) {
  const auto refuse = [&](const std::string& reason) {
    throw ModelError("automaton '" + automaton.name() + "' cannot be written as .fsm: " + reason);
  };
  const Alphabet& alphabet = automaton.alphabet();
  std::vector<std::uint8_t> used(alphabet.size(), 0);
  for (const Transition& t : automaton.transitions()) used[t.event] = 1;
  for (EventId e = 0; e < alphabet.size(); ++e) {
    if (!fits_field(alphabet[e].name))
      refuse("event '" + alphabet[e].name + "' has a name that is empty or holds blanks");
    if (!used[e])
      refuse("event '" + alphabet[e].name +
             "' has no transition, and .fsm declares events only on transitions");
  }
  const StateId n = automaton.num_states();
  if (n > 0 && automaton.initial_states().size() != 1)
    refuse(automaton.initial_states().empty()
               ? "it has states but no initial state, and the first state of an .fsm is initial"
               : std::to_string(automaton.initial_states().size()) +
                     " initial states, and an .fsm has one");
  std::vector<std::string> names(n);
  std::unordered_set<std::string_view> seen;
  for (StateId s = 0; s < n; ++s) {
    names[s] = automaton.state_label(s);
    if (!fits_field(names[s]))
      refuse("state '" + names[s] + "' has a name that is empty or holds blanks");
  }
  for (const std::string& name : names)
    if (!seen.insert(name).second) refuse("two states are named '" + name + "'");

  const StateId initial = n > 0 ? automaton.initial_state() : 0;
  platform::BufferedOutput sink(out);
  sink.number(n);
  sink.text("\n\n");
  for (StateId k = 0; k < n; ++k) {
    // The initial state comes first, the others keep their order.
    const StateId s = k == 0 ? initial : k <= initial ? k - 1 : k;
    const TransitionRange row = automaton.transitions_from(s);
    sink.text(names[s]);
    sink.text(automaton.is_marked(s) ? "\t1\t" : "\t0\t");
    sink.number(row.size());
    sink.text("\n");
    for (const Transition& t : row) {
      const Event& event = alphabet[t.event];
      sink.text(event.name);
      sink.text("\t");
      sink.text(names[t.target]);
      sink.text(event.controllable() ? "\tc" : "\tuc");
      sink.text(event.observable ? "\to\n" : "\tuo\n");
    }
    sink.text("\n");
  }
  sink.flush();
}

}  // namespace des
