// read_automaton_json: the JSON automaton format of docs/formats.md (named and compact
// forms) by a nlohmann::json SAX handler feeding an AutomatonBuilder, so the transitions
// never exist as a DOM: O(file size) time, memory close to the builder's.

#include "des/io/automaton_json.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/support/json_input.h"

namespace des {

namespace {

using json = nlohmann::json;

enum class Container : std::uint8_t {
  top, events, event, states, initial, marked, transitions, transition
};

// The meaning of the value about to be read, derived from the innermost container.
enum class Slot : std::uint8_t {
  root, name, events, event_entry, event_name, event_controllable, event_observable,
  states, state_decl, initial, initial_entry, marked, marked_entry, transitions,
  transition, source, event, target, extra
};

enum class Key : std::uint8_t {
  none, name, events, states, initial, marked, transitions, controllable, observable
};

enum class StateKind : std::uint8_t { unknown, named, compact };

struct Frame {
  Container container;
  Key key = Key::none;     // objects: the key whose value is being read
  std::uint32_t seen = 0;  // objects: one bit per Key met so far
  std::size_t index = 0;   // arrays: the element being read
};

constexpr std::uint32_t bit(Key k) { return 1u << static_cast<unsigned>(k); }

const char* key_text(Key k) {
  switch (k) {
    case Key::name: return "name";
    case Key::events: return "events";
    case Key::states: return "states";
    case Key::initial: return "initial";
    case Key::marked: return "marked";
    case Key::transitions: return "transitions";
    case Key::controllable: return "controllable";
    case Key::observable: return "observable";
    case Key::none: break;
  }
  return "";
}

// Deferred references (a transition read before "states" or "events") are stored as
// integers: ids as written, or names interned here. Event names carry kNameBit so that
// names and indices can share one 32-bit slot.
constexpr std::uint32_t kNameBit = 0x80000000u;

class Interner {
 public:
  std::uint32_t intern(std::string& name) {
    auto [it, inserted] = ids_.try_emplace(std::move(name), static_cast<std::uint32_t>(ids_.size()));
    (void)inserted;
    return it->second;
  }
  std::size_t size() const { return ids_.size(); }
  const std::unordered_map<std::string, std::uint32_t>& ids() const { return ids_; }
  const std::string& name_of(std::uint32_t id) const {
    for (const auto& [name, value] : ids_)
      if (value == id) return name;
    static const std::string none;
    return none;
  }

 private:
  std::unordered_map<std::string, std::uint32_t> ids_;
};

class Reader final : public nlohmann::json_sax<json> {
 public:
  // `input_bytes` (0 if unknown) bounds the number of transitions: each takes at least
  // 8 bytes ("[0,0,0],"). Reserving that much address space up front avoids the copies
  // and page faults of repeated growth; pages never written are never resident.
  Reader(std::string file, std::size_t input_bytes)
      : file_(std::move(file)), max_transitions_(input_bytes / 8 + 1) {
    stack_.reserve(8);
  }

  Automaton result() && {
    Automaton automaton = std::move(builder_).build();
    automaton.set_name(std::move(name_));
    return automaton;
  }

  bool null() override { return type_error(); }

  bool boolean(bool value) override {
    switch (slot()) {
      case Slot::event_controllable:
        pending_event_.control = value ? Control::controllable : Control::uncontrollable;
        break;
      case Slot::event_observable: pending_event_.observable = value; break;
      default: return type_error();
    }
    return next();
  }

  bool number_integer(number_integer_t value) override {
    if (value >= 0) return number_unsigned(static_cast<number_unsigned_t>(value));
    return type_error();
  }

  bool number_unsigned(number_unsigned_t value) override {
    switch (slot()) {
      case Slot::states: declare_state_count(value); break;
      case Slot::initial:
        immediate_ = states_done_;
        initial_is_array_ = false;
        add_initial(state_by_id(value));
        break;
      case Slot::initial_entry: add_initial(state_by_id(value)); break;
      case Slot::marked_entry: add_marked(state_by_id(value)); break;
      case Slot::source: triple_[0] = state_by_id(value); break;
      case Slot::event: triple_[1] = event_by_index(value); break;
      case Slot::target: triple_[2] = state_by_id(value); break;
      default: return type_error();
    }
    return next();
  }

  bool number_float(number_float_t, const string_t&) override { return type_error(); }

  bool string(string_t& value) override {
    switch (slot()) {
      case Slot::name: name_ = std::move(value); break;
      case Slot::event_entry:
        check_new_event(value);
        builder_.add_event(Event{std::move(value)});
        break;
      case Slot::event_name:
        check_new_event(value);
        pending_event_.name = std::move(value);
        break;
      case Slot::state_decl: declare_state(value); break;
      case Slot::initial:
        immediate_ = states_done_;
        initial_is_array_ = false;
        add_initial(state_by_name(value));
        break;
      case Slot::initial_entry: add_initial(state_by_name(value)); break;
      case Slot::marked_entry: add_marked(state_by_name(value)); break;
      case Slot::source: triple_[0] = state_by_name(value); break;
      case Slot::event: triple_[1] = event_by_name(value); break;
      case Slot::target: triple_[2] = state_by_name(value); break;
      default: return type_error();
    }
    return next();
  }

  bool binary(binary_t&) override { return type_error(); }

  bool start_object(std::size_t) override {
    switch (slot()) {
      case Slot::root: stack_.push_back({Container::top}); break;
      case Slot::event_entry:
        pending_event_ = Event{};
        stack_.push_back({Container::event});
        break;
      default: return type_error();
    }
    return true;
  }

  bool key(string_t& text) override {
    Frame& frame = stack_.back();
    Key k = Key::none;
    if (frame.container == Container::top) {
      for (Key candidate : {Key::name, Key::events, Key::states, Key::initial, Key::marked,
                            Key::transitions})
        if (text == key_text(candidate)) k = candidate;
    } else {
      for (Key candidate : {Key::name, Key::controllable, Key::observable})
        if (text == key_text(candidate)) k = candidate;
    }
    std::string where = pointer(stack_.size() - 1) + "/" + json_pointer_token(text);
    if (k == Key::none) fail(where, "unknown key");
    if (frame.seen & bit(k)) fail(where, "duplicate key");
    frame.seen |= bit(k);
    frame.key = k;
    return true;
  }

  bool end_object() override {
    const Frame& frame = stack_.back();
    if (frame.container == Container::event) {
      if (!(frame.seen & bit(Key::name)))
        fail(pointer(stack_.size() - 1), "missing required key \"name\"");
      builder_.add_event(std::move(pending_event_));
    } else {
      for (Key k : {Key::events, Key::states, Key::transitions})
        if (!(frame.seen & bit(k)))
          fail("", std::string("missing required key \"") + key_text(k) + "\"");
      resolve_deferred();
    }
    stack_.pop_back();
    return next();
  }

  bool start_array(std::size_t) override {
    switch (slot()) {
      case Slot::events: stack_.push_back({Container::events}); break;
      case Slot::states:
        if (kind_ == StateKind::compact)
          fail(here(), "a list of state names, but states are referred to by number elsewhere");
        kind_ = StateKind::named;
        stack_.push_back({Container::states});
        break;
      case Slot::initial:
        immediate_ = states_done_;
        initial_is_array_ = true;
        stack_.push_back({Container::initial});
        break;
      case Slot::marked:
        immediate_ = states_done_;
        stack_.push_back({Container::marked});
        break;
      case Slot::transitions:
        immediate_ = states_done_ && events_done_;
        if (immediate_)
          builder_.reserve_transitions(max_transitions_);
        else
          deferred_transitions_.reserve(max_transitions_);
        stack_.push_back({Container::transitions});
        break;
      case Slot::transition: stack_.push_back({Container::transition}); break;
      default: return type_error();
    }
    return true;
  }

  bool end_array() override {
    const Frame& frame = stack_.back();
    switch (frame.container) {
      case Container::events: events_done_ = true; break;
      case Container::states: states_done_ = true; break;
      case Container::transition:
        if (frame.index != 3) fail_transition_shape();
        if (immediate_)
          builder_.add_transition(triple_[0], triple_[1], triple_[2]);
        else
          deferred_transitions_.push_back({triple_[0], triple_[1], triple_[2]});
        break;
      default: break;
    }
    stack_.pop_back();
    return next();
  }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& error) override {
    throw json_parse_failure(file_, here(), position, error);
  }

 private:
  struct RawTransition {
    std::uint32_t source, event, target;
  };

  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw InputError(file_, where, reason);
  }

  // The pointer of the value read inside the first `depth` containers.
  std::string pointer(std::size_t depth) const {
    std::string out;
    for (std::size_t i = 0; i < depth; ++i) {
      const Frame& frame = stack_[i];
      out += '/';
      if (frame.container == Container::top || frame.container == Container::event)
        out += key_text(frame.key);
      else
        out += std::to_string(frame.index);
    }
    return out;
  }
  std::string here() const { return pointer(stack_.size()); }

  Slot slot() const {
    if (stack_.empty()) return Slot::root;
    const Frame& frame = stack_.back();
    switch (frame.container) {
      case Container::top:
        switch (frame.key) {
          case Key::name: return Slot::name;
          case Key::events: return Slot::events;
          case Key::states: return Slot::states;
          case Key::initial: return Slot::initial;
          case Key::marked: return Slot::marked;
          default: return Slot::transitions;
        }
      case Container::event:
        switch (frame.key) {
          case Key::name: return Slot::event_name;
          case Key::controllable: return Slot::event_controllable;
          default: return Slot::event_observable;
        }
      case Container::events: return Slot::event_entry;
      case Container::states: return Slot::state_decl;
      case Container::initial: return Slot::initial_entry;
      case Container::marked: return Slot::marked_entry;
      case Container::transitions: return Slot::transition;
      case Container::transition:
        switch (frame.index) {
          case 0: return Slot::source;
          case 1: return Slot::event;
          case 2: return Slot::target;
          default: return Slot::extra;
        }
    }
    return Slot::extra;
  }

  // After a complete value: arrays move on to their next element.
  bool next() {
    if (!stack_.empty()) ++stack_.back().index;
    return true;
  }

  const char* state_expectation() const {
    switch (kind_) {
      case StateKind::named: return "expected a string (a state name)";
      case StateKind::compact: return "expected a non-negative integer (a state id)";
      case StateKind::unknown: break;
    }
    return "expected a state name or a non-negative integer state id";
  }

  static std::string undeclared_state_id(std::uint64_t id, StateId num_states) {
    return "undeclared state " + std::to_string(id) + " (the automaton has " +
           std::to_string(num_states) + " states)";
  }

  [[noreturn]] void fail_transition_shape() const {
    fail(pointer(stack_.size() - 1),
         "a transition is a 3-element array [source, event, target]");
  }

  [[noreturn]] bool type_error() const {
    const char* expected = "";
    switch (slot()) {
      case Slot::root: expected = "expected an object"; break;
      case Slot::name: expected = "expected a string"; break;
      case Slot::events: expected = "expected an array"; break;
      case Slot::event_entry: expected = "expected a string or an object"; break;
      case Slot::event_name: expected = "expected a string"; break;
      case Slot::event_controllable:
      case Slot::event_observable: expected = "expected a boolean"; break;
      case Slot::states:
        expected = "expected an array of state names or a non-negative number of states";
        break;
      case Slot::state_decl: expected = "expected a string"; break;
      case Slot::initial:
        expected = kind_ == StateKind::compact
                       ? "expected a non-negative integer or an array of them"
                       : kind_ == StateKind::named
                             ? "expected a string or an array of strings"
                             : "expected a state or an array of states";
        break;
      case Slot::marked: expected = "expected an array"; break;
      case Slot::initial_entry:
      case Slot::marked_entry:
      case Slot::source:
      case Slot::target: expected = state_expectation(); break;
      case Slot::transitions: expected = "expected an array"; break;
      case Slot::transition: expected = "expected an array [source, event, target]"; break;
      case Slot::event: expected = "expected an event name or a non-negative event index"; break;
      case Slot::extra: fail_transition_shape();
    }
    fail(here(), expected);
  }

  void check_new_event(const std::string& name) {
    if (builder_.alphabet().contains(name)) fail(here(), "duplicate event \"" + name + "\"");
  }

  void declare_state(std::string& name) {
    auto [it, inserted] = state_index_.try_emplace(name, builder_.num_states());
    if (!inserted) fail(here(), "duplicate state \"" + name + "\"");
    builder_.add_state(std::move(name));
  }

  void declare_state_count(std::uint64_t count) {
    if (kind_ == StateKind::named)
      fail(here(), "a number of states, but states are referred to by name elsewhere");
    if (count >= kNoState) fail(here(), "too many states");
    kind_ = StateKind::compact;
    builder_.add_states(static_cast<StateId>(count));
    states_done_ = true;
  }

  std::uint32_t state_by_name(std::string& name) {
    if (kind_ == StateKind::compact) type_error();
    kind_ = StateKind::named;
    if (!immediate_) return pending_states_.intern(name);
    auto it = state_index_.find(name);
    if (it == state_index_.end()) fail(here(), "undeclared state \"" + name + "\"");
    return it->second;
  }

  std::uint32_t state_by_id(std::uint64_t id) {
    if (kind_ == StateKind::named) type_error();
    kind_ = StateKind::compact;
    if (!immediate_ && id >= kNoState) fail(here(), "state id out of range");
    if (immediate_ && id >= builder_.num_states())
      fail(here(), undeclared_state_id(id, builder_.num_states()));
    return static_cast<std::uint32_t>(id);
  }

  std::uint32_t event_by_name(std::string& name) {
    if (!immediate_) return pending_events_.intern(name) | kNameBit;
    EventId id = builder_.alphabet().find(name);
    if (id == Alphabet::kNoEvent) fail(here(), "undeclared event \"" + name + "\"");
    return id;
  }

  std::uint32_t event_by_index(std::uint64_t index) {
    if (immediate_ ? index >= builder_.alphabet().size() : index >= kNameBit)
      fail(here(), "event index " + std::to_string(index) + " out of range (" +
                       std::to_string(builder_.alphabet().size()) + " events)");
    return static_cast<std::uint32_t>(index);
  }

  void add_initial(std::uint32_t state) {
    if (immediate_)
      builder_.add_initial(state);
    else
      deferred_initial_.push_back(state);
  }

  void add_marked(std::uint32_t state) {
    if (immediate_)
      builder_.set_marked(state);
    else
      deferred_marked_.push_back(state);
  }

  // References read before the declarations they name, checked now that all are known.
  void resolve_deferred() {
    std::vector<StateId> state_of_name(pending_states_.size(), kNoState);
    for (const auto& [name, token] : pending_states_.ids()) {
      auto it = state_index_.find(name);
      if (it != state_index_.end()) state_of_name[token] = it->second;
    }
    std::vector<EventId> event_of_name(pending_events_.size(), Alphabet::kNoEvent);
    for (const auto& [name, token] : pending_events_.ids())
      event_of_name[token] = builder_.alphabet().find(name);
    const StateId num_states = builder_.num_states();
    const bool named = kind_ == StateKind::named;

    auto state = [&](std::uint32_t token, const std::string& where) {
      StateId s = named ? state_of_name[token] : token;
      if (s == kNoState || s >= num_states) {
        if (named) fail(where, "undeclared state \"" + pending_states_.name_of(token) + "\"");
        fail(where, undeclared_state_id(token, num_states));
      }
      return s;
    };
    auto event = [&](std::uint32_t token, const std::string& where) {
      if (token & kNameBit) {
        EventId e = event_of_name[token & ~kNameBit];
        if (e == Alphabet::kNoEvent)
          fail(where, "undeclared event \"" + pending_events_.name_of(token & ~kNameBit) + "\"");
        return e;
      }
      if (token >= builder_.alphabet().size())
        fail(where, "event index " + std::to_string(token) + " out of range (" +
                        std::to_string(builder_.alphabet().size()) + " events)");
      return static_cast<EventId>(token);
    };

    for (std::size_t i = 0; i < deferred_initial_.size(); ++i)
      builder_.add_initial(state(deferred_initial_[i], initial_is_array_
                                                           ? "/initial/" + std::to_string(i)
                                                           : std::string("/initial")));
    for (std::size_t i = 0; i < deferred_marked_.size(); ++i)
      builder_.set_marked(state(deferred_marked_[i], "/marked/" + std::to_string(i)));
    builder_.reserve_transitions(deferred_transitions_.size());
    for (std::size_t i = 0; i < deferred_transitions_.size(); ++i) {
      const RawTransition& t = deferred_transitions_[i];
      // Pointers are built only on failure; the common path stays free of strings.
      auto where = [&](int position) {
        return "/transitions/" + std::to_string(i) + "/" + std::to_string(position);
      };
      StateId source = named ? state_of_name[t.source] : t.source;
      StateId target = named ? state_of_name[t.target] : t.target;
      if (source == kNoState || source >= num_states) state(t.source, where(0));
      if (target == kNoState || target >= num_states) state(t.target, where(2));
      EventId e = (t.event & kNameBit) ? event_of_name[t.event & ~kNameBit] : t.event;
      if (e == Alphabet::kNoEvent || e >= builder_.alphabet().size()) event(t.event, where(1));
      builder_.add_transition(source, e, target);
    }
    std::vector<RawTransition>().swap(deferred_transitions_);
  }

  std::string file_;
  std::size_t max_transitions_;
  std::vector<Frame> stack_;
  AutomatonBuilder builder_;
  std::string name_;
  StateKind kind_ = StateKind::unknown;
  bool states_done_ = false;
  bool events_done_ = false;
  // Whether references in the section being read resolve at once (their declarations
  // came first) or wait for the end of the document.
  bool immediate_ = false;
  bool initial_is_array_ = false;
  std::unordered_map<std::string, StateId> state_index_;
  Event pending_event_;
  std::uint32_t triple_[3] = {0, 0, 0};
  Interner pending_states_, pending_events_;
  std::vector<std::uint32_t> deferred_initial_, deferred_marked_;
  std::vector<RawTransition> deferred_transitions_;
};

}  // namespace

Automaton read_automaton_json(std::istream& in, const std::string& file) {
  // Streams that cannot seek (pipes) simply give no size hint.
  std::size_t input_bytes = 0;
  const std::istream::pos_type start = in.tellg();
  if (start != std::istream::pos_type(-1)) {
    if (in.seekg(0, std::ios::end)) input_bytes = static_cast<std::size_t>(in.tellg() - start);
    in.clear();
    in.seekg(start);
  }
  Reader reader(file, input_bytes);
  json::sax_parse(in, &reader);
  return std::move(reader).result();
}

Automaton read_automaton_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory");
  std::ifstream in;
  // 256 KiB instead of the default 8 KiB: far fewer read() calls on large files.
  std::vector<char> buffer(std::size_t{1} << 18);
  in.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  in.open(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open file: ") + std::strerror(errno));
  return read_automaton_json(in, path);
}

}  // namespace des
