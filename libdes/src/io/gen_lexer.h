#pragma once
// The token stream of libFAUDES .gen files (docs/formats.md): begin, end
// and empty tags with their attributes, quoted strings, bare words, integers and +options+,
// read from a text held in memory. One pass, O(text size); tokens view the text.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "des/support/error.h"

namespace des::gen {

enum class Kind : std::uint8_t { eof, begin, end, empty, string, word, integer, number, option };

struct Token {
  Kind kind = Kind::eof;
  std::uint32_t line = 1;
  std::string_view text;  // tag name, string content, bare word, or option without '+'
  std::uint64_t value = 0;
};

/// The token as a message names it: "<States>", "number 3", "'name'".
std::string describe(const Token& t);

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
inline bool is_name_char(char c) {
  return is_alpha(c) || is_digit(c) || c == '_' || c == '-' || c == '.' || c == ':';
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

}  // namespace des::gen
