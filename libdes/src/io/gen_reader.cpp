// read_gen: the parser of libFAUDES .gen generators in their native, legacy <cGenerator>
// and XML layouts (docs/formats.md), over the tokens of gen_lexer.h.
// One pass, O(file size) expected (hash lookups), plus the builder's sort.

#include <algorithm>
#include <fstream>
#include <istream>
#include <numeric>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "des/io/gen_format.h"
#include "des/support/error.h"
#include "des/support/id_index.h"
#include "io/gen_lexer.h"
#include "io/text_lines.h"

namespace des {
namespace {

using gen::describe;
using gen::is_digit;
using gen::Kind;
using gen::Lexer;
using gen::Token;

// Indices beyond this cannot come from libFAUDES (32-bit Idx) and keep next_index_ safe.
constexpr std::uint64_t kMaxIndex = std::uint64_t(1) << 62;

class GenParser {
 public:
  GenParser(std::string_view text, const std::string& file) : lex_(text, file) {}
  Automaton parse();

 private:
  const Token& tok() const { return lex_.token(); }
  void advance() { lex_.next(); }
  [[noreturn]] void fail(std::uint32_t line, const std::string& reason) const {
    lex_.fail(line, reason);
  }
  bool at_tag(Kind kind, std::string_view name) const {
    return tok().kind == kind && tok().text == name;
  }

  bool at_close(std::string_view tag, std::uint32_t open_line);
  void skip_element();
  void skip_attribute(bool after_element, const char* element);

  void parse_generator();
  void parse_legacy_tail(std::uint32_t open_line);
  void parse_legacy_list(std::vector<std::uint8_t>& listed);
  void parse_alphabet(std::string_view tag, std::uint32_t open_line);
  EventId parse_xml_event();
  void parse_states(std::string_view tag, std::uint32_t open_line);
  void parse_consecutive();
  void parse_xml_state();
  void parse_transitions(std::string_view tag, std::uint32_t open_line);
  void parse_xml_transition();
  void parse_state_list(std::string_view tag, std::uint32_t open_line,
                        std::vector<StateId>& out);

  EventId declare_event(std::string_view name, std::uint32_t line);
  EventId event_ref(std::string_view name, std::uint32_t line);
  StateId declare_state(std::string_view name, std::uint64_t index, std::uint32_t line);
  StateId add_state(std::string_view name, std::uint64_t index, std::uint32_t line);
  StateId find_index(std::uint64_t index) const;
  StateId state_ref(const Token& t);
  std::string state_text(StateId s) const {
    return state_name_[s].empty() ? std::to_string(index_[s]) : "'" + state_name_[s] + "'";
  }
  Automaton build();

  struct Triple {
    StateId source;
    EventId event;
    StateId target;
  };

  Lexer lex_;
  std::string name_;
  Control default_control_ = Control::unspecified;
  Alphabet alphabet_;
  bool alphabet_declared_ = false;
  bool states_declared_ = false;
  // Provisional states in order of appearance; build() renumbers them by index.
  std::vector<std::uint64_t> index_;
  std::vector<std::string> state_name_;  // empty for anonymous states
  std::vector<std::uint32_t> state_line_;
  // State names to provisional ids; the names stay in state_name_.
  detail::IdIndex by_name_;
  StateId find_name(std::string_view name) const {
    return by_name_.find(std::hash<std::string_view>{}(name),
                         [&](StateId id) { return state_name_[id] == name; });
  }
  std::vector<StateId> dense_;  // index -> state for indices up to a few times n
  std::unordered_map<std::uint64_t, StateId> sparse_;
  std::uint64_t next_index_ = 1;  // libFAUDES gives a new name the highest index + 1
  std::vector<Triple> triples_;
  std::vector<StateId> initial_;
  std::vector<StateId> marked_;
  std::string key_;  // reused lookup key, so that lookups do not allocate
};

// Consumes the end tag of section `tag` when it is next; reports a truncated file or an
// end tag that closes something else.
bool GenParser::at_close(std::string_view tag, std::uint32_t open_line) {
  const Token& t = tok();
  if (t.kind == Kind::eof)
    fail(t.line, "file ends before </" + std::string(tag) + "> (opened on line " +
                     std::to_string(open_line) + ")");
  if (t.kind != Kind::end) return false;
  if (t.text != tag)
    fail(t.line, "stray " + describe(t) + " inside <" + std::string(tag) + "> (opened on line " +
                     std::to_string(open_line) + ")");
  advance();
  return true;
}

// Skips the current token, or the whole section when it is a begin tag.
void GenParser::skip_element() {
  if (tok().kind != Kind::begin) return advance();
  std::vector<std::pair<std::string_view, std::uint32_t>> open{{tok().text, tok().line}};
  advance();
  while (!open.empty()) {
    if (at_close(open.back().first, open.back().second)) {
      open.pop_back();
    } else {
      if (tok().kind == Kind::begin) open.emplace_back(tok().text, tok().line);
      advance();
    }
  }
}

// Attributes of types we do not know (plugin flags, nested sections) follow an element.
void GenParser::skip_attribute(bool after_element, const char* element) {
  if (!after_element)
    fail(tok().line, "attribute " + describe(tok()) + " before any " + element);
  skip_element();
}

Automaton GenParser::parse() {
  if (at_tag(Kind::begin, "cGenerator")) {
    const std::uint32_t open = tok().line;
    advance();
    if (!at_tag(Kind::begin, "Generator"))
      fail(tok().line, "expected <Generator> inside <cGenerator>, found " + describe(tok()));
    default_control_ = Control::uncontrollable;
    parse_generator();
    parse_legacy_tail(open);
  } else if (at_tag(Kind::begin, "Generator")) {
    parse_generator();
  } else {
    fail(tok().line, "expected <Generator>, found " + describe(tok()));
  }
  if (tok().kind != Kind::eof)
    fail(tok().line, "unexpected " + describe(tok()) + " after the generator");
  return build();
}

void GenParser::parse_generator() {
  const std::uint32_t open = tok().line;
  if (const std::string* name = lex_.attribute("name")) name_ = *name;
  if (const std::string* type = lex_.attribute("ftype"); type != nullptr && *type == "System")
    default_control_ = Control::uncontrollable;
  advance();
  if (tok().kind == Kind::string || tok().kind == Kind::word) {
    name_ = std::string(tok().text);
    advance();
  }
  static const char* const kOrder =
      "sections go Alphabet, States, TransRel, InitStates, MarkedStates, each at most once";
  int stage = 0;
  bool have_transitions = false;
  for (;;) {
    const std::uint32_t line = tok().line;
    if (at_close("Generator", open)) {
      if (!have_transitions) fail(line, "generator has no <TransRel> section");
      return;
    }
    const Token& t = tok();
    if (t.kind != Kind::begin && t.kind != Kind::empty)
      fail(line, "unexpected " + describe(t) + " between the sections of <Generator>");
    const std::string_view tag = t.text;
    int section = 0;
    if (tag == "Alphabet" || tag == "A") section = 1;
    else if (tag == "States" || tag == "StateSet") section = 2;
    else if (tag == "TransRel" || tag == "T" || tag == "TransitionRelation") section = 3;
    else if (tag == "InitStates" || tag == "I") section = 4;
    else if (tag == "MarkedStates" || tag == "M") section = 5;
    if (section == 0) {
      skip_element();
      continue;
    }
    if (section <= stage) fail(line, describe(t) + " out of place: " + kOrder);
    stage = section;
    if (section == 3) have_transitions = true;
    const bool has_body = t.kind == Kind::begin;
    advance();
    if (!has_body) continue;
    switch (section) {
      case 1: parse_alphabet(tag, line); break;
      case 2: parse_states(tag, line); break;
      case 3: parse_transitions(tag, line); break;
      case 4: parse_state_list(tag, line, initial_); break;
      default: parse_state_list(tag, line, marked_); break;
    }
  }
}

// Old libFAUDES wrote controllability after the generator: <Controllable> lists the
// controllable events, all others are uncontrollable; <Observable> likewise.
void GenParser::parse_legacy_tail(std::uint32_t open_line) {
  std::vector<std::uint8_t> controllable, observable;
  while (!at_close("cGenerator", open_line)) {
    if (at_tag(Kind::begin, "EventAttributes")) {
      const std::uint32_t line = tok().line;
      advance();
      while (!at_close("EventAttributes", line)) {
        if (at_tag(Kind::begin, "Controllable")) parse_legacy_list(controllable);
        else if (at_tag(Kind::begin, "Observable")) parse_legacy_list(observable);
        else if (tok().kind == Kind::begin || tok().kind == Kind::empty) skip_element();
        else fail(tok().line, "unexpected " + describe(tok()) + " in <EventAttributes>");
      }
    } else if (at_tag(Kind::begin, "Controllable")) {
      parse_legacy_list(controllable);
    } else if (at_tag(Kind::begin, "Observable")) {
      parse_legacy_list(observable);
    } else if (tok().kind == Kind::begin || tok().kind == Kind::empty) {
      skip_element();
    } else {
      fail(tok().line, "unexpected " + describe(tok()) + " in <cGenerator>");
    }
  }
  for (EventId e = 0; e < alphabet_.size(); ++e) {
    if (!controllable.empty())
      alphabet_[e].control = controllable[e] ? Control::controllable : Control::uncontrollable;
    if (!observable.empty()) alphabet_[e].observable = observable[e] != 0;
  }
}

// `listed` becomes one flag per event, so that even an empty list says "none".
void GenParser::parse_legacy_list(std::vector<std::uint8_t>& listed) {
  const std::string_view tag = tok().text;
  const std::uint32_t open = tok().line;
  advance();
  listed.resize(alphabet_.size(), 0);
  while (!at_close(tag, open)) {
    const Token& t = tok();
    if (t.kind != Kind::string && t.kind != Kind::word)
      fail(t.line, "expected an event name in <" + std::string(tag) + ">, found " + describe(t));
    key_.assign(t.text);
    const EventId e = alphabet_.find(key_);
    if (e == Alphabet::kNoEvent)
      fail(t.line, "event '" + key_ + "' in <" + std::string(tag) + "> is not in the alphabet");
    listed[e] = 1;
    advance();
  }
}

void GenParser::parse_alphabet(std::string_view tag, std::uint32_t open_line) {
  EventId last = Alphabet::kNoEvent;
  while (!at_close(tag, open_line)) {
    const Token& t = tok();
    switch (t.kind) {
      case Kind::string:
      case Kind::word:
        last = declare_event(t.text, t.line);
        advance();
        break;
      case Kind::option: {
        if (last == Alphabet::kNoEvent) fail(t.line, "attribute " + describe(t) + " before any event");
        // Letters of the controllability flags; any other letter marks a plugin's type.
        if (!t.text.empty() && t.text.find_first_not_of("CcOoFfPpAa") == std::string_view::npos) {
          Event& event = alphabet_[last];
          for (char c : t.text) {
            if (c == 'C') event.control = Control::controllable;
            else if (c == 'c') event.control = Control::uncontrollable;
            else if (c == 'O') event.observable = true;
            else if (c == 'o') event.observable = false;
          }
        }
        advance();
        break;
      }
      case Kind::integer: {
        if (last == Alphabet::kNoEvent) fail(t.line, "flags " + std::string(t.text) + " before any event");
        Event& event = alphabet_[last];
        event.control = (t.value & 1) != 0 ? Control::controllable : Control::uncontrollable;
        event.observable = (t.value & 2) != 0;
        advance();
        break;
      }
      case Kind::begin:
      case Kind::empty:
        if (t.text == "Event") last = parse_xml_event();
        else skip_attribute(last != Alphabet::kNoEvent, "event");
        break;
      default: fail(t.line, "expected an event name, found " + describe(t));
    }
  }
  alphabet_declared_ = !alphabet_.empty();
}

EventId GenParser::parse_xml_event() {
  const std::uint32_t line = tok().line;
  const bool has_body = tok().kind == Kind::begin;
  const std::string* name = lex_.attribute("name");
  if (name == nullptr) fail(line, "<Event> without a name attribute");
  const EventId id = declare_event(*name, line);
  advance();
  if (!has_body) return id;
  while (!at_close("Event", line)) {
    const Token& t = tok();
    if (t.kind != Kind::begin && t.kind != Kind::empty)
      fail(t.line, "unexpected " + describe(t) + " inside <Event>");
    Event& event = alphabet_[id];
    if (t.text == "Controllable") event.control = Control::controllable;
    else if (t.text == "Uncontrollable") event.control = Control::uncontrollable;
    else if (t.text == "Observable") event.observable = true;
    else if (t.text == "Unobservable") event.observable = false;
    skip_element();
  }
  return id;
}

void GenParser::parse_states(std::string_view tag, std::uint32_t open_line) {
  bool indexed_names = false, plain_names = false;
  const auto check_mixing = [&](std::uint32_t line) {
    if (indexed_names && plain_names)
      fail(line, "<States> mixes name#index and plain state names");
  };
  while (!at_close(tag, open_line)) {
    const Token& t = tok();
    switch (t.kind) {
      case Kind::integer:
        declare_state({}, t.value, t.line);
        advance();
        break;
      case Kind::string:
        plain_names = true;
        check_mixing(t.line);
        declare_state(t.text, next_index_, t.line);
        advance();
        break;
      case Kind::word: {
        // A bare `name#index` gives the libFAUDES index explicitly.
        const std::size_t hash = t.text.rfind('#');
        const std::string_view digits =
            hash == std::string_view::npos ? std::string_view() : t.text.substr(hash + 1);
        const bool indexed = hash != std::string_view::npos && hash > 0 && !digits.empty() &&
                             digits.size() <= 18 &&
                             std::all_of(digits.begin(), digits.end(), is_digit);
        if (indexed) {
          indexed_names = true;
          check_mixing(t.line);
          std::uint64_t index = 0;
          for (char c : digits) index = index * 10 + static_cast<std::uint64_t>(c - '0');
          declare_state(t.text.substr(0, hash), index, t.line);
        } else {
          plain_names = true;
          check_mixing(t.line);
          declare_state(t.text, next_index_, t.line);
        }
        advance();
        break;
      }
      case Kind::option:
        skip_attribute(!index_.empty(), "state");
        break;
      case Kind::begin:
      case Kind::empty:
        if (t.kind == Kind::begin && t.text == "Consecutive") parse_consecutive();
        else if (t.text == "State") parse_xml_state();
        else skip_attribute(!index_.empty(), "state");
        break;
      default: fail(t.line, "expected a state, found " + describe(t));
    }
  }
  states_declared_ = !index_.empty();
}

void GenParser::parse_consecutive() {
  const std::uint32_t open = tok().line;
  advance();
  std::uint64_t range[2];
  for (std::uint64_t& bound : range) {
    if (tok().kind != Kind::integer)
      fail(tok().line, "expected two state indices in <Consecutive>, found " + describe(tok()));
    bound = tok().value;
    advance();
  }
  if (!at_close("Consecutive", open))
    fail(tok().line, "expected </Consecutive> after the range, found " + describe(tok()));
  if (range[0] > range[1])
    fail(open, "empty range " + std::to_string(range[0]) + ".." + std::to_string(range[1]) +
                   " in <Consecutive>");
  if (range[1] >= kMaxIndex || range[1] - range[0] >= kNoState - 1 - index_.size())
    fail(open, "range in <Consecutive> is too large");
  for (std::uint64_t i = range[0]; i <= range[1]; ++i) declare_state({}, i, open);
}

void GenParser::parse_xml_state() {
  const std::uint32_t line = tok().line;
  const bool has_body = tok().kind == Kind::begin;
  const std::string* id = lex_.attribute("id");
  const std::string* name_attr = lex_.attribute("name");
  if (id == nullptr && name_attr == nullptr) fail(line, "<State> needs an id or a name");
  std::uint64_t index = next_index_;
  if (id != nullptr) {
    if (id->empty() || id->size() > 18 || !std::all_of(id->begin(), id->end(), is_digit))
      fail(line, "state id '" + *id + "' is not an index");
    index = std::stoull(*id);
  }
  const StateId state =
      declare_state(name_attr != nullptr ? std::string_view(*name_attr) : std::string_view(),
                    index, line);
  advance();
  if (!has_body) return;
  while (!at_close("State", line)) {
    const Token& t = tok();
    if (t.kind == Kind::begin || t.kind == Kind::empty) {
      if (t.text == "Initial") initial_.push_back(state);
      else if (t.text == "Marked") marked_.push_back(state);
      skip_element();
    } else if (t.kind == Kind::option) {
      advance();
    } else {
      fail(t.line, "unexpected " + describe(t) + " inside <State>");
    }
  }
}

void GenParser::parse_transitions(std::string_view tag, std::uint32_t open_line) {
  int have = 0;  // tokens of the current triple read so far
  StateId source = 0;
  EventId event = 0;
  std::uint32_t first_line = 0;
  triples_.reserve(1024);
  for (;;) {
    const Token& t = tok();
    if (have != 0 && t.kind == Kind::end && t.text == tag) {
      std::string got = state_text(source);
      if (have == 2) got += " '" + alphabet_[event].name + "'";
      fail(first_line, "incomplete transition (" + got +
                           "): each transition is three tokens, source event target");
    }
    if (at_close(tag, open_line)) return;
    switch (t.kind) {
      case Kind::integer:
      case Kind::string:
      case Kind::word:
        if (have == 0) {
          first_line = t.line;
          source = state_ref(t);
          have = 1;
        } else if (have == 1) {
          if (t.kind == Kind::integer)
            fail(t.line, "expected an event name, found " + describe(t));
          event = event_ref(t.text, t.line);
          have = 2;
        } else {
          triples_.push_back({source, event, state_ref(t)});
          have = 0;
        }
        advance();
        break;
      case Kind::option:
        skip_attribute(have == 0 && !triples_.empty(), "transition");
        break;
      case Kind::begin:
      case Kind::empty:
        if (t.text == "Transition" && have == 0) parse_xml_transition();
        else skip_attribute(have == 0 && !triples_.empty(), "transition");
        break;
      default: fail(t.line, "expected a state or an event, found " + describe(t));
    }
  }
}

void GenParser::parse_xml_transition() {
  const std::uint32_t line = tok().line;
  const bool has_body = tok().kind == Kind::begin;
  const std::string* x1 = lex_.attribute("x1");
  const std::string* ev = lex_.attribute("event");
  const std::string* x2 = lex_.attribute("x2");
  if (x1 == nullptr || ev == nullptr || x2 == nullptr)
    fail(line, "<Transition> needs attributes x1, event and x2");
  const auto endpoint = [&](const std::string& text) {
    Token t;
    t.line = line;
    t.text = text;
    t.kind = Kind::string;
    if (!text.empty() && text.size() <= 18 && std::all_of(text.begin(), text.end(), is_digit)) {
      t.kind = Kind::integer;
      t.value = std::stoull(text);
    }
    return state_ref(t);
  };
  const StateId source = endpoint(*x1);
  const EventId event = event_ref(*ev, line);
  triples_.push_back({source, event, endpoint(*x2)});
  advance();
  if (has_body)
    while (!at_close("Transition", line)) skip_element();
}

void GenParser::parse_state_list(std::string_view tag, std::uint32_t open_line,
                                 std::vector<StateId>& out) {
  bool after_state = false;
  while (!at_close(tag, open_line)) {
    const Token& t = tok();
    switch (t.kind) {
      case Kind::integer:
      case Kind::string:
      case Kind::word:
        out.push_back(state_ref(t));
        after_state = true;
        advance();
        break;
      case Kind::option:
      case Kind::begin:
      case Kind::empty:
        skip_attribute(after_state, "state");
        break;
      default: fail(t.line, "expected a state, found " + describe(t));
    }
  }
}

EventId GenParser::declare_event(std::string_view name, std::uint32_t line) {
  if (name.empty()) fail(line, "empty event name");
  key_.assign(name);
  if (alphabet_.contains(key_)) fail(line, "event '" + key_ + "' declared twice");
  return alphabet_.add(Event{key_, default_control_, true});
}

EventId GenParser::event_ref(std::string_view name, std::uint32_t line) {
  key_.assign(name);
  const EventId found = alphabet_.find(key_);
  if (found != Alphabet::kNoEvent) return found;
  if (alphabet_declared_) fail(line, "event '" + key_ + "' is not in the alphabet");
  if (name.empty()) fail(line, "empty event name");
  return alphabet_.add(Event{key_, default_control_, true});
}

StateId GenParser::declare_state(std::string_view name, std::uint64_t index,
                                 std::uint32_t line) {
  if (!name.empty()) {
    if (find_name(name) != kNoState)
      fail(line, "state '" + std::string(name) + "' declared twice");
  }
  if (find_index(index) != kNoState)
    fail(line, name.empty() ? "state " + std::to_string(index) + " declared twice"
                            : "state '" + std::string(name) + "' takes index " +
                                  std::to_string(index) + ", which another state has");
  return add_state(name, index, line);
}

StateId GenParser::add_state(std::string_view name, std::uint64_t index, std::uint32_t line) {
  if (index >= kMaxIndex) fail(line, "state index " + std::to_string(index) + " is too large");
  if (index_.size() >= kNoState - 1) fail(line, "too many states");
  const auto id = static_cast<StateId>(index_.size());
  index_.push_back(index);
  state_line_.push_back(line);
  state_name_.emplace_back(name);
  if (!name.empty())
    by_name_.insert(std::hash<std::string_view>{}(name), id,
                    [&](StateId other) { return state_name_[other] == name; });
  if (index < dense_.size()) {
    dense_[index] = id;
  } else if (index <= 4 * static_cast<std::uint64_t>(index_.size()) + 4096) {
    dense_.resize(std::max<std::size_t>(static_cast<std::size_t>(index) + 1, 2 * dense_.size()),
                  kNoState);
    dense_[index] = id;
  } else {
    sparse_.emplace(index, id);
  }
  next_index_ = std::max(next_index_, index + 1);
  return id;
}

StateId GenParser::find_index(std::uint64_t index) const {
  if (index < dense_.size() && dense_[index] != kNoState) return dense_[index];
  if (sparse_.empty()) return kNoState;
  const auto it = sparse_.find(index);
  return it == sparse_.end() ? kNoState : it->second;
}

// An integer names a state by its index, a string by its name; without a <States>
// section the state is created on first use.
StateId GenParser::state_ref(const Token& t) {
  if (t.kind == Kind::integer) {
    const StateId found = find_index(t.value);
    if (found != kNoState) return found;
    if (states_declared_) fail(t.line, "unknown state " + std::string(t.text));
    return add_state({}, t.value, t.line);
  }
  const StateId found = find_name(t.text);
  if (found != kNoState) return found;
  if (states_declared_) fail(t.line, "unknown state '" + std::string(t.text) + "'");
  if (t.text.empty()) fail(t.line, "empty state name");
  return add_state(t.text, next_index_, t.line);
}

Automaton GenParser::build() {
  const std::size_t n = index_.size();
  std::vector<StateId> order(n);
  std::iota(order.begin(), order.end(), StateId{0});
  if (!std::is_sorted(index_.begin(), index_.end()))
    std::sort(order.begin(), order.end(),
              [&](StateId a, StateId b) { return index_[a] < index_[b]; });
  std::vector<StateId> rank(n);
  for (std::size_t r = 0; r < n; ++r) rank[order[r]] = static_cast<StateId>(r);

  // Anonymous states are named by their index, which must not be another state's name.
  if (by_name_.size() > 0 && by_name_.size() < n) {
    for (std::size_t s = 0; s < n; ++s) {
      if (!state_name_[s].empty()) continue;
      const StateId named = find_name(std::to_string(index_[s]));
      if (named != kNoState)
        fail(state_line_[named], "state name '" + state_name_[named] +
                                     "' is also the index of an anonymous state");
    }
  }

  AutomatonBuilder builder(std::move(name_), std::move(alphabet_));
  for (StateId s : order)
    builder.add_state(state_name_[s].empty() ? std::to_string(index_[s])
                                             : std::move(state_name_[s]));
  builder.reserve_transitions(triples_.size());
  for (const Triple& t : triples_)
    builder.add_transition(rank[t.source], t.event, rank[t.target]);
  for (StateId s : initial_) builder.add_initial(rank[s]);
  for (StateId s : marked_) builder.set_marked(rank[s]);
  return std::move(builder).build();
}

}  // namespace

Automaton read_gen(std::istream& in, const std::string& file) {
  const std::string text = text::read_all(in, file);
  GenParser parser(text, file);
  return parser.parse();
}

Automaton read_gen_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open");
  return read_gen(in, path);
}

}  // namespace des
