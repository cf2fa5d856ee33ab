// Fuzz harness for read_automaton_json (docs/formats.md): an input either reads or fails
// with InputError/ModelError; what reads must come back equal through both JSON forms.
// O(input size) per input, plus the reader's sort.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "des/io/automaton_json.h"
#include "des/support/error.h"
#include "input_bounds.h"
#include "round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (des::fuzz::mentions_large_count(data, size)) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  des::Automaton a;
  try {
    a = des::read_automaton_json(in, "fuzz.json");
  } catch (const des::InputError&) {
    return 0;
  } catch (const des::ModelError&) {
    return 0;
  }
  des::fuzz::require_json_round_trip(a);
  return 0;
}
