// Reads and writes libFAUDES .gen generator files: a tokenizer for the libFAUDES token
// stream and a parser for its native, legacy <cGenerator> and XML layouts, following
// shared/formats/libfaudes-gen.md. One pass, O(file size) expected (hash lookups).

#include "des/gen_format.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <istream>
#include <numeric>
#include <ostream>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "des/error.h"

namespace des {
namespace {

enum class Kind : std::uint8_t { eof, begin, end, empty, string, word, integer, number, option };

struct Token {
  Kind kind = Kind::eof;
  std::uint32_t line = 1;
  std::string_view text;  // tag name, string content, bare word, or option without '+'
  std::uint64_t value = 0;
};

std::string describe(const Token& t) {
  const std::string text(t.text);
  switch (t.kind) {
    case Kind::eof: return "end of file";
    case Kind::begin: return "<" + text + ">";
    case Kind::end: return "</" + text + ">";
    case Kind::empty: return "<" + text + "/>";
    case Kind::string: return "\"" + text + "\"";
    case Kind::option: return "+" + text + "+";
    case Kind::integer:
    case Kind::number: return "number " + text;
    case Kind::word: break;
  }
  return "'" + text + "'";
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_name_char(char c) {
  return is_alpha(c) || is_digit(c) || c == '_' || c == '-' || c == '.' || c == ':';
}
int hex_digit(char c) {
  if (is_digit(c)) return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// The entities libFAUDES writes plus XML character references (which write_gen uses
// for control characters); an '&' that starts nothing known is kept as written.
void decode_entities(std::string_view raw, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < raw.size();) {
    if (raw[i] == '&') {
      const std::size_t semi = raw.find(';', i + 1);
      if (semi != std::string_view::npos && semi - i <= 10) {
        const std::string_view entity = raw.substr(i + 1, semi - i - 1);
        char plain = 0;
        if (entity == "lt") plain = '<';
        else if (entity == "gt") plain = '>';
        else if (entity == "amp") plain = '&';
        else if (entity == "quot") plain = '"';
        else if (entity == "apos") plain = '\'';
        if (plain != 0) {
          out += plain;
          i = semi + 1;
          continue;
        }
        if (entity.size() >= 2 && entity[0] == '#') {
          const bool hex = entity[1] == 'x' || entity[1] == 'X';
          const std::string_view digits = entity.substr(hex ? 2 : 1);
          std::uint32_t cp = 0;
          bool valid = !digits.empty();
          for (char c : digits) {
            const int d = hex ? hex_digit(c) : (is_digit(c) ? c - '0' : -1);
            if (d < 0 || cp > 0x10FFFF) {
              valid = false;
              break;
            }
            cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(d);
          }
          if (valid && cp <= 0x10FFFF) {
            append_utf8(out, cp);
            i = semi + 1;
            continue;
          }
        }
      }
    }
    out += raw[i++];
  }
}

// libFAUDES reads a bare word with a leading '-' or '.' as a float; such a word can be
// neither a name nor an index, so it gets a kind of its own for the error message.
bool looks_like_float(std::string_view w) {
  std::size_t i = 0;
  if (i < w.size() && w[i] == '-') ++i;
  std::size_t digits = 0;
  while (i < w.size() && is_digit(w[i])) ++i, ++digits;
  if (i < w.size() && w[i] == '.') {
    ++i;
    while (i < w.size() && is_digit(w[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    std::size_t exponent = 0;
    while (i < w.size() && is_digit(w[i])) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == w.size();
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file)
      : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), file_(file) {
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
    next();
  }

  const Token& token() const { return token_; }
  void next();
  /// The value of attribute `name` of the current begin or empty tag, or null.
  const std::string* attribute(std::string_view name) const {
    for (std::size_t i = 0; i < num_attributes_; ++i)
      if (attributes_[i].name == name) return &attributes_[i].value;
    return nullptr;
  }
  [[noreturn]] void fail(std::uint32_t line, const std::string& reason) const {
    throw InputError(file_, "line " + std::to_string(line), reason);
  }

 private:
  void skip_space();
  void skip_tag_space();
  void skip_declaration();
  void lex_markup();
  void lex_quoted();
  void lex_bare();
  void count_lines(const char* from, const char* to) {
    line_ += static_cast<std::uint32_t>(std::count(from, to, '\n'));
  }

  struct Attribute {
    std::string_view name;
    std::string value;
  };

  const char* begin_;
  const char* p_;
  const char* end_;
  const std::string& file_;
  std::uint32_t line_ = 1;
  Token token_;
  std::string scratch_;
  std::vector<Attribute> attributes_;  // reused across tags; the first num_attributes_ count
  std::size_t num_attributes_ = 0;
};

void Lexer::skip_space() {
  while (p_ != end_) {
    const char c = *p_;
    if (c == '\n') {
      ++line_;
      ++p_;
    } else if (is_space(c)) {
      ++p_;
    } else if (c == '%') {
      const void* newline = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
      p_ = newline != nullptr ? static_cast<const char*>(newline) : end_;
    } else {
      break;
    }
  }
}

void Lexer::skip_tag_space() {
  while (p_ != end_ && is_space(*p_)) {
    if (*p_ == '\n') ++line_;
    ++p_;
  }
}

void Lexer::next() {
  for (;;) {
    skip_space();
    token_.line = line_;
    token_.value = 0;
    if (p_ == end_) {
      token_.kind = Kind::eof;
      token_.text = {};
      // A final newline does not open another line an editor would show.
      if (end_ != begin_ && end_[-1] == '\n' && line_ > 1) token_.line = line_ - 1;
      return;
    }
    if (*p_ == '"' || *p_ == '\'') return lex_quoted();
    if (*p_ != '<') return lex_bare();
    if (end_ - p_ >= 2 && (p_[1] == '?' || p_[1] == '!')) {
      skip_declaration();
      continue;
    }
    return lex_markup();
  }
}

// <?xml ...?>, <!DOCTYPE ...> and <!-- ... --> carry nothing for a generator.
void Lexer::skip_declaration() {
  const std::uint32_t start = line_;
  const std::string_view rest(p_, static_cast<std::size_t>(end_ - p_));
  std::string_view terminator = ">";
  if (rest.substr(0, 2) == "<?") terminator = "?>";
  else if (rest.substr(0, 4) == "<!--") terminator = "-->";
  const std::size_t at = rest.find(terminator, 2);
  if (at == std::string_view::npos) fail(start, "unterminated markup declaration");
  const char* stop = p_ + at + terminator.size();
  count_lines(p_, stop);
  p_ = stop;
}

void Lexer::lex_markup() {
  const std::uint32_t start = line_;
  ++p_;
  bool closing = false;
  if (p_ != end_ && *p_ == '/') {
    closing = true;
    ++p_;
  }
  const char* name_begin = p_;
  while (p_ != end_ && is_name_char(*p_)) ++p_;
  if (p_ == name_begin) fail(start, "malformed markup: expected a tag name after '<'");
  token_.text = std::string_view(name_begin, static_cast<std::size_t>(p_ - name_begin));
  const std::string tag_name(token_.text);
  num_attributes_ = 0;
  for (;;) {
    skip_tag_space();
    if (p_ == end_) fail(start, "unterminated tag <" + tag_name);
    if (*p_ == '>') {
      ++p_;
      token_.kind = closing ? Kind::end : Kind::begin;
      return;
    }
    if (!closing && *p_ == '/' && end_ - p_ >= 2 && p_[1] == '>') {
      p_ += 2;
      token_.kind = Kind::empty;
      return;
    }
    if (closing) fail(start, "malformed end tag </" + tag_name);
    const char* attr_begin = p_;
    while (p_ != end_ && is_name_char(*p_)) ++p_;
    if (p_ == attr_begin) fail(line_, "malformed attribute in tag <" + tag_name + ">");
    const std::string_view attr(attr_begin, static_cast<std::size_t>(p_ - attr_begin));
    skip_tag_space();
    if (p_ == end_ || *p_ != '=')
      fail(line_, "expected '=' after attribute " + std::string(attr) + " of <" + tag_name + ">");
    ++p_;
    skip_tag_space();
    if (p_ == end_ || (*p_ != '"' && *p_ != '\''))
      fail(line_, "expected a quoted value for attribute " + std::string(attr));
    const char quote = *p_++;
    const char* value_begin = p_;
    while (p_ != end_ && *p_ != quote) ++p_;
    if (p_ == end_) fail(start, "unterminated value of attribute " + std::string(attr));
    count_lines(value_begin, p_);
    if (num_attributes_ == attributes_.size()) attributes_.emplace_back();
    Attribute& slot = attributes_[num_attributes_++];
    slot.name = attr;
    decode_entities(std::string_view(value_begin, static_cast<std::size_t>(p_ - value_begin)),
                    slot.value);
    ++p_;
  }
}

void Lexer::lex_quoted() {
  const char quote = *p_++;
  const char* first = p_;
  bool has_entity = false;
  while (p_ != end_ && *p_ != quote) {
    if (*p_ == '\n') break;
    if (*p_ == '&') has_entity = true;
    ++p_;
  }
  if (p_ == end_ || *p_ != quote) fail(token_.line, "unterminated quoted string");
  const std::string_view raw(first, static_cast<std::size_t>(p_ - first));
  ++p_;
  token_.kind = Kind::string;
  if (has_entity) {
    decode_entities(raw, scratch_);
    token_.text = scratch_;
  } else {
    token_.text = raw;
  }
}

void Lexer::lex_bare() {
  const char* first = p_;
  while (p_ != end_ && !is_space(*p_) && *p_ != '<' && *p_ != '%') ++p_;
  const std::string_view w(first, static_cast<std::size_t>(p_ - first));
  token_.text = w;
  if (w.size() >= 2 && w.front() == '+' && w.back() == '+') {
    token_.kind = Kind::option;
    token_.text = w.substr(1, w.size() - 2);
    return;
  }
  const bool hex = w.size() > 2 && w[0] == '0' && (w[1] == 'x' || w[1] == 'X');
  const std::string_view digits = hex ? w.substr(2) : w;
  const std::uint64_t base = hex ? 16 : 10;
  bool integer = true;
  std::uint64_t value = 0;
  for (char c : digits) {
    const int d = hex ? hex_digit(c) : (is_digit(c) ? c - '0' : -1);
    if (d < 0) {
      integer = false;
      break;
    }
    if (value > (UINT64_MAX - static_cast<std::uint64_t>(d)) / base)
      fail(token_.line, "number " + std::string(w) + " is too large");
    value = value * base + static_cast<std::uint64_t>(d);
  }
  if (integer) {
    token_.kind = Kind::integer;
    token_.value = value;
  } else {
    token_.kind = looks_like_float(w) ? Kind::number : Kind::word;
  }
}

// Open addressing from state names to provisional ids. The names stay in the parser's
// vector; a slot holds the hash and the id, so that a lookup is one probe run and one
// string comparison instead of a walk through scattered hash-map nodes.
class NameIndex {
 public:
  StateId find(std::string_view name, const std::vector<std::string>& names) const {
    if (slots_.empty()) return kNoState;
    const std::size_t hash = std::hash<std::string_view>{}(name);
    const auto tag = static_cast<std::uint32_t>(hash);
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
      const Slot& slot = slots_[i];
      if (slot.id == kNoState) return kNoState;
      if (slot.tag == tag && names[slot.id] == name) return slot.id;
    }
  }
  /// `name` must be absent.
  void insert(std::string_view name, StateId id, const std::vector<std::string>& names) {
    if (2 * (size_ + 1) > slots_.size()) grow(names);
    place(std::hash<std::string_view>{}(name), id);
    ++size_;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

 private:
  struct Slot {
    std::uint32_t tag;
    StateId id;  // kNoState marks an empty slot
  };
  void place(std::size_t hash, StateId id) {
    std::size_t i = hash & mask_;
    while (slots_[i].id != kNoState) i = (i + 1) & mask_;
    slots_[i] = {static_cast<std::uint32_t>(hash), id};
  }
  void grow(const std::vector<std::string>& names) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(std::max<std::size_t>(64, 2 * old.size()), Slot{0, kNoState});
    mask_ = slots_.size() - 1;
    for (const Slot& slot : old)
      if (slot.id != kNoState) place(std::hash<std::string_view>{}(names[slot.id]), slot.id);
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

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
  NameIndex by_name_;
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
    if (by_name_.find(name, state_name_) != kNoState)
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
  if (!name.empty()) by_name_.insert(name, id, state_name_);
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
  const StateId found = by_name_.find(t.text, state_name_);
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
  if (!by_name_.empty() && by_name_.size() < n) {
    for (std::size_t s = 0; s < n; ++s) {
      if (!state_name_[s].empty()) continue;
      const StateId named = by_name_.find(std::to_string(index_[s]), state_name_);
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

std::string read_all(std::istream& in, const std::string& file) {
  std::string data;
  // Reserving the remaining size of a seekable stream saves the copies of growth.
  const std::istream::pos_type here = in.tellg();
  if (here != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
    const std::istream::pos_type end = in.tellg();
    in.seekg(here);
    if (end != std::istream::pos_type(-1) && end > here)
      data.reserve(static_cast<std::size_t>(end - here));
  }
  in.clear();
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk), in.gcount() > 0)
    data.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(file, "", "read error");
  return data;
}

// ---- writer ----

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

Automaton read_gen(std::istream& in, const std::string& file) {
  const std::string text = read_all(in, file);
  GenParser parser(text, file);
  return parser.parse();
}

Automaton read_gen_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open");
  return read_gen(in, path);
}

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
