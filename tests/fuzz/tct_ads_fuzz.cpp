// Fuzz harness for read_ads (TCT .ads descriptions): an input either reads or fails with
// InputError; what reads must come back equal through write_ads, and through JSON when
// its name is UTF-8. O(input size + declared states) per input, plus the reader's sort.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "des/io/ads_format.h"
#include "des/support/error.h"
#include "input_bounds.h"
#include "round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // "State size" 2000000 takes a few bytes and the O(n) the format allows on purpose.
  if (des::fuzz::mentions_large_count(data, size)) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  des::Automaton a;
  try {
    a = des::read_ads(in, "fuzz.ads");
  } catch (const des::InputError&) {
    return 0;
  }
  des::fuzz::require_ads_round_trip(a);
  // The name line is any bytes, and JSON cannot carry those that are not UTF-8: the JSON
  // writer's ModelError for them is documented behaviour, not a finding.
  try {
    des::fuzz::require_json_round_trip(a);
  } catch (const des::ModelError&) {
  }
  return 0;
}
