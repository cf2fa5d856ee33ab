// Automaton files chosen by extension; writes go through des/atomic_write.h. O(file size).

#include "des/automaton_io.h"

#include <ostream>
#include <string_view>

#include "des/atomic_write.h"
#include "des/dot_format.h"
#include "des/error.h"
#include "des/gen_format.h"

namespace des {

namespace {

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(),
                                                suffix.data(), suffix.size()) == 0;
}

}  // namespace

AutomatonFileFormat automaton_file_format(const std::string& path) {
  if (ends_with(path, ".json")) return AutomatonFileFormat::json;
  if (ends_with(path, ".gen")) return AutomatonFileFormat::gen;
  if (ends_with(path, ".dot")) return AutomatonFileFormat::dot;
  return AutomatonFileFormat::unknown;
}

Automaton read_automaton_file(const std::string& path) {
  switch (automaton_file_format(path)) {
    case AutomatonFileFormat::json: return read_automaton_json_file(path);
    case AutomatonFileFormat::gen: return read_gen_file(path);
    case AutomatonFileFormat::dot:
      throw InputError(path, "", ".dot files can be written but not read");
    case AutomatonFileFormat::unknown: break;
  }
  throw InputError(path, "", "unknown file extension (expected .json or .gen)");
}

void write_automaton_file(const std::string& path, const Automaton& automaton,
                          const JsonWriteOptions& options) {
  const AutomatonFileFormat format = automaton_file_format(path);
  if (format == AutomatonFileFormat::unknown)
    throw InputError(path, "", "unknown file extension (expected .json, .gen or .dot)");
  write_file_atomically(path, [&](std::ostream& out) {
    switch (format) {
      case AutomatonFileFormat::json: write_automaton_json(out, automaton, options); break;
      case AutomatonFileFormat::gen: write_gen(out, automaton); break;
      case AutomatonFileFormat::dot: write_dot(out, automaton); break;
      case AutomatonFileFormat::unknown: break;
    }
  });
}

}  // namespace des
