// Automaton files chosen by extension, and streams in a named or sniffed format; writes
// to files go through des/support/atomic_write.h. O(file size).

#include "des/io/automaton_io.h"

#include <istream>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string_view>

#include "des/io/ads_format.h"
#include "des/io/dot_format.h"
#include "des/io/fsm_format.h"
#include "des/io/gen_format.h"
#include "des/support/atomic_write.h"
#include "des/support/error.h"

namespace des {

namespace {

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(),
                                                suffix.data(), suffix.size()) == 0;
}

// Reads a string in place, so that sniffed input is parsed without a second copy.
class StringReadBuffer : public std::streambuf {
 public:
  explicit StringReadBuffer(std::string& text) {
    setg(text.data(), text.data(), text.data() + text.size());
  }
};

}  // namespace

AutomatonFileFormat automaton_file_format(const std::string& path) {
  if (ends_with(path, ".json")) return AutomatonFileFormat::json;
  if (ends_with(path, ".gen")) return AutomatonFileFormat::gen;
  if (ends_with(path, ".ads")) return AutomatonFileFormat::ads;
  if (ends_with(path, ".fsm")) return AutomatonFileFormat::fsm;
  if (ends_with(path, ".dot")) return AutomatonFileFormat::dot;
  return AutomatonFileFormat::unknown;
}

Automaton read_automaton_file(const std::string& path) {
  switch (automaton_file_format(path)) {
    case AutomatonFileFormat::json: return read_automaton_json_file(path);
    case AutomatonFileFormat::gen: return read_gen_file(path);
    case AutomatonFileFormat::ads: return read_ads_file(path);
    case AutomatonFileFormat::fsm: return read_fsm_file(path);
    case AutomatonFileFormat::dot:
      throw InputError(path, "", ".dot files can be written but not read");
    case AutomatonFileFormat::unknown: break;
  }
  throw InputError(path, "", "unknown file extension (expected .json, .gen, .ads or .fsm)");
}

AutomatonFileFormat sniff_automaton_format(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::size_t first = text.find_first_not_of(" \t\n\r\f\v");
  return first != std::string_view::npos && text[first] == '{' ? AutomatonFileFormat::json
                                                              : AutomatonFileFormat::gen;
}

Automaton read_automaton(std::istream& in, const std::string& file, AutomatonFileFormat format) {
  switch (format) {
    case AutomatonFileFormat::json: return read_automaton_json(in, file);
    case AutomatonFileFormat::gen: return read_gen(in, file);
    case AutomatonFileFormat::ads: return read_ads(in, file);
    case AutomatonFileFormat::fsm: return read_fsm(in, file);
    case AutomatonFileFormat::dot: throw InputError(file, "", "DOT can be written but not read");
    case AutomatonFileFormat::unknown: break;
  }
  // A pipe cannot be rewound, so the whole input is read before its format is known.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk), in.gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(file, "", "read error");
  StringReadBuffer buffer(text);
  std::istream sniffed(&buffer);
  return read_automaton(sniffed, file, sniff_automaton_format(text));
}

void write_automaton(std::ostream& out, const Automaton& automaton, AutomatonFileFormat format,
                     const JsonWriteOptions& options) {
  switch (format) {
    case AutomatonFileFormat::json: write_automaton_json(out, automaton, options); return;
    case AutomatonFileFormat::gen: write_gen(out, automaton); return;
    case AutomatonFileFormat::ads: write_ads(out, automaton); return;
    case AutomatonFileFormat::fsm: write_fsm(out, automaton); return;
    case AutomatonFileFormat::dot: write_dot(out, automaton); return;
    case AutomatonFileFormat::unknown: break;
  }
  throw std::invalid_argument("write_automaton: unknown format");
}

void write_automaton_file(const std::string& path, const Automaton& automaton,
                          const JsonWriteOptions& options) {
  const AutomatonFileFormat format = automaton_file_format(path);
  if (format == AutomatonFileFormat::unknown)
    throw InputError(path, "", "unknown file extension (expected .json, .gen, .ads, .fsm or .dot)");
  write_file_atomically(path,
                        [&](std::ostream& out) { write_automaton(out, automaton, format, options); });
}

}  // namespace des
