// Fuzz harness for read_fsm (UMDES / DESUMA .fsm machines): an input either reads or fails
// with InputError; what reads must come back equal through write_fsm, and through JSON
// when its names are UTF-8. O(input size) per input, plus the reader's sort.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "des/io/fsm_format.h"
#include "des/support/error.h"
#include "round_trip.h"

// No input is skipped for its counts: the reader's memory and time follow the lines it
// reads, never a count it was told.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  des::Automaton a;
  try {
    a = des::read_fsm(in, "fuzz.fsm", "fuzzed");
  } catch (const des::InputError&) {
    return 0;
  }
  des::fuzz::require_fsm_round_trip(a);
  // Names are any bytes but blanks, and JSON cannot carry those that are not UTF-8: the
  // JSON writer's ModelError for them is documented behaviour, not a finding.
  try {
    des::fuzz::require_json_round_trip(a);
  } catch (const des::ModelError&) {
  }
  return 0;
}
