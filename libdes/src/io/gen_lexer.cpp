// The lexer of libFAUDES .gen files (gen_lexer.h): tags, attributes, strings with XML
// entities, bare words, numbers and options, following docs/formats.md.
// One pass over the text, O(text size).

#include "io/gen_lexer.h"

#include <cstring>
#include <string>

namespace des::gen {
namespace {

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

}  // namespace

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

}  // namespace des::gen
