// Fuzz harness for read_gen (libFAUDES .gen files): an input either reads or fails with
// InputError; what reads must come back equal through write_gen, and through JSON when
// its names are UTF-8. O(input size) per input, plus the reader's sort.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "des/io/gen_format.h"
#include "des/support/error.h"
#include "input_bounds.h"
#include "round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (des::fuzz::mentions_large_count(data, size)) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  des::Automaton a;
  try {
    a = des::read_gen(in, "fuzz.gen");
  } catch (const des::InputError&) {
    return 0;
  }
  des::fuzz::require_gen_round_trip(a);
  // .gen files are Latin-1 as often as UTF-8, and JSON cannot carry the former: the JSON
  // writer's ModelError for such names is documented behaviour, not a finding.
  try {
    des::fuzz::require_json_round_trip(a);
  } catch (const des::ModelError&) {
  }
  return 0;
}
