#pragma once
// The text of a line-based automaton file (.ads, .fsm) held in memory: its lines without
// line ends, numbered from 1, each split at blanks into fields, and every error an
// InputError(file, "line N", reason). One pass over the text, O(text size).

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

namespace des::text {

/// The rest of `in`, reserved up front when the stream can tell its size. Throws
/// InputError(file, "", "read error") when the stream fails.
std::string read_all(std::istream& in, const std::string& file);

/// Space, tab, carriage return, vertical tab and form feed: what separates fields.
inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s);

/// Calls `visit` with each field of `line`: the runs of characters between blanks.
template <typename Visit>
void for_each_field(std::string_view line, Visit visit) {
  for (std::size_t i = 0; i < line.size();) {
    if (is_blank(line[i])) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    visit(line.substr(start, i - start));
  }
}

/// Splits `line` into at most `capacity` fields; returns how many fields the line has,
/// which exceeds `capacity` when some did not fit.
inline std::size_t split_fields(std::string_view line, std::string_view* fields,
                                std::size_t capacity) {
  std::size_t count = 0;
  for_each_field(line, [&](std::string_view field) {
    if (count < capacity) fields[count] = field;
    ++count;
  });
  return count;
}

/// Decimal digits only (no sign, leading zeros allowed) with a value of at most `limit`,
/// which must be below 2^60.
bool parse_count(std::string_view digits, std::uint64_t limit, std::uint64_t& value);

class Lines {
 public:
  /// Skips a UTF-8 byte order mark at the start of `text`.
  Lines(std::string_view text, const std::string& file);

  /// The next line, without its LF or CR LF; false at the end of the text.
  bool next(std::string_view& line);
  /// The number of the line next() returned last (0 before the first).
  std::uint32_t number() const { return number_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& reason) const { fail_at(number_, reason); }
  [[noreturn]] void fail_at(std::uint32_t line, const std::string& reason) const;

 private:
  std::string_view rest_;
  const std::string& file_;
  std::uint32_t number_ = 0;
};

}  // namespace des::text
