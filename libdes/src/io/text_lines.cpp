// The lines and fields of the line-based automaton files (text_lines.h). One pass over
// the text, O(text size).

#include "io/text_lines.h"

#include <istream>

#include "des/support/error.h"

namespace des::text {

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

std::string_view trim(std::string_view s) {
  std::size_t first = 0, last = s.size();
  while (first < last && is_blank(s[first])) ++first;
  while (last > first && is_blank(s[last - 1])) --last;
  return s.substr(first, last - first);
}

bool parse_count(std::string_view digits, std::uint64_t limit, std::uint64_t& value) {
  if (digits.empty()) return false;
  std::uint64_t v = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
    if (v > limit) return false;
  }
  value = v;
  return true;
}

Lines::Lines(std::string_view text, const std::string& file) : rest_(text), file_(file) {
  if (rest_.substr(0, 3) == "\xEF\xBB\xBF") rest_.remove_prefix(3);
}

bool Lines::next(std::string_view& line) {
  if (rest_.empty()) return false;
  const std::size_t end = rest_.find('\n');
  line = rest_.substr(0, end);
  rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ++number_;
  return true;
}

void Lines::fail_at(std::uint32_t line, const std::string& reason) const {
  // An empty text still has the line an editor shows.
  throw InputError(file_, "line " + std::to_string(line == 0 ? 1 : line), reason);
}

}  // namespace des::text
